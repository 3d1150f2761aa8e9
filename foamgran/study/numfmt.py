"""Numbers as the report shows them: three significant figures, no float noise."""

from __future__ import annotations

import math


def sig(x: float | int | None, digits: int = 3, missing: str = "-") -> str:
    """x to `digits` significant figures: fixed-point for 1e-3 <= |x| < 1e4
    (trailing zeros kept: 0.100, 12.0), otherwise mantissa and exponent
    (1.23e-5, 4.56e4); `missing` for None or NaN. Integers (cell counts,
    iterations) are shown whole."""
    if x is None or isinstance(x, bool):
        return missing if x is None else str(x)
    if isinstance(x, int):
        return str(x)
    x = float(x)
    if math.isnan(x):
        return missing
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x == 0:
        return "0"
    # rounded first, so that the exponent is the rounded value's (9.996 ->
    # 10.0, not 10.00) and 1234.5 shows as 1230
    r = float(f"{x:.{digits - 1}e}")
    e = math.floor(math.log10(abs(r)))
    if -3 <= e < 4:
        return f"{r:.{max(digits - 1 - e, 0)}f}"
    m, ex = f"{x:.{digits - 1}e}".split("e")
    return f"{m}e{int(ex)}"


def pct(x: float | None, digits: int = 3, missing: str = "-") -> str:
    """A fraction (0.0123) as a percentage to `digits` significant figures (1.23)."""
    return missing if x is None else sig(100 * x, digits, missing)
