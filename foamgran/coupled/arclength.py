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
Delta = d0 where the Jacobian jumps. It is a chord method: the LU of one
Jacobian serves the iterations after it, and of later steps, until the residual
falls by less than CHORD_RATE in an iteration; the arclength row is eliminated by
bordering, with iterative refinement for the nearly singular J at a fold. The
chord steps of one LU are Anderson-mixed (_Anderson): on 36x82 (default case
file) the branch took 1239 corrector iterations instead of 1961, to the same
state. On 72x164 a Jacobian and its LU take ~0.75 s (~0.35 s for the coloured
Jacobian, 0.40 s for MUMPS's single-precision LU; SuperLU's double one took 4.3 s);
a chord iteration (a residual, a triangular solve, a product with J, the mixing)
~0.03 s.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp

from . import sparse_lu
from .equations import Equations
from .jacobian import ColouredJacobian
from .newton import Log, rms
from .report import mid_radius_P

DEPTHS = (0.5, 3.0, 6.0, 9.0, 11.5)  # mid-radius P samples (m below the top)
# corrector: a new Jacobian LU when the residual fell by less than this factor in
# the last iteration. With single-precision LUs, points to 1e-6 and steps to 4.5
# (case_run), a 72x164 Jacobian and LU cost ~28 chord iterations; 72x164 (zones,
# without the slip) took 1051 iterations and 74 LUs at 0.65, 1144 and 62 at 0.75,
# 1191 and 64 at 0.8; 36x82 (default case file) 754 / 79, 763 / 71, 829 / 65; the
# same end states. (Before, with SuperLU, on 36x82 0.65 took 42 LUs and 0.5 79,
# and 0.8 left the steps too small)
CHORD_RATE = 0.75
MAX_CORRECTOR = 30  # corrector iterations per attempt at one step
ATTEMPTS = 8  # attempts at one step, each with half the last one's length, before the tangent is taken again
MAX_LUS = 10  # Jacobian LUs per attempt
GROW_ITERATIONS = 6  # a step that took at most this many iterations lets the next grow
REFINEMENTS = 3  # of a bordered solve (_Factored.bordered)
ANDERSON_DEPTH = 5  # chord steps mixed (_Anderson); 0: plain chord steps
# a converged corrector point farther than max(JUMP_STEPS ds, JUMP_UNITS) (scaled
# unknowns) from its predictor is refused and the step halved
JUMP_STEPS, JUMP_UNITS = 2.0, 1.0
# the corrector's LUs are factored in single precision (sparse_lu.LU): a chord
# step is an approximate Newton step anyway, and on 72x164 a single LU takes 0.34 s
# instead of 0.53 s and its solve 19 ms instead of 27 ms. Its bordered solve is
# refined to STEP_RTOL of the residual (inexact Newton; single precision gives
# ~1e-3 in one solve); where the refinement cannot reach that (near a fold), the
# same J is factored again in double
SINGLE = True
STEP_RTOL = 1e-2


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
    factorizations: int = 0  # Jacobian LUs built
    restarts: int = 0  # steps taken again from the tangent after every step from the secant failed


class _Factored:
    """The LU of a column-scaled Jacobian dR/dz and its bordered solve.

    The arclength system [[J, R_s], [t_z, t_s]] is solved by bordering (two solves
    with J's LU and the constraint eliminated by hand), so that an LU does not
    hold one step's tangent (the bordered matrix's dense last row) and can serve
    the steps after it. It is reused by later corrector iterations (chord steps)
    until their residual stops falling fast."""

    def __init__(self, J: sp.csc_matrix, rs: np.ndarray | None = None, single: bool = False) -> None:
        self.J = J.tocsc()
        self.single = single
        try:
            self.lu: sparse_lu.LU | None = sparse_lu.LU(self.J, single)
        except RuntimeError:  # singular (a diverging iterate's J): its solves are NaN, which fails the attempt
            self.lu = None
        # dR/ds where J was taken: the chord keeps it with J (the bordered matrix's
        # last column), and J^-1 R_s with it, so a chord iteration needs one solve
        self.rs = rs
        self._b: tuple[np.ndarray, np.ndarray] | None = None  # (R_s, J^-1 R_s)

    def solve(self, b: np.ndarray) -> np.ndarray:
        return self.lu.solve(b) if self.lu is not None else np.full(np.shape(b), np.nan)

    def solve_rs(self, rs: np.ndarray) -> np.ndarray:
        """J^-1 rs, kept for the last rs it was asked for."""
        if self._b is None or self._b[0] is not rs:
            self._b = (rs, self.solve(rs))
        return self._b[1]

    def bordered(self, r: np.ndarray, rs: np.ndarray, tz: np.ndarray, ts: float, c: float,
                 rtol: float = 1e-10) -> tuple[np.ndarray, float]:
        """(dz, ds) with J dz + R_s ds = -r and tz . dz + ts ds = -c, to a residual
        of rtol |r|. Near a fold J is almost singular and plain bordering loses
        digits; a few rounds of iterative refinement on the whole system win them
        back."""
        dz, dss, met = self._bordered(r, rs, tz, ts, c, rtol)
        if not met and self.single:  # single precision lost too much (near a fold): the same J in double
            self.single, self._b = False, None
            try:
                self.lu = sparse_lu.LU(self.J)
            except RuntimeError:
                self.lu = None
            dz, dss, _ = self._bordered(r, rs, tz, ts, c, rtol)
        return dz, dss

    def _bordered(self, r: np.ndarray, rs: np.ndarray, tz: np.ndarray, ts: float, c: float,
                  rtol: float) -> tuple[np.ndarray, float, bool]:
        b = self.solve_rs(rs)
        den = ts - tz @ b
        dz, dss = np.zeros_like(r), 0.0
        er, ec = -r, -c
        target = rtol * np.linalg.norm(r)
        for _ in range(REFINEMENTS + 1):
            a = self.solve(er)
            e = (ec - tz @ a) / den
            dz, dss = dz + a - e * b, dss + e
            er = -r - (self.J @ dz + rs * dss)
            ec = -c - (tz @ dz + ts * dss)
            if np.linalg.norm(er) <= target:
                return dz, float(dss), True
        return dz, float(dss), bool(np.linalg.norm(er) <= target)


class _Anderson:
    """Anderson mixing of the chord steps of one LU: with d_k the chord step from
    y_k, y_k+1 = y_k + d_k - (dY + dD) gamma, gamma the least-squares fit of d_k by
    the last `depth` differences dD of the steps (dY: of the iterates). A chord
    iteration is a fixed-point iteration that converges linearly; the mixing
    takes out the slow directions the differences have seen. The steps of an
    arclength attempt all meet its (linear) constraint, so their affine
    combinations do too."""

    def __init__(self, depth: int) -> None:
        self.depth = depth
        self.reset()

    def reset(self) -> None:
        """A new LU: the differences were of another map."""
        self.y: np.ndarray | None = None
        self.d: np.ndarray | None = None
        self.dY: list[np.ndarray] = []
        self.dD: list[np.ndarray] = []
        self.G = np.zeros((0, 0))  # dD's Gram matrix, kept as columns come and go

    def next(self, y: np.ndarray, d: np.ndarray) -> np.ndarray:
        if self.depth == 0:
            return y + d
        if self.y is not None:
            new = d - self.d
            g = np.array([c @ new for c in self.dD] + [new @ new])
            m = len(self.dD)
            G = np.empty((m + 1, m + 1))
            G[:m, :m], G[m, :], G[:, m] = self.G, g, g
            self.dY.append(y - self.y)
            self.dD.append(new)
            if len(self.dY) > self.depth:
                self.dY.pop(0)
                self.dD.pop(0)
                G = G[1:, 1:]
            self.G = G
        self.y, self.d = y, d
        if not self.dD:
            return y + d
        # the least-squares fit of d by the differences, by the normal equations:
        # 5 dot products of n-vectors per iteration instead of a QR of an n x 5
        # matrix (3.4 ms on 72x164 with the stacking, ~0.5 ms); rcond 1e-14 on
        # the Gram matrix is 1e-7 on the differences, plenty for a mixing
        gamma = np.linalg.lstsq(self.G, np.array([c @ d for c in self.dD]), rcond=1e-14)[0]
        out = y + d
        for gm, dy, dd in zip(gamma, self.dY, self.dD, strict=True):
            out -= gm * (dy + dd)
        return out


def _chord_verdict(norm: float, prev: float, age: int, built: int) -> str:
    """After a chord iteration's residual norm (prev: the one before): "keep" the
    LU, build a "new" one, or "stop" (the step of an LU built at the last iterate
    made the residual worse, or MAX_LUS were built)."""
    if norm <= CHORD_RATE * prev:
        return "keep"
    if built and age == 1 and norm >= prev or built == MAX_LUS:
        return "stop"
    return "new"


def _jacobian(eq: Equations, x: np.ndarray, s: float, scale: np.ndarray, r: np.ndarray) -> sp.csc_matrix:
    """Column-scaled Jacobian dR/dz at (x, s), R(x, s) = r. Called only once r has
    been found not converged: a Jacobian costs 65 residuals (jacobian.py)."""
    J = ColouredJacobian(_at(eq, s))(x, r, picard=False)  # CSC
    J.data *= np.repeat(scale, np.diff(J.indptr))  # J diag(scale), without a sparse product
    return J


def _ds_derivative(eq: Equations, x: np.ndarray, s: float, r: np.ndarray) -> np.ndarray:
    """dR/ds at (x, s) by a one-sided difference (one residual)."""
    h = 1e-5
    return (_at(eq, s + h).residual(x) - r) / h


def _tangent(lu: _Factored) -> np.ndarray:
    """Unit tangent (dz, ds) of the branch where lu's J and R_s were taken, towards
    smaller d0."""
    tz = -lu.solve_rs(lu.rs)
    v = np.concatenate([tz, [1.0]])
    v /= np.linalg.norm(v)
    return -v if v[-1] > 0 else v


def _tangent_at(eq: Equations, x: np.ndarray, s: float, scale: np.ndarray) -> tuple[_Factored, np.ndarray]:
    """The double-precision LU of the Jacobian at the converged state x (s = ln d0)
    and the branch's unit tangent there, towards smaller d0."""
    r = _at(eq, s).residual(x)  # at exp(ln d0), as every later residual (else the differences see the rounding)
    lu = _Factored(_jacobian(eq, x, s, scale, r), _ds_derivative(eq, x, s, r))
    return lu, _tangent(lu)


def _at(eq: Equations, s: float) -> Equations:
    return eq.with_physics(replace(eq.ph, d0=math.exp(s)))


def _point(eq: Equations, x: np.ndarray, s: float, its: int, dsds: float, height: float) -> BranchPoint:
    lay = eq.lay
    a = lay.block(x, "a")
    loose = tuple((int(k), int(i)) for k, i in lay.cells[a < eq.ph.r_loose])
    P = mid_radius_P(_at(eq, s), x, DEPTHS, height)
    return BranchPoint(math.exp(s), its, dsds, float(a.min()), loose, tuple(float(q) for q in P))


def _land(eq: Equations, lu: _Factored, z_prev: np.ndarray, s_prev: float, z: np.ndarray, s: float, s_stop: float,
          scale: np.ndarray, tol: float) -> tuple[np.ndarray | None, int]:
    """The state at exactly s_stop, by chord-Newton at fixed d0 (None if it does not
    converge), and the LUs it built. It starts from the secant's interpolation
    between the last two points and, where that fails, from the nearer of the two
    (measured: a 72x164 landing from the interpolation stopped, a fresh LU's step
    making the residual worse; from the point 0.3 % above d0 Newton took 6)."""
    w = (s_stop - s_prev) / (s - s_prev)
    built = 0
    for start in (z_prev + w * (z - z_prev), z_prev if w < 0.5 else z):
        zz, n = _chord_newton(eq, lu, start, s_stop, scale, tol)
        built += n
        if zz is not None:
            return zz, built
    return None, built


def _too_slow(norm: float, prev: float, tol: float, left: int) -> bool:
    """At the rate norm / prev, more than `left` iterations to get below tol."""
    rate = norm / prev
    return rate > 0 and math.log(tol / norm) / math.log(rate) > left


def _chord_newton(eq: Equations, lu: _Factored, zz: np.ndarray, s: float, scale: np.ndarray,
                  tol: float) -> tuple[np.ndarray | None, int]:
    """Chord-Newton at fixed s from zz with lu, new LUs by the chord rule: the state
    (None if it does not converge) and the LUs built."""
    e = _at(eq, s)
    prev, age, built = math.inf, -1, 0
    for k in range(MAX_CORRECTOR):
        r = e.residual(zz * scale)
        norm = rms(r)
        if norm < tol:
            return zz, built
        verdict = _chord_verdict(norm, prev, age, built)
        if verdict == "stop":
            return None, built
        if verdict == "keep" and age >= 3 and built < MAX_LUS and _too_slow(norm, prev, tol, MAX_CORRECTOR - k - 1):
            # contracting for 3 iterations, but too slowly to reach tol in those left (36x82,
            # the pipe-radius zones: both landings went at 0.71 per iteration and
            # stopped at 1.3e-8 and 5.3e-8 of 1e-8): an LU at this iterate
            verdict = "new"
        if verdict == "new":
            lu, age, built = _Factored(_jacobian(eq, zz * scale, s, scale, r), single=SINGLE), 0, built + 1
        d = lu.solve(-r)
        if not np.all(np.isfinite(d)):
            return None, built
        zz, prev, age = zz + d, norm, age + 1
    return None, built


def follow_branch(
    eq: Equations,
    x: np.ndarray,
    height: float,
    d0_stop: float = 1e-5,
    max_steps: int = 300,
    ds: float = 0.3,
    ds_max: float = 3.0,
    tol: float = 1e-8,
    point_tol: float | None = None,
    max_folds: int = 4,
    keep_states: bool = False,
    log: Log = None,
    on_point: Callable[[BranchPoint, np.ndarray], bool] | None = None,
    chord: bool = True,
    anderson: int = ANDERSON_DEPTH,
) -> Branch:
    """Follow the branch through the converged state x of eq (eq.ph.d0) towards
    smaller d0. Stops at d0_stop, after max_steps, when the corrector fails at the
    smallest step (along the secant, then once more along the tangent taken
    again at the last point), or at the max_folds-th turning point. `ds` is the
    step in the scaled unknowns (r_s in 0.01, p in 100 Pa, speeds in u_in).
    point_tol: the residual to which the points before d0_stop are converged
    (default tol; the state at d0_stop is always converged to tol).
    on_point(point, state) is called at every converged point (the last: the
    state landed on d0_stop); if it returns False the continuation stops there.
    chord: reuse a Jacobian's LU while the corrector's residual falls by at least
    CHORD_RATE per iteration (False: a new LU at every corrector iteration);
    anderson: the depth of the chord steps' Anderson mixing (0: none)."""
    if not eq.ph.smooth:
        raise ValueError("follow_branch needs the smooth regularisation (Physics.smooth): max() has a kink at d0")
    t0 = time.perf_counter()
    point_tol = tol if point_tol is None else max(point_tol, tol)
    scale = ColouredJacobian(eq).typical(x)
    s = math.log(eq.ph.d0)
    z = x / scale
    lu, v = _tangent_at(eq, x, s, scale)
    factorizations = 1
    points = [_point(eq, x, s, 0, float(v[-1]), height)]
    folds: list[float] = []
    states = [x.copy()] if keep_states else []
    ended = "steps"
    ds_start = ds
    restarts = 0
    for _ in range(max_steps):
        zz, ss, its, ok = z, s, 0, False
        for attempt in range(2 * ATTEMPTS):
            if attempt == ATTEMPTS:
                # every step from the secant failed: near a turning point it can
                # point off the branch. Once more from the tangent at the last
                # point (its own J, in double), oriented along the secant, from
                # the first step's length (72x164, zones, with the slip: the run
                # ended "corrector failed" at d0 = 8.7e-4 with the cap 12; from
                # that point and a fresh tangent the branch went on through two
                # turning points to 1e-5)
                lu, t = _tangent_at(eq, z * scale, s, scale)
                factorizations += 1
                restarts += 1
                v, ds = (t if t @ v >= 0 else -t), min(ds_start, ds_max)
                if log:
                    log(f"  d0 {math.exp(s):.5g}: the steps from the secant failed; from the tangent, ds {ds:.3g}")
            zz, ss = z + ds * v[:-1], s + ds * v[-1]
            pred = np.append(zz, ss)
            prev, age, built = math.inf, -1, 0  # age: iterations since lu was built (read once built)
            mix = _Anderson(anderson if chord else 0)
            for its in range(1, (MAX_CORRECTOR if chord else 10) + 1):  # noqa: B007 (read after the loop)
                r = _at(eq, ss).residual(zz * scale)
                c = v[:-1] @ (zz - z) + v[-1] * (ss - s) - ds
                norm = rms(r)
                if norm < point_tol and abs(c) < 1e-10:
                    # a corrector that lands far from its predictor has left the
                    # branch: a shorter step. (36x82, default case file, from a
                    # first stage 8e-9 from another: 3.4 scaled units from a step
                    # of 0.36, after which d0 rose past the second turning point
                    # without end, at point_tol 1e-6 and at 1e-8 alike; the runs
                    # that stayed on the branch moved at most 0.6)
                    ok = float(np.linalg.norm(np.append(zz, ss) - pred)) <= max(JUMP_STEPS * ds, JUMP_UNITS)
                    break
                verdict = _chord_verdict(norm, prev, age, built) if chord else "new"
                if verdict == "stop":
                    break  # a shorter step
                if verdict == "new":
                    lu, age, built = _Factored(_jacobian(eq, zz * scale, ss, scale, r),
                                               _ds_derivative(eq, zz * scale, ss, r),
                                               SINGLE), 0, built + 1
                    factorizations += 1
                    mix.reset()
                dz, dss = lu.bordered(r, lu.rs, v[:-1], float(v[-1]), c, STEP_RTOL)
                age += 1
                y = mix.next(np.append(zz, ss), np.append(dz, dss))
                if not np.all(np.isfinite(y)) or abs(y[-1] - s) > 0.5:
                    break  # diverging: a shorter step
                zz, ss, prev = y[:-1], float(y[-1]), norm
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
            log(f"  d0 {p.d0:.5g} its {its} LUs {factorizations} ds {ds:.3g} dlnd0/dsigma {p.dsdsigma:+.2e} r_s min "
                f"{p.r_s_min:.4f} "
                f"loose {len(p.loose)} P {[round(q) for q in p.P_mid]}")
        if its <= (GROW_ITERATIONS if chord else 3):
            ds = min(ds * 1.5, ds_max)
        if p.d0 > d0_stop and on_point is not None and on_point(p, xn) is False:
            ended = "stopped by the caller"
            break
        if p.d0 <= d0_stop:
            landed, built = _land(eq, lu, z_prev, s_prev, z, s, math.log(d0_stop), scale, tol)
            factorizations += built
            if landed is None:
                ended = "d0 passed, not solved at it"
            else:  # the last point becomes the state at d0_stop
                z, s = landed, math.log(d0_stop)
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
    return Branch(points, z * scale, folds, ended, time.perf_counter() - t0, states, factorizations, restarts)
