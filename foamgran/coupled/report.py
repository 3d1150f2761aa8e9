"""Numbers from a coupled solution: P along mid-radius and per-phase mass balance."""

from __future__ import annotations

import math

import numpy as np

from .equations import Equations, fields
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


def mass_balance(eq: Equations, x: np.ndarray) -> dict[str, float]:
    """(in - out) / in for each phase, whole vessel (m^3/s of the full 2 pi vessel)."""
    g, ph = eq.g, eq.ph
    f = fields(x, eq.lay, ph)
    a = f["a"]
    ay = np.broadcast_to(g.area_y, (g.nz + 1, g.nr))
    top = g.ykind == INLET
    out = g.ykind == OUTLET
    a_out = a[g.nz - 1][out[g.nz]]
    s_in = float((ph.a_in * ph.u_in * ay[top]).sum())
    s_out = float((a_out * f["uOut"] * ay[out]).sum())
    vol = g.volume
    f_in = float(((1 - ph.a_in) * ph.u_in * ay[top]).sum() + (g.source * vol).sum() + (f["ufy"] * ay)[g.ykind == INLET3].sum())
    area_r = g.rf[None, :] * g.dy[:, None]
    f_out = float((f["ufr"] * area_r)[g.rkind == SCREEN].sum() + ((1 - a_out) * (-f["ufy"][out])).dot(ay[out]))
    two_pi = 2 * math.pi
    return {
        "solid_in_m3_s": s_in * two_pi,
        "solid_imbalance": (s_in - s_out) / s_in,
        "liquid_in_m3_s": f_in * two_pi,
        "liquid_imbalance": (f_in - f_out) / f_in,
    }
