"""Newton's method on the whole discrete system, with a continuation in d0.

Two globalisations, both with a pseudo-time on r_s only (the volume fractions
follow the compaction that unbalanced forces drive; momentum stays quasi-static):
  solve_stage: one Newton step per pseudo-time step, dt growing as the residual
    falls (switched evolution relaxation), each step backtracked until the scaled
    residual falls;
  march: implicit Euler steps each solved by Newton, dt growing after easy steps.
Each linear solve is sparse direct (sparse_lu: MUMPS, or SciPy's SuperLU). r_s is kept in
[a_min, ALPHA_MAX) and moves by at most max_da per step.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp

from ..vessel.model import VesselConfig
from . import sparse_lu
from .equations import Equations
from .grid import Grid, vessel_grid
from .jacobian import ColouredJacobian
from .start import initial_state, physics_for

ALPHA_MAX = 0.8
Log = Callable[[str], None] | None
# called after every accepted Newton step: (iterations so far, rms of the scaled residual)
Monitor = Callable[[int, float], None] | None


@dataclass
class StageResult:
    d0: float
    converged: bool
    iterations: int  # Newton iterations (linear solves)
    residual: float  # rms of the scaled residual at the end
    seconds: float
    method: str = "newton"
    history: list[float] = field(default_factory=list)


@dataclass(frozen=True)
class Controls:
    """What both globalisations share: the steady tolerance (rms of the scaled
    residual), Picard or exact Newton in the rheology, and r_s's floor and
    largest change per step."""

    tol: float = 1e-8
    picard: bool = False
    a_min: float = 1e-3
    max_da: float = 0.05
    # Picard steps: exact Newton from where a full Picard step leaves the residual
    # below this (0: Picard to the end). Picard's tail is linear (72x164 first
    # stage: x0.6 per iteration from 1e-2 to 1e-8, 30 iterations)
    exact_below: float = 0.0


def rms(r: np.ndarray) -> float:
    return float(np.linalg.norm(r) / math.sqrt(r.size))


def _step_length(dx: np.ndarray, lay, max_da: float) -> float:
    """Fraction of dx that moves no r_s by more than max_da."""
    da = dx[lay.offsets[1] : lay.offsets[2]]
    big = float(np.abs(da).max()) if da.size else 0.0
    return 1.0 if big <= max_da else max_da / big


def _project(x: np.ndarray, lay, a_min: float) -> np.ndarray:
    """r_s clipped into [a_min, ALPHA_MAX - 1e-3]."""
    y = x.copy()
    sl = slice(lay.offsets[1], lay.offsets[2])
    y[sl] = np.clip(y[sl], a_min, ALPHA_MAX - 1e-3)
    return y


def _time_matrix(eq: Equations) -> sp.csc_matrix:
    """d/dr_s of V (r_s - r_s,old) in both continuity rows (scaled like them):
    dr_s/dt + div(r_s u_s) = 0 and -dr_s/dt + div(r_f u_f) = s."""
    lay = eq.lay
    kc, ic = lay.cells[:, 0], lay.cells[:, 1]
    w = eq.g.volume[kc, ic] / eq.c_scale[kc, ic]
    ia = np.arange(len(kc)) + lay.offsets[1]
    ip = np.arange(len(kc)) + lay.offsets[0]
    return sp.csc_matrix((np.concatenate([w, -w]), (np.concatenate([ia, ip]), np.concatenate([ia, ia]))),
                         shape=(lay.n, lay.n))


def solve_stage(eq: Equations, x: np.ndarray, ctl: Controls, max_iter: int = 200, dt0: float = 10.0, log: Log = None,
                monitor: Monitor = None) -> tuple[np.ndarray, StageResult]:
    """Pseudo-transient continuation (one Newton step per pseudo-time step)."""
    tol, picard, a_min, max_da = ctl.tol, ctl.picard, ctl.a_min, ctl.max_da
    jac = ColouredJacobian(eq)
    T = _time_matrix(eq)
    t0 = time.perf_counter()
    r = eq.residual(x)
    norm = rms(r)
    hist = [norm]
    it = 0
    dt = dt0
    while norm > tol and it < max_iter:
        it += 1
        J = jac(x, r, picard=picard)
        dx = sparse_lu.solve(J + T / dt, -r)
        if not np.all(np.isfinite(dx)):
            break
        t = _step_length(dx, eq.lay, max_da)
        accepted = False
        for _ in range(10):
            xt = _project(x + t * dx, eq.lay, a_min)
            rt = eq.residual(xt)
            nt = rms(rt)
            if np.isfinite(nt) and nt < norm:
                accepted = True
                break
            t *= 0.5
        if not accepted:
            dt *= 0.25  # a shorter pseudo-time step from the same state
            hist.append(norm)
            if log:
                log(f"  d0 {eq.ph.d0:.3g} it {it:3d} refused, dt -> {dt:.3g}")
            if dt < 1e-6:
                break
            continue
        grow = min(max(norm / nt, 0.5), 3.0)
        dt = min(dt * (grow if t == 1.0 else min(grow, 1.0)), 1e15)
        if picard and t == 1.0 and nt < ctl.exact_below:
            picard = False
            if log:
                log(f"  d0 {eq.ph.d0:.3g} it {it:3d}: exact Newton from here (|R| {nt:.3e} < {ctl.exact_below:g})")
        x, r, norm = xt, rt, nt
        hist.append(norm)
        if log:
            log(f"  d0 {eq.ph.d0:.3g} it {it:3d} |R| {norm:.3e} step {t:.3g} dt {dt:.3g}")
        if monitor:
            monitor(it, norm)
    return x, StageResult(eq.ph.d0, norm <= tol, it, norm, time.perf_counter() - t0, "newton", hist)


def march(
    eq: Equations, x: np.ndarray, ctl: Controls, dt0: float = 1.0, max_steps: int = 150, newton_tol: float = 1e-6,
    newton_iter: int = 12, log: Log = None,
    monitor: Monitor = None,
) -> tuple[np.ndarray, StageResult]:
    """Implicit Euler in pseudo-time, each step solved by Newton to newton_tol
    (relative to the step's first residual); dt grows by 1.5 after a solved step
    and is quartered after a failed one; ends when the steady residual is below tol."""
    tol, picard, a_min, max_da = ctl.tol, ctl.picard, ctl.a_min, ctl.max_da
    jac = ColouredJacobian(eq)
    T = _time_matrix(eq)
    t0 = time.perf_counter()
    norm = rms(eq.residual(x))
    hist = [norm]
    dt, steps, its = dt0, 0, 0
    while norm > tol and steps < max_steps and dt > 1e-8:
        steps += 1
        x_old = x
        y = x.copy()

        def step_residual(z: np.ndarray, x_old: np.ndarray = x_old, dt: float = dt) -> np.ndarray:
            return eq.residual(z) + T @ (z - x_old) / dt

        ry = step_residual(y)
        first = float(np.linalg.norm(ry))
        solved = rms(ry) <= tol
        for _ in range(newton_iter):
            its += 1
            dy = sparse_lu.solve(jac(y, None, picard=picard) + T / dt, -ry)
            if not np.all(np.isfinite(dy)):
                break
            s = _step_length(dy, eq.lay, max_da)
            n_y = float(np.linalg.norm(ry))
            for _ in range(8):
                yt = _project(y + s * dy, eq.lay, a_min)
                rtt = step_residual(yt)
                if np.isfinite(rtt).all() and np.linalg.norm(rtt) < n_y:
                    break
                s *= 0.5
            else:
                break
            y, ry = yt, rtt
            if np.linalg.norm(ry) <= newton_tol * first or rms(ry) <= tol:
                solved = True
                break
        if not solved:
            dt *= 0.25
            if log:
                log(f"  d0 {eq.ph.d0:.3g} step {steps:3d} not solved, dt -> {dt:.3g}")
            continue
        x = y
        norm = rms(eq.residual(x))
        hist.append(norm)
        if log:
            log(f"  d0 {eq.ph.d0:.3g} step {steps:3d} dt {dt:.3g} |R| {norm:.3e}")
        if monitor:
            monitor(its, norm)
        dt = min(dt * 1.5, 1e12)
    return x, StageResult(eq.ph.d0, norm <= tol, its, norm, time.perf_counter() - t0, "march", hist)


def solve_continuation(
    cfg: VesselConfig,
    nr: int,
    nz: int,
    phi: float = 45.0,
    phi_wall: float | None = None,
    d0_final: float = 1e-5,
    d0_start: float = 0.1,
    factor: float = 1.1,
    viscous_nu: float | None = None,
    smooth: bool = False,
    eta_mean: str = "harmonic",
    picard: bool = True,
    a_min_first: float | None = None,
    a_min: float = 0.2,
    tol: float = 1e-8,
    max_iter: int = 60,
    x0: np.ndarray | None = None,
    march_fallback: bool = True,
    log: Log = None,
    monitor: Monitor = None,
) -> tuple[Grid, Equations, np.ndarray, list[StageResult]]:
    """Solve a vessel case: viscous chips in one stage; Mohr-Coulomb from d0_start
    down to d0_final by factor, each stage from the last. The first stage starts from
    the slice balance's column with r_s held at or above a_min_first (default: just
    above the loose limit, since from that start Newton otherwise empties cells it
    cannot refill); later stages allow r_s down to a_min. A stage that the Newton
    steps do not converge is tried again by the implicit-Euler march from the last
    converged state (unless march_fallback is False); the run stops at the first
    stage neither converges. eta_mean: the corner mean of r_s eta (Physics).
    monitor: called after every accepted step with the stage's iterations so far.
    Returns the grid, the equations and state of the last converged stage (the
    start, if none) and every stage's result."""
    g = vessel_grid(cfg, nr, nz)
    ph = replace(physics_for(cfg, phi, phi if phi_wall is None else phi_wall, d0_start, viscous_nu), smooth=smooth,
                 eta_mean=eta_mean)
    eq = Equations(g, ph)
    if a_min_first is None:
        a_min_first = ph.r_loose + 1e-3
    x = initial_state(eq, cfg, 0.0 if viscous_nu is not None else math.degrees(ph.phi_wall)) if x0 is None else x0
    stages: list[StageResult] = []
    d0 = d0_start
    eq_done = eq
    while True:
        eq = eq.with_physics(replace(ph, d0=d0))
        floor = a_min_first if not stages else a_min
        xs, res = solve_stage(eq, x, Controls(tol, picard, floor), max_iter=max_iter, log=log, monitor=monitor)
        if not res.converged and stages and march_fallback:
            xs, res2 = march(eq, x, Controls(tol, False, floor), log=log, monitor=monitor)
            res2.iterations += res.iterations
            res2.seconds += res.seconds
            res = res2
        stages.append(res)
        if log:
            log(f"stage d0 {d0:.3g}: {'converged' if res.converged else 'NOT converged'} ({res.method}) in "
                f"{res.iterations} iterations, {res.seconds:.1f} s")
        if not res.converged:
            break  # x, eq_done: the last converged stage
        x, eq_done = xs, eq
        if viscous_nu is not None or d0 <= d0_final * (1 + 1e-9):
            break
        d0 = max(d0 / factor, d0_final)
    return g, eq_done, x, stages
