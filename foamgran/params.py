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


def parse_count(name: str, text: str | int, what: str) -> int:
    """A whole number >= 1 (ranks, jobs, iterations)."""
    try:
        n = int(str(text).strip())
    except ValueError:
        raise UserError(f"{name}: '{text}' is not an integer; give {what}") from None
    if n < 1:
        raise UserError(f"{name}: {n} must be >= 1; give {what}")
    return n


def parse_cells(name: str, text: str) -> tuple[int, int]:
    """'24x72' -> (24, 72)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", str(text))
    if not m:
        raise UserError(f"{name}: '{text}' is not of the form NXxNY; give e.g. {name} 48x144")
    return int(m.group(1)), int(m.group(2))


# Mohr-Coulomb regularisations of the threshold (MohrCoulomb.H): the paper's
# Delta = max(rate, d0), or the kink-free sqrt(rate^2 + d0^2)
REGULARISATIONS = ("max", "smooth")


def parse_choice(name: str, text: str | None, choices: tuple[str, ...], what: str, hint: str) -> str:
    """One of `choices` (None = the first); UserError '<name>: ... is not <what>; use <hint>'."""
    if text is None:
        return choices[0]
    if text not in choices:
        raise UserError(f"{name}: '{text}' is not {what}; use {hint}")
    return str(text)


def parse_regularisation(name: str, text: str | None) -> str:
    """--regularisation max|smooth (None = max, the paper's)."""
    return parse_choice(name, text, REGULARISATIONS, "a regularisation", "max (the paper's) or smooth")


# Face interpolation of the solid viscosity r_s eta in its Laplacian: linear (the
# arithmetic mean of the two cells) or harmonic (a loose cell, eta = 0, then
# carries no shear across its faces; docs/design.md 3.6, decision 13)
ETA_INTERPOLATIONS = ("linear", "harmonic")


def parse_eta_interpolation(name: str, text: str | None) -> str:
    """--eta-interpolation linear|harmonic (None = linear)."""
    return parse_choice(name, text, ETA_INTERPOLATIONS, "an interpolation of eta", "linear or harmonic")


# Whether a wall cell's shear rate (Delta of Mohr-Coulomb) counts the slip at its
# wall (the coupled solver only; foamgran.coupled.equations.Physics.wall_slip_in_delta)
WALL_CELL_SHEARS = ("with-slip", "without-slip")


def parse_wall_cell_shear(name: str, text: str | None) -> str:
    """--wall-cell-shear with-slip|without-slip (None = with-slip)."""
    return parse_choice(name, text, WALL_CELL_SHEARS, "a wall-cell shear rate", "with-slip or without-slip")


_PETSC_NAME = re.compile(r"[a-z][a-z0-9_]*")
_PETSC_VALUE = re.compile(r"[A-Za-z0-9_.+-]+")


def parse_petsc_options(name: str, items: list[str] | tuple[str, ...] | None) -> tuple[tuple[str, str], ...]:
    """--petsc OPTION=VALUE (or OPTION alone, a flag), repeatable: PETSc options
    without their '-', e.g. ksp_type=gmres. Only the form is checked here; the
    solver's -checkSettings checks that PETSc knows and uses them."""
    out: list[tuple[str, str]] = []
    for item in items or ():
        key, _, value = str(item).partition("=")
        key = key.strip().lstrip("-")
        value = value.strip()
        if not _PETSC_NAME.fullmatch(key) or (value and not _PETSC_VALUE.fullmatch(value)):
            raise UserError(f"{name}: '{item}' is not a PETSc option; give OPTION=VALUE without the '-', "
                            f"e.g. {name} ksp_type=gmres")
        out.append((key, value))
    return tuple(out)


def require_positive(name: str, v: float, what: str) -> None:
    if v <= 0:
        raise UserError(f"{name}: {v:g} must be > 0; give {what}")


def require_angle(name: str, v: float) -> None:
    if not 0 <= v < 90:
        raise UserError(f"{name}: {v:g} is outside [0, 90) degrees; give an angle from 0 to below 90")


def friction_angles(phi: str | float | None, phi_wall: str | float | None, default_phi: float) -> tuple[float, float]:
    """--phi and --phi-wall (default: phi), each in [0, 90) and phi_wall <= phi (Eq. 18)."""
    ph = default_phi if phi is None else parse_float("--phi", phi, "the internal friction angle in degrees")
    require_angle("--phi", ph)
    pw = ph if phi_wall is None else parse_float("--phi-wall", phi_wall, "the wall friction angle in degrees")
    require_angle("--phi-wall", pw)
    if pw > ph:
        raise UserError(f"--phi-wall: {pw:g} exceeds --phi {ph:g}; the wall friction angle must be <= phi (Eq. 18)")
    return ph, pw
