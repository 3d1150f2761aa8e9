"""How much bed stress the liquor of an axis source takes from the chips around it.

Liquid inlets 1 and 2 put liquor into the bed through a small zone of cells on
the axis. The liquor spreads out of that zone through the chips, and its drag
pushes them away from it. In a plug (no shear) the chips can only hold that
push with the gradient of their bed stress Pi = r_s P, so along a horizontal
ray from the zone,

    dPi/dr = f_r,   f = k' (u_f - u_s),   k' = darcy r_s^2 / r_f + forchheimer r_s |u_f - u_s|,

and the bed stress at the zone's edge is lower than the column's far from it by

    dPi(a) = integral from a to r_out of f_r dr.

Where dPi exceeds the column's own bed stress the chips next to the source go
loose (P = 0). The liquor's superficial velocity is that of a uniform volume
source in an unbounded bed (potential flow, superposed line sources); the
chips' own velocity (mm/s) is left out against the liquor's (cm/s). This is
an estimate to read the 2-D runs by, not part of any solver.
"""

from __future__ import annotations

import math

import numpy as np

from .model import Drag


def _drag_force(j: np.ndarray, r_s: float, drag: Drag) -> np.ndarray:
    """Drag per unit volume [N/m^3] on the chips for liquor superficial speed j."""
    r_f = 1.0 - r_s
    w = j / r_f  # interstitial slip
    return (drag.darcy * r_s * r_s / r_f + drag.forchheimer * r_s * w) * w


def source_superficial_speed(
    Q: float, a: float, H: float, x: np.ndarray, n: tuple[int, int] = (48, 384)
) -> np.ndarray:
    """Radial superficial velocity [m/s] at radii x >= a on the mid-plane of a
    uniform volume source of rate Q [m^3/s] filling the cylinder r < a, |z| < H/2."""
    nr, nt = n
    # Each point of the disc carries a vertical line source of length H and rate
    # q, whose mid-plane field at distance d is known in closed form:
    # q / (4 pi d sqrt(d^2 + H^2/4)). The disc itself is a midpoint rule in
    # (rho, theta), weighted by area.
    rho = (np.arange(nr) + 0.5) / nr * a
    th = (np.arange(nt) + 0.5) / nt * 2.0 * math.pi
    R, T = np.meshgrid(rho, th, indexing="ij")
    wgt = R.ravel()
    q = Q * wgt / wgt.sum()
    px, py = (R * np.cos(T)).ravel(), (R * np.sin(T)).ravel()
    out = np.empty(np.shape(x), dtype=float)
    for i, xi in enumerate(np.asarray(x, dtype=float)):
        dx = xi - px
        d2 = dx * dx + py * py
        out[i] = np.sum(q * dx / (d2 * np.sqrt(d2 + 0.25 * H * H))) / (4.0 * math.pi)
    return out


def source_stress_drop(
    Q: float, a: float, H: float, r_s: float, drag: Drag, r_out: float = 0.15, n_ray: int = 400
) -> float:
    """Bed-stress drop dPi [Pa] from r_out in to the edge r = a of the source zone
    (mid-plane), for a bed at r_s around a source of Q [m^3/s] in r < a, |z| < H/2."""
    if not (0.0 < a < r_out and H > 0.0 and Q >= 0.0 and 0.0 < r_s < 1.0):
        raise ValueError("need 0 < a < r_out, H > 0, Q >= 0, 0 < r_s < 1")
    # Points cluster at the edge, where the force is largest.
    s = (np.arange(n_ray) + 0.5) / n_ray
    x = a + (r_out - a) * s * s
    dx = 2.0 * (r_out - a) * s / n_ray
    j = source_superficial_speed(Q, a, H, x)
    return float(np.sum(_drag_force(np.abs(j), r_s, drag) * np.sign(j) * dx))


def point_source_stress_drop(Q: float, x0: float, r_s: float, drag: Drag) -> float:
    """Closed form of the drop from infinity to radius x0 around a point source."""
    r_f = 1.0 - r_s
    c = Q / (4.0 * math.pi * r_f)  # interstitial slip w = c / x^2
    return drag.darcy * r_s * r_s / r_f * c / x0 + drag.forchheimer * r_s * c * c / (3.0 * x0**3)
