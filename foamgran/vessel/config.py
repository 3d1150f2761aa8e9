"""The vessel case file (TOML): loading and validation.

`load_vessel_config` reads and checks a whole file before anything is written;
every problem is a one-line `UserError` that starts with the TOML field, e.g.
``zones[2].radius: -0.1 m must be > 0; give the zone radius in metres``.
The format is described in foamgran/vessel/README.md; the default file is
foamgran/data/vessel_default.toml (docs/design.md section 3.4). The types live in
model.py, the reading in reading.py, the checks in checks.py.
"""

from __future__ import annotations

import sys
import tomllib
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

from ..errors import UserError
from .checks import side_flow_warning, validate
from .model import (
    LENGTH_TOL,
    AxisSource,
    BottomInlet,
    Drag,
    Eos,
    MainInlet,
    Outlet,
    Ports,
    Screen,
    SideFlows,
    VesselConfig,
    Zone,
)
from .reading import parse_vessel_config

DEFAULT_CONFIG = Path(__file__).resolve().parent.parent / "data" / "vessel_default.toml"

__all__ = [
    "DEFAULT_CONFIG",
    "LENGTH_TOL",
    "AxisSource",
    "BottomInlet",
    "Drag",
    "Eos",
    "MainInlet",
    "Outlet",
    "Ports",
    "Screen",
    "SideFlows",
    "VesselConfig",
    "Zone",
    "load_vessel_config",
    "parse_vessel_config",
    "source_zone_text",
    "side_flow_warning",
    "validate",
    "with_inlet_solid_pressure",
]


AXIS_SOURCES = ("inlet1", "inlet2")
ZONE_KEYS = ("zone_radius", "zone_height")


def source_zone_text(text: str, zone: tuple[float, float] | None) -> str:
    """A case file's text with inlets 1 and 2's source zones set to zone =
    (zone_radius, zone_height) in metres, or removed (None): then each source is
    the cells within the pipe radius in one cell layer, the default case file's
    form before it had zones. For tests and benchmarks that compare the two."""
    out: list[str] = []
    table = ""
    for line in text.splitlines(keepends=True):
        s = line.strip()
        if s.startswith("["):
            table = s
        elif table in (f"[ports.{n}]" for n in AXIS_SOURCES) and s.split("=")[0].strip() in ZONE_KEYS:
            continue
        out.append(line)
        if zone is not None and s in (f"[ports.{n}]" for n in AXIS_SOURCES):
            out.append(f"zone_radius = {zone[0]!r}\nzone_height = {zone[1]!r}\n")
    return "".join(out)


def _print_warning(msg: str) -> None:
    print(msg, file=sys.stderr)


def read_config_text(file: Path) -> str:
    """The text of a case file; UserError (naming --config and the file) if it
    cannot be read or is not UTF-8, as TOML requires."""
    try:
        raw = file.read_bytes()
    except FileNotFoundError:
        raise UserError(f"--config: {file} does not exist; give the path of a vessel TOML file") from None
    except OSError as e:
        raise UserError(f"--config: cannot read {file} ({e.strerror}); give a readable vessel TOML file") from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise UserError(f"--config: {file} is not UTF-8 text ({e.reason} at byte {e.start}); "
                        "give a vessel TOML file (TOML is UTF-8)") from None


def _parse_toml(file: Path, text: str) -> dict:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        problem = " ".join(str(e).split())  # one line
        raise UserError(f"--config: {file} is not valid TOML ({problem}); fix the syntax") from None


def load_vessel_config(path: Path | None, warn: Callable[[str], None] = _print_warning) -> VesselConfig:
    """Read and validate a vessel case file (None = the default vessel, docs/design.md 3.4).

    Raises UserError naming the TOML field; a liquid side-flow imbalance is passed
    to `warn` (default: printed to stderr) and is not an error.
    """
    file = DEFAULT_CONFIG if path is None else Path(path)
    label = "default" if path is None else str(file)
    data = _parse_toml(file, read_config_text(file))
    cfg = parse_vessel_config(data, label)
    msg = side_flow_warning(cfg)
    if msg:
        warn(msg)
    return cfg


def with_inlet_solid_pressure(cfg: VesselConfig, solid_pressure: float | None) -> VesselConfig:
    """cfg with the inlet solid pressure replaced (None = "eos"), re-validated.

    Presets use this: paper-case2 takes P from the EOS, paper-case3 imposes 5000 Pa.
    """
    inlet = replace(cfg.ports.inlet, solid_pressure=solid_pressure)
    new = replace(cfg, ports=replace(cfg.ports, inlet=inlet))
    validate(new)
    return new
