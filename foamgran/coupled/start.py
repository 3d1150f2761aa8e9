"""Physics constants of a vessel case and the state a coupled solve starts from."""

from __future__ import annotations

import math

import numpy as np

from ..vessel.model import VesselConfig
from ..vessel.slice_balance import liquid_flow_down, slice_profile
from .equations import Equations, Physics
from .grid import INLET, OUTLET


def physics_for(cfg: VesselConfig, phi_deg: float, phi_wall_deg: float, d0: float,
                viscous_nu: float | None = None) -> Physics:
    """The model's constants for a case: Mohr-Coulomb with the wall law, or (viscous_nu)
    the viscous chips with no-slip walls. An imposed inlet P sets the inflow r_s by the
    EOS inverse, as granularTwoPhaseFoam does."""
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
    the cross-section balance with the wall friction fully mobilised (the first
    row: the inflow's), both phases in plug flow with the zone's flows, p_rgh = 0."""
    lay, ph, g = eq.lay, eq.ph, eq.g
    prof = slice_profile(cfg, phi_wall_deg, ph.P_in)
    depth_c = cfg.height - g.yc
    a_row = np.interp(depth_c, prof.depth_m, prof.r_s)
    # the first row at the inflow's r_s: the inlet-load equation then holds from the
    # start. Its multiplier lam (a solid source in every cell) otherwise has to
    # make up the load's residual against the pseudo-time on r_s, and the Newton
    # step grows as 1/dt (72x164: dp 4e8 x 100 Pa at dt = 1e-6; with this start it
    # stays bounded, and the d0 = 0.1 stage takes 21 instead of 44 iterations on
    # 18x41, 24 instead of 30 on 36x82, to the same state)
    a_row[0] = ph.a_in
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
        x[lay.offsets[j] : lay.offsets[j + 1]] = [-flow(depth_f[k]) / (fr * area[k])
                                                  for k, fr in zip(kf, frac, strict=True)]
    # the outlet's liquid: the main inlet's, through the outlet's faces. (The net
    # liquid flow down a bottom cross-section is not it: inlet 3's upflow is in
    # that, and it put the liquor into the vessel through the outlet at the start.)
    j = lay.names.index("ufo")
    outlet = g.ykind[g.nz] == OUTLET
    q_f = (1 - ph.a_in) * ph.u_in * g.area_y[g.ykind[0] == INLET].sum()
    x[lay.offsets[j] : lay.offsets[j + 1]] = -q_f / ((1 - a_row[-1]) * g.area_y[outlet].sum())
    x[lay.offsets[lay.names.index("uOut")]] = q_s / (a_row[-1] * g.area_y[outlet].sum())
    return x


