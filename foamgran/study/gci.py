"""Richardson extrapolation and Roache's grid convergence index (GCI).

Three grids, fine (1) to coarse (3), with representative sizes h1 < h2 < h3
and refinement ratios r21 = h2/h1, r32 = h3/h2 that need not be equal; the
observed order p solves (Celik et al. 2008, J. Fluids Eng. 130, 078001)
    p = |ln|e32/e21| + q(p)| / ln r21,  q(p) = ln((r21^p - s)/(r32^p - s)),
    s = sign(e32/e21),  e21 = f2 - f1, e32 = f3 - f2.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class GridConvergence:
    h: tuple[float, float, float]  # fine, medium, coarse
    f: tuple[float, float, float]
    order: float | None  # observed order p (None: oscillatory or no convergence)
    extrapolated: float | None  # Richardson value f_ext
    gci_fine: float | None  # relative GCI of the fine grid (safety factor 1.25)
    gci_medium: float | None
    oscillatory: bool
    asymptotic_ratio: float | None  # GCI_32 / (r21^p GCI_21), ~1 in the asymptotic range

    def to_dict(self) -> dict:
        return asdict(self)


def observed_order(f1: float, f2: float, f3: float, r21: float, r32: float, iters: int = 200) -> float | None:
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0:
        return None
    s = math.copysign(1.0, e32 / e21)
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)
    for _ in range(iters):
        a, b = r21**p - s, r32**p - s
        if a <= 0 or b <= 0:
            return None
        p_new = abs(math.log(abs(e32 / e21)) + math.log(a / b)) / math.log(r21)
        if abs(p_new - p) < 1e-12:
            return p_new
        p = p_new
    return p


def grid_convergence(h: tuple[float, float, float], f: tuple[float, float, float], fs: float = 1.25) -> GridConvergence:
    h1, h2, h3 = h
    f1, f2, f3 = f
    r21, r32 = h2 / h1, h3 / h2
    osc = (f2 - f1) * (f3 - f2) < 0
    p = observed_order(f1, f2, f3, r21, r32)
    if p is None or p <= 0:
        return GridConvergence(h, f, p, None, None, None, osc, None)
    ext = (r21**p * f1 - f2) / (r21**p - 1)
    gci21 = fs * abs((f1 - f2) / f1) / (r21**p - 1) if f1 else None
    gci32 = fs * abs((f2 - f3) / f2) / (r32**p - 1) if f2 else None
    ratio = gci32 / (r21**p * gci21) if gci21 and gci32 else None
    return GridConvergence(h, f, p, ext, gci21, gci32, osc, ratio)
