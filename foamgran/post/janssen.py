"""Janssen-type estimate of the solid pressure for this model's stress law.

In the plug the rate of deformation vanishes, so sigma = -P I: the lateral
to vertical stress ratio is K = 1. The wall law (Eq. 18) with a sliding wall
gives tau_w = P sin(phi_w), i.e. a wall friction coefficient mu_w =
sin(phi_w). A slice of a slot of width D then balances
    D dP/dz = rho g D - 2 sin(phi_w) P,
so  P(z) = rho g D / (2 sin phi_w) * (1 - exp(-2 sin(phi_w) z / D)),
which tends to rho g z as phi_w -> 0.
"""

from __future__ import annotations

import math

import numpy as np

G = 9.81


def janssen_pressure(depth: np.ndarray, width: float, phi_wall_deg: float, rho: float) -> np.ndarray:
    mu = math.sin(math.radians(phi_wall_deg))
    z = np.asarray(depth, dtype=float)
    if mu == 0:
        return rho * G * z
    return rho * G * width / (2 * mu) * (1 - np.exp(-2 * mu * z / width))


def janssen_saturation(width: float, phi_wall_deg: float, rho: float) -> float:
    mu = math.sin(math.radians(phi_wall_deg))
    return math.inf if mu == 0 else rho * G * width / (2 * mu)
