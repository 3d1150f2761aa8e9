"""Numbers from a coupled solution: P along mid-radius, the flow through every
port, the per-phase mass balance and the cell-by-cell continuity error."""

from __future__ import annotations

import math

import numpy as np

from .equations import Equations, fields, volume_fluxes
from .grid import INLET, INLET3, OUTLET, SCREEN


def mid_radius_P(eq: Equations, x: np.ndarray, depths: tuple[float, ...], height: float) -> list[float]:
    """P (Pa) in the cell nearest to half the local vessel radius at each depth."""
    g = eq.g
    f = fields(x, eq.lay, eq.ph)
    P = eq.ph.P(f["a"])
    out = []
    for d in depths:
        k = int(np.argmin(np.abs((height - g.yc) - d)))
        r_mid = 0.5 * g.rf[int(g.cell[k].sum())]
        i = int(np.argmin(np.abs(g.rc - r_mid)))
        out.append(float(P[k, i]))
    return out


def port_flows(eq: Equations, x: np.ndarray) -> dict[str, dict[str, float]]:
    """Mass flow of each phase through every port of the whole vessel (kg/s,
    positive out), keyed as the OpenFOAM case's patches, plus "sources" (inlets 1
    and 2, which the mesh holds as volume sources): what granularTwoPhaseFoam
    logs as "Port ..." lines."""
    g, ph = eq.g, eq.ph
    qs_r, qf_r, qs_y, qf_y, _ = volume_fluxes(g, ph, fields(x, eq.lay, ph))
    w_s, w_f = 2 * math.pi * ph.rho_s, 2 * math.pi * ph.rho_f

    def flow(q: np.ndarray, where: np.ndarray, sign: float) -> float:
        return sign * float(q[where].sum())

    top = np.zeros_like(g.ykind, dtype=bool)
    top[0] = g.ykind[0] == INLET
    bottom = np.zeros_like(g.ykind, dtype=bool)
    bottom[g.nz] = True
    out = {
        # through the top the flow out is upward (+y), through the bottom downward
        "inlet": {"solid_kg_s": w_s * flow(qs_y, top, 1.0), "liquid_kg_s": w_f * flow(qf_y, top, 1.0)},
        "outlet": {"solid_kg_s": w_s * flow(qs_y, bottom & (g.ykind == OUTLET), -1.0),
                   "liquid_kg_s": w_f * flow(qf_y, bottom & (g.ykind == OUTLET), -1.0)},
        "inlet3": {"solid_kg_s": 0.0, "liquid_kg_s": w_f * flow(qf_y, bottom & (g.ykind == INLET3), -1.0)},
    }
    screen_rows = np.array([name or "" for name in g.row_screen])
    for name in sorted({n for n in g.row_screen if n}):
        rows = (screen_rows == name)[:, None] & (g.rkind == SCREEN)
        out[name] = {"solid_kg_s": 0.0, "liquid_kg_s": w_f * flow(qf_r, rows, 1.0)}
    out["wall"] = {"solid_kg_s": 0.0, "liquid_kg_s": 0.0}  # the residual puts no flux through a wall
    out["sources"] = {"solid_kg_s": 0.0, "liquid_kg_s": -w_f * float((g.source * g.volume).sum())}
    return out


def mass_balance(eq: Equations, x: np.ndarray) -> dict[str, float]:
    """(in - out) / in for each phase over the whole vessel, from port_flows
    (the volume flows in m^3/s of the full 2 pi vessel)."""
    return balance_of(port_flows(eq, x), eq.ph.rho_s, eq.ph.rho_f)


def balance_of(ports: dict[str, dict[str, float]], rho_s: float, rho_f: float) -> dict[str, float]:
    """mass_balance of port flows already computed."""
    out: dict[str, float] = {}
    for phase, rho in (("solid", rho_s), ("liquid", rho_f)):
        vals = [p[f"{phase}_kg_s"] for p in ports.values()]
        inflow = -sum(v for v in vals if v < 0)
        outflow = sum(v for v in vals if v > 0)
        out[f"{phase}_in_m3_s"] = inflow / rho
        out[f"{phase}_imbalance"] = (inflow - outflow) / inflow
    return out


def continuity_errors(eq: Equations, x: np.ndarray) -> dict[str, float]:
    """Each phase's cell-by-cell continuity error: the sum over the cells of
    |net volume flux out| (the liquid's less its source) over the phase's volume
    inflow, granularTwoPhaseFoam's measure (massBalance.H). The fluxes are the
    residual's (equations.volume_fluxes), without its uniform solid source lam:
    the error of the state's own fluxes, not of the equations it solves."""
    g, ph = eq.g, eq.ph
    qs_r, qf_r, qs_y, qf_y, _ = volume_fluxes(g, ph, fields(x, eq.lay, ph))
    net_s = (qs_r[:, 1:] - qs_r[:, :-1]) + (qs_y[:-1] - qs_y[1:])
    net_f = (qf_r[:, 1:] - qf_r[:, :-1]) + (qf_y[:-1] - qf_y[1:]) - g.source * g.volume
    mb = mass_balance(eq, x)  # inflows of the whole vessel; the fluxes are per radian
    out: dict[str, float] = {}
    for phase, net in (("solid", net_s), ("liquid", net_f)):
        inflow = mb[f"{phase}_in_m3_s"] / (2 * math.pi)
        out[phase] = float(np.abs(net[g.cell]).sum() / inflow)
    return out
