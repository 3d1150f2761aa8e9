"""Parsed TOML -> VesselConfig, with messages that name the TOML field."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

from ..errors import UserError
from .checks import validate, zone_or_error
from .model import (
    PORT_NAMES,
    AxisSource,
    BottomInlet,
    Drag,
    Eos,
    MainInlet,
    Outlet,
    Ports,
    Screen,
    VesselConfig,
    Zone,
    annulus_area,
)

# Keys allowed in each table; anything else is a typo and is reported first, so
# that `velocty = ...` reads as "unknown key", not as "velocity missing".
KEYS: dict[str, tuple[str, ...]] = {
    "": ("vessel", "zones", "ports", "solid", "liquid", "eos", "drag"),
    "vessel": ("height", "wedge_angle", "azimuthal_cells"),
    "zone": ("name", "depth", "radius"),
    "ports": PORT_NAMES,
    "inlet": ("area", "velocity", "r_s", "solid_pressure"),
    "axis_source": ("depth", "area", "velocity", "zone_radius", "zone_height"),
    "inlet3": ("r", "area", "velocity"),
    "screen": ("zone", "depth_bottom", "area", "velocity"),
    "outlet": ("r", "area", "pressure"),
    "solid": ("density",),
    "liquid": ("density", "viscosity"),
    "eos": ("A", "exponent", "kappa", "r_loose"),
    "drag": ("darcy", "forchheimer"),
}


class _Table:
    """One TOML table being read: typed getters whose errors name the field."""

    def __init__(self, data: Any, path: str, kind: str) -> None:
        if not isinstance(data, dict):
            where = path or "the file"
            raise UserError(f"{where}: expected a table, got {_kind(data)}; see foamgran/vessel/README.md")
        self.data = data
        self.path = path
        allowed = KEYS[kind]
        extra = sorted(k for k in data if k not in allowed)
        if extra:
            raise UserError(f"{self.field(extra[0])}: unknown key; use one of: {', '.join(allowed)}")

    def field(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def _get(self, key: str, what: str) -> Any:
        if key not in self.data:
            raise UserError(f"{self.field(key)}: missing; give {what}")
        return self.data[key]

    def number(self, key: str, what: str) -> float:
        return _number(self._get(key, what), self.field(key), what)

    def optional_number(self, key: str, what: str) -> float:
        """The number, or NaN when absent (filled in by _fill_defaults)."""
        return self.number(key, what) if key in self.data else math.nan

    def number_or_none(self, key: str, what: str) -> float | None:
        """The number, or None when absent (an optional field without a default)."""
        return self.number(key, what) if key in self.data else None

    def string(self, key: str, what: str) -> str:
        v = self._get(key, what)
        if not isinstance(v, str) or not v.strip():
            raise UserError(f"{self.field(key)}: {v!r} is not a name; give {what}")
        return v

    def pair(self, key: str, what: str) -> tuple[float, float]:
        v = self._get(key, what)
        if not isinstance(v, list) or len(v) != 2:
            raise UserError(f"{self.field(key)}: {v!r} is not a pair [a, b]; give {what}")
        a = _number(v[0], f"{self.field(key)}[0]", what)
        b = _number(v[1], f"{self.field(key)}[1]", what)
        return a, b

    def table(self, key: str, kind: str, what: str) -> _Table:
        return _Table(self._get(key, what), self.field(key), kind)

    def raw(self, key: str, what: str) -> Any:
        return self._get(key, what)


def _kind(v: Any) -> str:
    return {dict: "a table", list: "a list", str: "a string", bool: "a boolean"}.get(type(v), type(v).__name__)


def _number(v: Any, field: str, what: str) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise UserError(f"{field}: {v!r} is not a number; give {what}")
    if not math.isfinite(v):
        raise UserError(f"{field}: {v} is not finite; give {what}")
    return float(v)


def _read_zones(data: Any) -> tuple[Zone, ...]:
    if not isinstance(data, list) or not data:
        raise UserError("zones: missing or empty; give one [[zones]] table per zone, top to bottom")
    zones = []
    for i, raw in enumerate(data):
        t = _Table(raw, f"zones[{i}]", "zone")
        name = t.string("name", "the zone name, e.g. \"heating\"")
        d0, d1 = t.pair("depth", "[top, bottom] depths in metres below the top, e.g. [3.0, 5.0]")
        r = t.number("radius", "the zone radius in metres")
        zones.append(Zone(name, d0, d1, r))
    return tuple(zones)


def _read_solid_pressure(t: _Table) -> float | None:
    what = 'the imposed inlet solid pressure in Pa, or "eos" to take it from r_s'
    v = t.raw("solid_pressure", what)
    if isinstance(v, str):
        if v != "eos":
            raise UserError(f"{t.field('solid_pressure')}: {v!r} is not allowed; give {what}")
        return None
    return _number(v, t.field("solid_pressure"), what)


def _bottom_r(t: _Table, what: str) -> tuple[float, float]:
    return t.pair("r", f"[inner, outer] radii in metres of the {what}")


def _read_ports(t: _Table) -> Ports:
    ti = t.table("inlet", "inlet", "the main inlet table [ports.inlet]")
    inlet = MainInlet(
        area=ti.optional_number("area", "the main-inlet flow area in m^2 (Table 1: 9.8e-2)"),
        velocity=ti.number("velocity", "the downward inlet velocity of both phases in m/s (Table 1: 2.4e-3)"),
        r_s=ti.number("r_s", "the inlet solid volume fraction (Table 1: 0.42)"),
        solid_pressure=_read_solid_pressure(ti),
    )

    def axis_source(name: str, example: str) -> AxisSource:
        ta = t.table(name, "axis_source", f"the table [ports.{name}]")
        s = AxisSource(
            depth=ta.number("depth", "the source depth on the axis in metres below the top"),
            area=ta.number("area", "the pipe area in m^2 (Table 1: 2.5e-4)"),
            velocity=ta.number("velocity", f"the downward liquid velocity in m/s (Table 1: {example})"),
            zone_radius=ta.number_or_none("zone_radius", "the source zone's radius in metres, e.g. 0.05"),
            zone_height=ta.number_or_none("zone_height",
                                          "the source zone's height below the depth in metres, e.g. 0.3"),
        )
        return s

    t3 = t.table("inlet3", "inlet3", "the table [ports.inlet3]")
    r0, r1 = _bottom_r(t3, "inlet annulus")
    inlet3 = BottomInlet(
        r0,
        r1,
        area=t3.optional_number("area", "the inlet-3 area in m^2 (Table 1: 5.5e-2)"),
        velocity=t3.number("velocity", "the upward liquid velocity in m/s (Table 1: 4.3e-3)"),
    )

    def screen(name: str, example: str) -> Screen:
        ts = t.table(name, "screen", f"the table [ports.{name}]")
        zone = ts.string("zone", "the name of the zone whose wall carries the screen")
        s = Screen(
            zone=zone,
            depth_bottom=ts.optional_number("depth_bottom", "the depth of the band's lower edge in metres"),
            area=ts.number("area", "the screen area in m^2"),
            velocity=ts.number("velocity", f"the outward liquid velocity in m/s (Table 1: {example})"),
        )
        return s

    to = t.table("outlet", "outlet", "the table [ports.outlet]")
    o0, o1 = _bottom_r(to, "outlet disc")
    outlet = Outlet(
        o0,
        o1,
        area=to.optional_number("area", "the outlet area in m^2 (Table 1: 1.4e-2)"),
        pressure=to.number("pressure", "the outlet pore pressure in Pa (Table 1: 0)"),
    )
    ports = Ports(
        inlet=inlet,
        inlet1=axis_source("inlet1", "1.27"),
        inlet2=axis_source("inlet2", "0.95"),
        inlet3=inlet3,
        screen1=screen("screen1", "1.7e-3"),
        screen2=screen("screen2", "4.24e-3"),
        outlet=outlet,
    )
    return ports


def parse_vessel_config(data: dict[str, Any], source: str = "default") -> VesselConfig:
    """Typed config from parsed TOML, validated; UserError names the field."""
    top = _Table(data, "", "")
    tv = top.table("vessel", "vessel", "the [vessel] table with height and wedge_angle")
    height = tv.number("height", "the vessel height in metres")
    wedge = tv.number("wedge_angle", "the wedge angle in degrees, e.g. 5")
    azimuthal = tv.optional_number("azimuthal_cells", "the cells across the sector, 1 (the wedge) or more (3-D)")
    zones = _read_zones(top.raw("zones", "one [[zones]] table per zone, top to bottom"))
    ports = _read_ports(top.table("ports", "ports", "the [ports.*] tables"))
    ts = top.table("solid", "solid", "the [solid] table")
    rho_s = ts.number("density", "the chip density in kg/m^3 (Table 1: 1132.4)")
    tl = top.table("liquid", "liquid", "the [liquid] table")
    rho_f = tl.number("density", "the liquor density in kg/m^3 (Table 1: 1000)")
    mu = tl.number("viscosity", "the liquor viscosity in Pa s (assumed 1e-3)")
    te = top.table("eos", "eos", "the [eos] table")
    eos = Eos(
        A=te.number("A", "the EOS coefficient in Pa (Eq. 17: 1e4)"),
        exponent=te.number("exponent", "the EOS exponent (Eq. 17: 1.695)"),
        kappa=te.number("kappa", "kappa (Eq. 17: 195)"),
        r_loose=te.number("r_loose", "the loose-packing limit (Eq. 17: 0.356)"),
    )
    td = top.table("drag", "drag", "the [drag] table")
    drag = Drag(
        darcy=td.number("darcy", "the Darcy drag coefficient in kg m^-3 s^-1 (Table 1: 4.6e3)"),
        forchheimer=td.number("forchheimer", "the Forchheimer coefficient in kg m^-4 (Table 1: 3.9e6)"),
    )

    cfg = VesselConfig(height, wedge, zones, ports, rho_s, rho_f, mu, eos, drag, source,
                       1 if math.isnan(azimuthal) else _whole("vessel.azimuthal_cells", azimuthal))
    cfg = _fill_defaults(cfg)
    validate(cfg)
    return cfg


def _whole(field: str, v: float) -> int:
    if not math.isfinite(v) or v != int(v):
        raise UserError(f"{field}: {v:g} is not a whole number; give 1 (the axisymmetric wedge) or more "
                        "(a 3-D sector)")
    return int(v)


def _fill_defaults(cfg: VesselConfig) -> VesselConfig:
    """Optional fields: areas default to their geometry, screens to the zone bottom."""
    p = cfg.ports
    top_r = cfg.zones[0].radius
    inlet = p.inlet if not math.isnan(p.inlet.area) else replace(p.inlet, area=math.pi * top_r**2)
    inlet3 = p.inlet3
    if math.isnan(inlet3.area):
        inlet3 = replace(inlet3, area=annulus_area(inlet3.r_inner, inlet3.r_outer))
    outlet = p.outlet
    if math.isnan(outlet.area):
        outlet = replace(outlet, area=annulus_area(outlet.r_inner, outlet.r_outer))

    def screen(s: Screen, name: str) -> Screen:
        if not math.isnan(s.depth_bottom):
            return s
        zone = zone_or_error(cfg, s.zone, f"ports.{name}.zone")
        return replace(s, depth_bottom=zone.depth_bottom)

    ports = replace(
        p,
        inlet=inlet,
        inlet3=inlet3,
        outlet=outlet,
        screen1=screen(p.screen1, "screen1"),
        screen2=screen(p.screen2, "screen2"),
    )
    return replace(cfg, ports=ports)
