"""Newton's method on the whole discrete system, with a continuation in d0.

Each step solves J dx = -R with a sparse direct solver (SuperLU), then backtracks
until the scaled residual falls and r_s stays inside [0, alpha_max). A step that
cannot be made to lower the residual is taken anyway at the smallest length if the
stage has not stalled for long (non-smooth switches: loose/packed, stick/slip, plug
edges can make a good step look bad for one iteration).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..vessel.model import VesselConfig
from ..vessel.slice_balance import liquid_flow_down, slice_profile
from .equations import Equations, Physics
from .grid import OUTLET, Grid, vessel_grid
from .jacobian import ColouredJacobian

ALPHA_MAX = 0.8


def physics_for(cfg: VesselConfig, phi_deg: float, phi_wall_deg: float, d0: float, viscous_nu: float | None = None) -> Physics:
    inlet = cfg.ports.inlet
    P_in = inlet.solid_pressure if inlet.solid_pressure is not None else cfg.eos.pressure(inlet.r_s)
    a_in = cfg.eos.r_s(P_in) if inlet.solid_pressure is not None else inlet.r_s
    return Physics(
        phi=math.radians(phi_deg),
        phi_wall=math.radians(phi_wall_deg),
        d0=d0,
        rho_s=cfg.rho_s,
        rho_f=cfg.rho_f,
        eos_C=cfg.eos.C,
        eos_n=cfg.eos.exponent,
        r_loose=cfg.eos.r_loose,
        darcy=cfg.drag.darcy,
        forchheimer=cfg.drag.forchheimer,
        u_in=inlet.velocity,
        a_in=a_in,
        P_in=P_in,
        viscous_nu=viscous_nu,
        wall_law=viscous_nu is None,
    )


def initial_state(eq: Equations, cfg: VesselConfig, phi_wall_deg: float) -> np.ndarray:
    """The slice balance's column (foamgran.vessel.slice_balance): r_s by depth from
    the cross-section balance with the wall friction fully mobilised, both phases
    in plug flow with the zone's flows, p_rgh = 0."""
    lay, ph, g = eq.lay, eq.ph, eq.g
    prof = slice_profile(cfg, phi_wall_deg, ph.P_in)
    depth_c = cfg.height - g.yc
    a_row = np.interp(depth_c, prof.depth_m, prof.r_s)
    x = np.zeros(lay.n)
    kc = lay.cells[:, 0]
    x[lay.offsets[1] : lay.offsets[2]] = a_row[kc]
    q_s = eq.q_in  # solid volume flow per radian
    area = np.array([g.area_y[g.cell[k]].sum() for k in range(g.nz)])
    depth_f = cfg.height - g.yf
    for name, flow in (("usy", lambda d: q_s), ("ufy", lambda d: liquid_flow_down(cfg, d) / (2 * math.pi))):
        j = lay.names.index(name)
        kf = lay.yfaces[:, 0]
        frac = np.interp(depth_f[kf], prof.depth_m, prof.r_s)
        frac = frac if name == "usy" else 1 - frac
        x[lay.offsets[j] : lay.offsets[j + 1]] = [-flow(depth_f[k]) / (fr * area[k]) for k, fr in zip(kf, frac)]
    j = lay.names.index("ufo")
    x[lay.offsets[j] : lay.offsets[j + 1]] = -liquid_flow_down(cfg, cfg.height - 1e-9) / (2 * math.pi) / ((1 - a_row[-1]) * area[-1])
    x[lay.offsets[7]] = q_s / (a_row[-1] * g.area_y[g.ykind[g.nz] == OUTLET].sum())
    return x


@dataclass
class StageResult:
    d0: float
    converged: bool
    iterations: int
    residual: float
    seconds: float
    history: list[float] = field(default_factory=list)


def _clip_step(x: np.ndarray, dx: np.ndarray, lay) -> float:
    """Largest fraction of dx that keeps r_s in [0, ALPHA_MAX) and moves it by at most 0.05."""
    a = x[lay.offsets[1] : lay.offsets[2]]
    da = dx[lay.offsets[1] : lay.offsets[2]]
    t = 1.0
    big = np.abs(da).max() if da.size else 0.0
    if big > 0.05:
        t = 0.05 / big
    with np.errstate(divide="ignore", invalid="ignore"):
        up = np.where(da > 0, (ALPHA_MAX - 1e-3 - a) / da, np.inf)
        lo = np.where(da < 0, (1e-3 - a) / da, np.inf)
    return float(min(t, up.min(initial=np.inf), lo.min(initial=np.inf), 1.0))


def _time_matrix(eq: Equations) -> sp.csc_matrix:
    """d/da of V (a - a_old) in both continuity rows (scaled like them): the
    pseudo-time of the volume fractions, ∂r_s/∂t + div(r_s u_s) = 0 and
    -∂r_s/∂t + div(r_f u_f) = s, momentum kept quasi-static."""
    lay = eq.lay
    kc, ic = lay.cells[:, 0], lay.cells[:, 1]
    w = eq.g.volume[kc, ic] / eq.c_scale[kc, ic]
    nc = len(kc)
    ia = np.arange(nc) + lay.offsets[1]
    ip = np.arange(nc) + lay.offsets[0]
    rows = [ia, ip]
    cols = [ia, ia]
    vals = [w, -w]
    return sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(lay.n, lay.n))


def solve_stage(
    eq: Equations,
    x: np.ndarray,
    tol: float = 1e-8,
    max_iter: int = 200,
    dt0: float = 10.0,
    log: Callable[[str], None] | None = None,
) -> tuple[np.ndarray, StageResult]:
    """Pseudo-transient continuation: each iteration one Newton step of the implicit
    Euler step of length dt, dt growing as the residual falls (switched evolution
    relaxation) until the steps are plain Newton steps."""
    jac = ColouredJacobian(eq)
    T = _time_matrix(eq)
    t0 = time.perf_counter()
    r = eq.residual(x)
    norm = float(np.linalg.norm(r) / math.sqrt(r.size))
    hist = [norm]
    it = 0
    dt = dt0
    while norm > tol and it < max_iter:
        it += 1
        J = jac(x, r)
        try:
            dx = spla.spsolve((J + T / dt).tocsc(), -r)
        except RuntimeError:
            break
        if not np.all(np.isfinite(dx)):
            break
        t = _clip_step(x, dx, eq.lay)
        accepted = False
        for _ in range(10):
            xt = x + t * dx
            rt = eq.residual(xt)
            nt = float(np.linalg.norm(rt) / math.sqrt(rt.size))
            if np.isfinite(nt) and nt < norm:
                accepted = True
                break
            t *= 0.5
        if not accepted:
            dt *= 0.25  # a shorter pseudo-time step from the same state
            hist.append(norm)
            if log:
                log(f"  d0 {eq.ph.d0:.1e} it {it:3d} refused, dt -> {dt:.3g}")
            continue
        grow = min(max(norm / nt, 0.5), 3.0)
        dt = min(dt * (grow if t == 1.0 else min(grow, 1.0)), 1e15)
        x, r, norm = xt, rt, nt
        hist.append(norm)
        if log:
            log(f"  d0 {eq.ph.d0:.1e} it {it:3d} |R| {norm:.3e} step {t:.3g} dt {dt:.3g}")
    res = StageResult(eq.ph.d0, norm <= tol, it, norm, time.perf_counter() - t0, hist)
    return x, res


def solve_continuation(
    cfg: VesselConfig,
    nr: int,
    nz: int,
    phi: float = 45.0,
    phi_wall: float | None = None,
    d0_final: float = 1e-5,
    d0_start: float = 0.1,
    factor: float = 10.0,
    tol: float = 1e-8,
    max_iter: int = 200,
    viscous_nu: float | None = None,
    wall_law: bool | None = None,
    dt0: float = 10.0,
    x0: np.ndarray | None = None,
    log: Callable[[str], None] | None = None,
) -> tuple[Grid, Equations, np.ndarray, list[StageResult]]:
    g = vessel_grid(cfg, nr, nz)
    d0 = d0_start
    ph = physics_for(cfg, phi, phi if phi_wall is None else phi_wall, d0, viscous_nu)
    if wall_law is not None:
        ph = replace(ph, wall_law=wall_law)
    eq = Equations(g, ph)
    x = initial_state(eq, cfg, 0.0 if viscous_nu is not None else ph.phi_wall * 180 / math.pi) if x0 is None else x0
    stages: list[StageResult] = []
    while True:
        eq = eq.with_physics(replace(ph, d0=d0))
        x, res = solve_stage(eq, x, tol=tol, max_iter=max_iter, dt0=dt0, log=log)
        stages.append(res)
        if log:
            log(f"stage d0 {d0:.1e}: {'converged' if res.converged else 'NOT converged'} in {res.iterations} its, {res.seconds:.1f} s")
        if not res.converged or viscous_nu is not None or d0 <= d0_final * (1 + 1e-9):
            break
        d0 = max(d0 / factor, d0_final)
    return g, eq, x, stages
