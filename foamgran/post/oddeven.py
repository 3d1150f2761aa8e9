"""The odd-even (sawtooth) indicator of P along a column of cells (issue 38).

A collocated solid pressure can settle into a cell-to-cell alternation
inside a plug (docs/results.md, "Odd-even indicator"). Given P along one line
of cells ordered by depth (the vessel's mid-radius column or its axis
column), `odd_even` measures the amplitude of that alternation over the
local P:

1. a_i = (P*_i - P_i)/2, P*_i the linear interpolation in depth between the
   neighbours P_i-1 and P_i+1. On equally spaced cells that is the
   stencil (P_i-1 - 2 P_i + P_i+1)/4; it is 0 for a linear profile on any
   spacing (the vessel's rows are graded at the zone edges), and a pure
   sawtooth (-1)^i A gives |a_i| = A on any spacing.
2. Only cells whose a_i has the sign opposite to both neighbours' count
   (the others are set to 0): the curvature of a smooth profile gives one
   sign along many cells and is not counted.
3. Over every window of `window` (8) consecutive cells whose depths lie in
   [top, bottom] (1-11 m): the median of those |a_i| over the mean P of the
   window. A median of 8 is 0 while at most 3 cells are large, so one kink
   (1 cell: a port, a change of slope), one step (2 cells: a zone edge,
   where the column nearest mid-radius moves by one cell) or one cell off
   its neighbours (3 cells: its own a_i and its neighbours') gives 0, and a
   sawtooth that persists over 5 or more cells gives its amplitude. The
   window is even so that it holds as many odd as even cells: a smooth
   curvature c under a sawtooth A makes the |a_i| alternate between A + c
   and A - c, and the even median is A (an odd one would be A + c or A - c).
4. The indicator is the largest window value.

Loose cells (P <= 0, r_s below the random loose packing): the local P is
the window's mean, not each cell's own P, so a column that alternates
between loose and packed rows reads as a large sawtooth instead of a
division by 0; a window whose mean P is not positive (all loose) is skipped
and counted in `loose_windows`. A sawtooth smaller than the smooth profile's
own second difference does not alternate in sign and is not seen (step 2).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

# issue 38: below 1 % on every grid of the study
LIMIT = 0.01
WINDOW = 8
DEPTH_RANGE_M = (1.0, 11.0)


@dataclass(frozen=True)
class OddEven:
    """The indicator of one column (`odd_even`)."""

    value: float | None  # largest window median |a_i| / window mean P; None if no window counts
    depth_m: float | None  # mean depth of that window; None if no window is above 0
    windows: int  # windows in the depth range with a positive mean P
    loose_windows: int  # windows in the depth range skipped: mean P <= 0

    def to_dict(self) -> dict:
        return asdict(self)


def alternating_part(depth: np.ndarray, P: np.ndarray) -> np.ndarray:
    """a_i = (P*_i - P_i)/2 (step 1 of the module's docstring), cells in the
    order given; NaN at the two ends."""
    z, p = np.asarray(depth, dtype=float), np.asarray(P, dtype=float)
    a = np.full(len(p), np.nan)
    if len(p) >= 3:
        w = (z[1:-1] - z[:-2]) / (z[2:] - z[:-2])  # the weight of the deeper neighbour
        a[1:-1] = 0.5 * ((1 - w) * p[:-2] + w * p[2:] - p[1:-1])
    return a


def odd_even(depth: np.ndarray, P: np.ndarray, top: float = DEPTH_RANGE_M[0],
             bottom: float = DEPTH_RANGE_M[1], window: int = WINDOW) -> OddEven:
    """The odd-even indicator of P along a line of cells at these depths (m;
    sorted here), over the cells between `top` and `bottom` m deep (the
    module's docstring)."""
    z, p = np.asarray(depth, dtype=float), np.asarray(P, dtype=float)
    if z.shape != p.shape or z.ndim != 1:
        raise ValueError(f"depth and P must be 1-D and of one length, not {z.shape} and {p.shape}")
    order = np.argsort(z, kind="stable")
    z, p = z[order], p[order]
    a = alternating_part(z, p)
    s = np.sign(a)
    alternates = np.zeros(len(a), dtype=bool)
    alternates[1:-1] = (s[1:-1] * s[:-2] < 0) & (s[1:-1] * s[2:] < 0)
    amp = np.where(alternates, np.abs(a), 0.0)
    # cells with both neighbours (a_i defined) and in the depth range
    inside = np.flatnonzero((z >= top) & (z <= bottom) & np.isfinite(a))
    best, where, counted, loose = None, None, 0, 0
    for k in range(len(inside) - window + 1):
        cells = inside[k:k + window]
        if cells[-1] - cells[0] != window - 1:  # not consecutive
            continue
        scale = float(p[cells].mean())
        if scale <= 0:
            loose += 1
            continue
        counted += 1
        v = float(np.median(amp[cells])) / scale
        if best is None or v > best:
            best, where = v, float(z[cells].mean()) if v > 0 else None
    return OddEven(best, where, counted, loose)


def odd_even_summary(columns: dict[str, tuple[np.ndarray, np.ndarray]]) -> dict:
    """summary.json's `odd_even`: per column name, (depth, P) -> `odd_even`'s
    result as a dict; with the limit, the depth range and the window."""
    top, bottom = DEPTH_RANGE_M
    return {name: odd_even(z, p).to_dict() for name, (z, p) in columns.items()} | {
        "limit": LIMIT, "depth_range_m": [top, bottom], "window": WINDOW}


def odd_even_line(entry: dict) -> str:
    """The line `foamgran post` prints from summary.json's `odd_even`, e.g.
    "odd-even indicator 1-11 m: mid-radius 0.12 %, axis 0.08 % (limit 1 %)"."""
    limit = entry["limit"]
    parts = []
    for name, c in entry.items():
        if not isinstance(c, dict):
            continue
        label = name.replace("_", "-")
        v = c["value"]
        if v is None:
            parts.append(f"{label} n/a")
        else:
            parts.append(f"{label} {100 * v:.2g} %"
                         + (f" (ABOVE the limit, at {c['depth_m']:.1f} m)" if v >= limit else ""))
    top, bottom = entry["depth_range_m"]
    return f"odd-even indicator {top:g}-{bottom:g} m: {', '.join(parts)} (limit {100 * limit:g} %)"
