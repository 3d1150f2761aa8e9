"""Parsing of command-line values with messages that name the parameter."""

from __future__ import annotations

import math
import re

from .errors import UserError


def parse_float(name: str, text: str | float, what: str) -> float:
    try:
        v = float(text)
    except (TypeError, ValueError):
        raise UserError(f"{name}: '{text}' is not a number; give {what}") from None
    if not math.isfinite(v):
        raise UserError(f"{name}: '{text}' is not finite; give {what}")
    return v


def parse_cells(name: str, text: str) -> tuple[int, int]:
    """'24x72' -> (24, 72)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", str(text))
    if not m:
        raise UserError(f"{name}: '{text}' is not of the form NXxNY; give e.g. {name} 48x144")
    return int(m.group(1)), int(m.group(2))


def require_positive(name: str, v: float, what: str) -> None:
    if v <= 0:
        raise UserError(f"{name}: {v:g} must be > 0; give {what}")


def require_angle(name: str, v: float) -> None:
    if not 0 <= v < 90:
        raise UserError(f"{name}: {v:g} is outside [0, 90) degrees; give an angle from 0 to below 90")
