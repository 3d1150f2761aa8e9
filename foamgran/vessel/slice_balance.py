"""Cross-section-averaged (slice) balance of the vessel model, to read the 2-D results.

For a plug (d ~ 0) the solid stress is -r_s P I, and with depth z downward
the steady phase momentum balances are
    liquid: 0 = r_f rho_f g - r_f dp/dz + k' (w_s - w_f)
    solid:  0 = r_s rho_s g - r_s dp/dz - d(r_s P)/dz - (2/R) tau_w + k' (w_f - w_s)
Eliminating dp/dz gives, for Pi = r_s P,
    dPi/dz = r_s (rho_s - rho_f) g + k' (w_f - w_s) / r_f - (2/R) tau_w,
with the fully mobilised wall friction tau_w = sin(phi_w) Pi (the wall law
acting on the solid's share of the stress). The phase velocities of each
zone follow from the port flows (continuity), and r_s from P through the
equation of state. This is the "hanging column" estimate: it says how much
of the column weight the walls carry and at what solid pressure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .model import VesselConfig

G = 9.81


@dataclass(frozen=True)
class SliceProfile:
    depth_m: np.ndarray
    P_Pa: np.ndarray
    r_s: np.ndarray
    slip_m_s: np.ndarray  # w_f - w_s, positive = liquid faster downward


def liquid_flow_down(cfg: VesselConfig, depth: float) -> float:
    """Volumetric liquid flow downward through the section at `depth` [m^3/s]."""
    p = cfg.ports
    q = (1 - p.inlet.r_s) * p.inlet.velocity * p.inlet.area
    for src in (p.inlet1, p.inlet2):
        if depth > src.depth:
            q += src.velocity * src.area
    for scr in (p.screen1, p.screen2):
        d0, d1, _ = cfg.screen_band(scr)
        if depth > d1:
            q -= scr.velocity * scr.area
        elif depth > d0:
            q -= scr.velocity * scr.area * (depth - d0) / (d1 - d0)
    return q


def slice_profile(cfg: VesselConfig, phi_wall_deg: float, P_top: float | None, n: int = 2400) -> SliceProfile:
    """Integrate dPi/dz down the vessel (explicit, fine steps) from the inlet P."""
    p = cfg.ports
    P0 = cfg.eos.pressure(p.inlet.r_s) if P_top is None else P_top
    Qs = p.inlet.r_s * p.inlet.velocity * p.inlet.area  # solid volume flow, constant
    mu_w = math.sin(math.radians(phi_wall_deg))
    z = np.linspace(0.0, cfg.height, n)
    dz = z[1] - z[0]
    P, rs, slip = np.empty(n), np.empty(n), np.empty(n)
    P[0] = P0
    d = cfg.drag
    for i in range(n):
        r = cfg.eos.r_s(P[i])
        R = cfg.zone_at(min(z[i], cfg.height - 1e-9)).radius
        A = math.pi * R * R
        rf = 1 - r
        w_s = Qs / (r * A)
        w_f = liquid_flow_down(cfg, z[i]) / (rf * A)
        s = w_f - w_s
        kp = d.darcy * r * r / rf + d.forchheimer * r * abs(s)
        rs[i], slip[i] = r, s
        if i + 1 < n:
            pi = r * P[i]
            dpi = r * (cfg.rho_s - cfg.rho_f) * G + kp * s / rf - 2 * mu_w * pi / R
            pi_next = max(pi + dpi * dz, 0.0)
            # P from Pi = r_s(P) P: one fixed-point pass is enough at this step size
            Pn = pi_next / r
            P[i + 1] = pi_next / cfg.eos.r_s(Pn)
    return SliceProfile(z, P, rs, slip)


def wall_friction_for_level(cfg: VesselConfig, P_target: float, P_top: float | None) -> float:
    """The wall friction angle whose slice balance gives the mean P = P_target (bisection)."""
    lo, hi = 0.0, 45.0
    f = lambda a: float(np.mean(slice_profile(cfg, a, P_top, n=1200).P_Pa)) - P_target  # noqa: E731
    if f(lo) < 0 or f(hi) > 0:
        return math.nan
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
