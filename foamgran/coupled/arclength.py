"""Pseudo-arclength continuation of the steady vessel solution in s = ln d0.

The d0 continuation (newton.solve_continuation) lowers d0 in fixed steps and solves
each stage from the last: it can only follow a branch on which d0 falls
monotonically, and it fails where the Jacobian is singular. Following the branch
by its arclength instead (Keller's method: the unknowns and s together, a bordered
Newton corrector on R(x, s) = 0 and t . (y - y_prev) = ds, t the last secant)
passes points where d0 stops falling and shows what happens there: where a cell's
chips go loose, and where the branch turns back (a fold, which no continuation in
d0 can pass; the branch may turn down again later).

The corrector needs the true Jacobian, so the rheology is differentiated exactly
(no Picard) and the smooth regularisation is used: the max() form has a kink at
Delta = d0 where the Jacobian jumps.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .equations import Equations
from .jacobian import ColouredJacobian
from .newton import Log, _rms
from .report import mid_radius_P

DEPTHS = (0.5, 3.0, 6.0, 9.0, 11.5)  # mid-radius P samples (m below the top)


@dataclass(frozen=True)
class BranchPoint:
    d0: float
    iterations: int  # corrector iterations
    dsdsigma: float  # d(ln d0)/d(arclength): its sign change is a fold
    r_s_min: float
    loose: tuple[tuple[int, int], ...]  # cells (k from the top, i from the axis) below the loose limit
    P_mid: tuple[float, ...]  # P on mid-radius at DEPTHS


@dataclass
class Branch:
    points: list[BranchPoint]
    x: np.ndarray  # the state at the last point
    folds: list[float]  # d0 at each turning point
    ended: str  # why the continuation stopped
    seconds: float
    states: list[np.ndarray]  # every point's state, if asked for (keep_states)


def _tangent(eq: Equations, x: np.ndarray, s: float, scale: np.ndarray) -> np.ndarray:
    """Unit tangent (dz, ds) of the branch at (x, s), z = x / scale, towards smaller d0."""
    J, rs = _linearise(eq, x, s, scale, _at(eq, s).residual(x))
    tz = spla.spsolve(J.tocsc(), -rs)
    v = np.concatenate([tz, [1.0]])
    v /= np.linalg.norm(v)
    return -v if v[-1] > 0 else v


def _linearise(eq: Equations, x: np.ndarray, s: float, scale: np.ndarray, r: np.ndarray) -> tuple[sp.csc_matrix, np.ndarray]:
    """Column-scaled Jacobian dR/dz and dR/ds (one-sided difference) at (x, s), R(x, s) = r.
    Called only once r has been found not converged: a Jacobian costs ~180 residuals."""
    J = ColouredJacobian(_at(eq, s))(x, r, picard=False) @ sp.diags(scale)
    h = 1e-5
    rs = (_at(eq, s + h).residual(x) - r) / h
    return J.tocsc(), rs


def _at(eq: Equations, s: float) -> Equations:
    return eq.with_physics(replace(eq.ph, d0=math.exp(s)))


def _point(eq: Equations, x: np.ndarray, s: float, its: int, dsds: float, height: float) -> BranchPoint:
    lay = eq.lay
    a = lay.block(x, "a")
    loose = tuple((int(k), int(i)) for k, i in lay.cells[a < eq.ph.r_loose])
    P = mid_radius_P(_at(eq, s), x, DEPTHS, height)
    return BranchPoint(math.exp(s), its, dsds, float(a.min()), loose, tuple(float(q) for q in P))


def _land(eq: Equations, z_prev: np.ndarray, s_prev: float, z: np.ndarray, s: float, s_stop: float, scale: np.ndarray,
          tol: float) -> np.ndarray | None:
    """The state at exactly s_stop, by Newton at fixed d0 from the secant's
    interpolation between the last two points; None if it does not converge."""
    w = (s_stop - s_prev) / (s - s_prev)
    zz = z_prev + w * (z - z_prev)
    for _ in range(10):
        r = _at(eq, s_stop).residual(zz * scale)
        if _rms(r) < tol:
            return zz
        J, _rs = _linearise(eq, zz * scale, s_stop, scale, r)
        d = spla.spsolve(J, -r)
        if not np.all(np.isfinite(d)):
            return None
        zz = zz + d
    return zz if _rms(_at(eq, s_stop).residual(zz * scale)) < tol else None


def follow_branch(
    eq: Equations,
    x: np.ndarray,
    height: float,
    d0_stop: float = 1e-5,
    max_steps: int = 300,
    ds: float = 0.3,
    ds_max: float = 3.0,
    tol: float = 1e-8,
    max_folds: int = 4,
    keep_states: bool = False,
    log: Log = None,
    on_point: Callable[["BranchPoint", np.ndarray], bool] | None = None,
) -> Branch:
    """Follow the branch through the converged state x of eq (eq.ph.d0) towards
    smaller d0. Stops at d0_stop, after max_steps, when the corrector fails at the
    smallest step, or at the max_folds-th turning point. `ds` is the
    step in the scaled unknowns (r_s in 0.01, p in 100 Pa, speeds in u_in).
    on_point(point, state) is called at every converged point (the last: the
    state landed on d0_stop); if it returns False the continuation stops there."""
    if not eq.ph.smooth:
        raise ValueError("follow_branch needs the smooth regularisation (Physics.smooth): max() has a kink at d0")
    t0 = time.perf_counter()
    scale = ColouredJacobian(eq).typical(x)
    s = math.log(eq.ph.d0)
    z = x / scale
    v = _tangent(eq, x, s, scale)
    points = [_point(eq, x, s, 0, float(v[-1]), height)]
    folds: list[float] = []
    states = [x.copy()] if keep_states else []
    ended = "steps"
    for _ in range(max_steps):
        zz, ss, its, ok = z, s, 0, False
        for _attempt in range(8):
            zz, ss = z + ds * v[:-1], s + ds * v[-1]
            for its in range(1, 11):
                r = _at(eq, ss).residual(zz * scale)
                c = v[:-1] @ (zz - z) + v[-1] * (ss - s) - ds
                if _rms(r) < tol and abs(c) < 1e-10:
                    ok = True
                    break
                J, rs = _linearise(eq, zz * scale, ss, scale, r)
                A = sp.bmat([[J, sp.csc_matrix(rs[:, None])], [sp.csr_matrix(v[:-1][None, :]), sp.csr_matrix([[v[-1]]])]]).tocsc()
                d = spla.spsolve(A, -np.concatenate([r, [c]]))
                if not np.all(np.isfinite(d)) or abs(ss + d[-1] - s) > 0.5:
                    break  # diverging: a shorter step
                zz, ss = zz + d[:-1], ss + d[-1]
            if ok:
                break
            ds *= 0.5
        if not ok:
            ended = "corrector failed"
            break
        xn = zz * scale
        # the next predictor is the secant, not the tangent: where a face velocity
        # changes sign the upwind fluxes put a corner in the branch, and a tangent
        # oriented there can point back along the piece just left
        sec = np.concatenate([zz - z, [ss - s]])
        vn = sec / np.linalg.norm(sec)
        if vn[-1] * v[-1] < 0:
            folds.append(math.exp(ss))
        z_prev, s_prev = z, s
        z, s, v = zz, ss, vn
        p = _point(eq, xn, s, its, float(v[-1]), height)
        points.append(p)
        if keep_states:
            states.append(xn)
        if log:
            log(f"  d0 {p.d0:.5g} its {its} dlnd0/dsigma {p.dsdsigma:+.2e} r_s min {p.r_s_min:.4f} loose {len(p.loose)} P {[round(q) for q in p.P_mid]}")
        if its <= 3:
            ds = min(ds * 1.5, ds_max)
        if p.d0 > d0_stop and on_point is not None and on_point(p, xn) is False:
            ended = "stopped by the caller"
            break
        if p.d0 <= d0_stop:
            z = _land(eq, z_prev, s_prev, z, s, math.log(d0_stop), scale, tol)
            if z is None:
                ended = "d0 passed, not solved at it"
                z = zz
            else:  # the last point becomes the state at d0_stop
                s = math.log(d0_stop)
                ended = "d0 reached"
                points[-1] = _point(eq, z * scale, s, p.iterations, p.dsdsigma, height)
                if keep_states:
                    states[-1] = z * scale
                if on_point is not None:
                    on_point(points[-1], z * scale)
            break
        if len(folds) >= max_folds:
            ended = f"{len(folds)} turning points"
            break
    return Branch(points, z * scale, folds, ended, time.perf_counter() - t0, states)
