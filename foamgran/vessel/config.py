"""The vessel case file (TOML): typed dataclasses, loading and validation.

`load_vessel_config` reads and checks a whole file before anything is written;
every problem is a one-line `UserError` that starts with the TOML field, e.g.
``zones[2].radius: -0.1 m must be > 0; give the zone radius in metres``.
The format is described in foamgran/vessel/README.md; the default file is
foamgran/data/vessel_default.toml (DESIGN.md section 3.4).
"""

from __future__ import annotations

import math
import sys
import tomllib
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from ..errors import UserError

DEFAULT_CONFIG = Path(__file__).resolve().parent.parent / "data" / "vessel_default.toml"

# Lengths closer than this are the same point (m): TOML decimals are not exact.
LENGTH_TOL = 1e-9
# A stated port area may differ from the area of its geometry by at most this.
AREA_TOL = 0.01
# Liquid side flows that differ by more than this (relative) get a warning.
BALANCE_TOL = 1e-6
# Wedge angles above this make the flat-chord wedge error (theta^2/6) exceed 0.5 %.
MAX_WEDGE_DEG = 10.0
# Eq. 17's denominator 0.831 - 0.139 ln(kappa) vanishes at kappa = exp(0.831/0.139).
EOS_C0, EOS_C1 = 0.831, 0.139
KAPPA_MAX = math.exp(EOS_C0 / EOS_C1)

PORT_NAMES = ("inlet", "inlet1", "inlet2", "inlet3", "screen1", "screen2", "outlet")


@dataclass(frozen=True)
class Zone:
    """A cylindrical section of the vessel between two depths."""

    name: str
    depth_top: float  # m below the top
    depth_bottom: float  # m
    radius: float  # m


@dataclass(frozen=True)
class MainInlet:
    """The whole top: chips and liquor enter at one velocity."""

    area: float  # m^2, flow area (Table 1); flow = velocity * area
    velocity: float  # m/s downward
    r_s: float  # solid volume fraction
    solid_pressure: float | None  # Pa imposed, or None = from the EOS ("eos")


@dataclass(frozen=True)
class AxisSource:
    """A liquid point source on the axis (central-pipe outlet)."""

    depth: float  # m
    area: float  # m^2, pipe area (Table 1)
    velocity: float  # m/s downward


@dataclass(frozen=True)
class BottomInlet:
    """An annulus of the bottom through which liquid enters upward."""

    r_inner: float  # m
    r_outer: float  # m
    area: float  # m^2 (Table 1, or the annulus area when not given)
    velocity: float  # m/s upward


@dataclass(frozen=True)
class Screen:
    """A band of a zone's side wall through which liquid leaves."""

    zone: str
    depth_bottom: float  # m, lower edge of the band
    area: float  # m^2 (Table 1); band height = area / (2 pi radius)
    velocity: float  # m/s outward


@dataclass(frozen=True)
class Outlet:
    """A disc (or annulus) of the bottom held at a fixed pore pressure."""

    r_inner: float  # m
    r_outer: float  # m
    area: float  # m^2
    pressure: float  # Pa


@dataclass(frozen=True)
class Ports:
    inlet: MainInlet
    inlet1: AxisSource
    inlet2: AxisSource
    inlet3: BottomInlet
    screen1: Screen
    screen2: Screen
    outlet: Outlet


@dataclass(frozen=True)
class Eos:
    """Eq. 17: P = A / (0.831 - 0.139 ln kappa) (r_s - r_loose)^exponent."""

    A: float  # Pa
    exponent: float
    kappa: float
    r_loose: float

    @property
    def C(self) -> float:
        return self.A / (EOS_C0 - EOS_C1 * math.log(self.kappa))

    def pressure(self, r_s: float) -> float:
        return self.C * (r_s - self.r_loose) ** self.exponent if r_s > self.r_loose else 0.0


@dataclass(frozen=True)
class Drag:
    """k' = darcy r_s^2 / r_f + forchheimer r_s |u_f - u_s| (Eq. 13, Table 1)."""

    darcy: float  # kg m^-3 s^-1
    forchheimer: float  # kg m^-4


@dataclass(frozen=True)
class SideFlows:
    """Liquid side flows (m^3/s): in through inlets 1-3, out through the screens."""

    inflow: float
    outflow: float

    @property
    def imbalance(self) -> float:
        """(in - out) / in."""
        return (self.inflow - self.outflow) / self.inflow if self.inflow > 0 else 0.0


@dataclass(frozen=True)
class VesselConfig:
    height: float  # m
    wedge_angle: float  # degrees
    zones: tuple[Zone, ...]  # top to bottom
    ports: Ports
    rho_s: float  # kg/m^3
    rho_f: float  # kg/m^3
    mu: float  # Pa s
    eos: Eos
    drag: Drag
    source: str = "default"  # file it was read from, for messages and metadata

    def zone(self, name: str) -> Zone:
        for z in self.zones:
            if z.name == name:
                return z
        raise KeyError(name)

    def zone_at(self, depth: float) -> Zone:
        """Zone containing depth; a depth on a boundary belongs to the zone below."""
        for z in self.zones:
            if z.depth_top - LENGTH_TOL <= depth < z.depth_bottom - LENGTH_TOL:
                return z
        return self.zones[-1]

    def screen_band(self, screen: Screen) -> tuple[float, float, float]:
        """(depth_top, depth_bottom, radius) of a screen's wall band."""
        r = self.zone(screen.zone).radius
        return screen.depth_bottom - screen.area / (2 * math.pi * r), screen.depth_bottom, r

    def side_flows(self) -> SideFlows:
        p = self.ports
        q_in = sum(s.velocity * s.area for s in (p.inlet1, p.inlet2, p.inlet3))
        q_out = sum(s.velocity * s.area for s in (p.screen1, p.screen2))
        return SideFlows(q_in, q_out)

    def to_dict(self) -> dict[str, Any]:
        """Plain data for case metadata (foamgran.json)."""
        return asdict(self)


# --------------------------------------------------------------------------- reading


class _Table:
    """One TOML table being read: typed getters that name the field, and a check
    that no unknown key is left over."""

    def __init__(self, data: Any, path: str) -> None:
        if not isinstance(data, dict):
            raise UserError(f"{path}: expected a table, got {_kind(data)}; see foamgran/vessel/README.md")
        self.data = data
        self.path = path
        self.used: set[str] = set()

    def field(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def _get(self, key: str, what: str) -> Any:
        self.used.add(key)
        if key not in self.data:
            raise UserError(f"{self.field(key)}: missing; give {what}")
        return self.data[key]

    def has(self, key: str) -> bool:
        return key in self.data

    def number(self, key: str, what: str) -> float:
        return _number(self._get(key, what), self.field(key), what)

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

    def table(self, key: str, what: str) -> _Table:
        return _Table(self._get(key, what), self.field(key))

    def raw(self, key: str, what: str) -> Any:
        return self._get(key, what)

    def done(self) -> None:
        extra = sorted(set(self.data) - self.used)
        if extra:
            allowed = ", ".join(sorted(self.used))
            raise UserError(f"{self.field(extra[0])}: unknown key; use one of: {allowed}")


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
        t = _Table(raw, f"zones[{i}]")
        name = t.string("name", "the zone name, e.g. \"heating\"")
        d0, d1 = t.pair("depth", "[top, bottom] depths in metres below the top, e.g. [3.0, 5.0]")
        r = t.number("radius", "the zone radius in metres")
        t.done()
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


def _annulus_area(r0: float, r1: float) -> float:
    return math.pi * (r1 * r1 - r0 * r0)


def _read_ports(t: _Table) -> Ports:
    # Unknown port names first: a typo like [ports.screen3] should not read as "missing".
    extra = sorted(set(t.data) - set(PORT_NAMES))
    if extra:
        raise UserError(f"ports.{extra[0]}: unknown port; the ports are {', '.join(PORT_NAMES)}")

    ti = t.table("inlet", "the main inlet table [ports.inlet]")
    inlet = MainInlet(
        area=ti.number("area", "the main-inlet flow area in m^2 (Table 1: 9.8e-2)") if ti.has("area") else math.nan,
        velocity=ti.number("velocity", "the downward inlet velocity of both phases in m/s (Table 1: 2.4e-3)"),
        r_s=ti.number("r_s", "the inlet solid volume fraction (Table 1: 0.42)"),
        solid_pressure=_read_solid_pressure(ti),
    )
    ti.done()

    def axis_source(name: str, example: str) -> AxisSource:
        ta = t.table(name, f"the table [ports.{name}]")
        s = AxisSource(
            depth=ta.number("depth", "the source depth on the axis in metres below the top"),
            area=ta.number("area", "the pipe area in m^2 (Table 1: 2.5e-4)"),
            velocity=ta.number("velocity", f"the downward liquid velocity in m/s (Table 1: {example})"),
        )
        ta.done()
        return s

    t3 = t.table("inlet3", "the table [ports.inlet3]")
    r0, r1 = _bottom_r(t3, "inlet annulus")
    inlet3 = BottomInlet(
        r0,
        r1,
        area=t3.number("area", "the inlet-3 area in m^2 (Table 1: 5.5e-2)") if t3.has("area") else math.nan,
        velocity=t3.number("velocity", "the upward liquid velocity in m/s (Table 1: 4.3e-3)"),
    )
    t3.done()

    def screen(name: str, example: str) -> Screen:
        ts = t.table(name, f"the table [ports.{name}]")
        zone = ts.string("zone", "the name of the zone whose wall carries the screen")
        s = Screen(
            zone=zone,
            depth_bottom=(
                ts.number("depth_bottom", "the depth of the band's lower edge in metres")
                if ts.has("depth_bottom")
                else math.nan
            ),
            area=ts.number("area", "the screen area in m^2"),
            velocity=ts.number("velocity", f"the outward liquid velocity in m/s (Table 1: {example})"),
        )
        ts.done()
        return s

    to = t.table("outlet", "the table [ports.outlet]")
    o0, o1 = _bottom_r(to, "outlet disc")
    outlet = Outlet(
        o0,
        o1,
        area=to.number("area", "the outlet area in m^2 (Table 1: 1.4e-2)") if to.has("area") else math.nan,
        pressure=to.number("pressure", "the outlet pore pressure in Pa (Table 1: 0)"),
    )
    to.done()
    ports = Ports(
        inlet=inlet,
        inlet1=axis_source("inlet1", "1.27"),
        inlet2=axis_source("inlet2", "0.95"),
        inlet3=inlet3,
        screen1=screen("screen1", "1.7e-3"),
        screen2=screen("screen2", "4.24e-3"),
        outlet=outlet,
    )
    t.done()
    return ports


def parse_vessel_config(data: dict[str, Any], source: str = "default") -> VesselConfig:
    """Typed config from parsed TOML, validated; UserError names the field."""
    top = _Table(data, "")
    tv = top.table("vessel", "the [vessel] table with height and wedge_angle")
    height = tv.number("height", "the vessel height in metres")
    wedge = tv.number("wedge_angle", "the wedge angle in degrees, e.g. 5")
    tv.done()
    zones = _read_zones(top.raw("zones", "one [[zones]] table per zone, top to bottom"))
    ports = _read_ports(top.table("ports", "the [ports.*] tables"))
    ts = top.table("solid", "the [solid] table")
    rho_s = ts.number("density", "the chip density in kg/m^3 (Table 1: 1132.4)")
    ts.done()
    tl = top.table("liquid", "the [liquid] table")
    rho_f = tl.number("density", "the liquor density in kg/m^3 (Table 1: 1000)")
    mu = tl.number("viscosity", "the liquor viscosity in Pa s (assumed 1e-3)")
    tl.done()
    te = top.table("eos", "the [eos] table")
    eos = Eos(
        A=te.number("A", "the EOS coefficient in Pa (Eq. 17: 1e4)"),
        exponent=te.number("exponent", "the EOS exponent (Eq. 17: 1.695)"),
        kappa=te.number("kappa", "kappa (Eq. 17: 195)"),
        r_loose=te.number("r_loose", "the loose-packing limit (Eq. 17: 0.356)"),
    )
    te.done()
    td = top.table("drag", "the [drag] table")
    drag = Drag(
        darcy=td.number("darcy", "the Darcy drag coefficient in kg m^-3 s^-1 (Table 1: 4.6e3)"),
        forchheimer=td.number("forchheimer", "the Forchheimer coefficient in kg m^-4 (Table 1: 3.9e6)"),
    )
    td.done()
    top.done()

    cfg = VesselConfig(height, wedge, zones, ports, rho_s, rho_f, mu, eos, drag, source)
    cfg = _fill_defaults(cfg)
    validate(cfg)
    return cfg


def _fill_defaults(cfg: VesselConfig) -> VesselConfig:
    """Optional fields: areas default to their geometry, screens to the zone bottom."""
    p = cfg.ports
    top_r = cfg.zones[0].radius
    inlet = p.inlet if not math.isnan(p.inlet.area) else replace(p.inlet, area=math.pi * top_r**2)
    inlet3 = p.inlet3
    if math.isnan(inlet3.area):
        inlet3 = replace(inlet3, area=_annulus_area(inlet3.r_inner, inlet3.r_outer))
    outlet = p.outlet
    if math.isnan(outlet.area):
        outlet = replace(outlet, area=_annulus_area(outlet.r_inner, outlet.r_outer))

    def screen(s: Screen, name: str) -> Screen:
        if not math.isnan(s.depth_bottom):
            return s
        zone = _zone_or_error(cfg, s.zone, f"ports.{name}.zone")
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


# --------------------------------------------------------------------------- checks


def _positive(field: str, v: float, unit: str, what: str) -> None:
    if v <= 0:
        raise UserError(f"{field}: {v:g}{unit} must be > 0; give {what}")


def _non_negative(field: str, v: float, unit: str, what: str) -> None:
    if v < 0:
        raise UserError(f"{field}: {v:g}{unit} must be >= 0; give {what}")


def _zone_or_error(cfg: VesselConfig, name: str, field: str) -> Zone:
    try:
        return cfg.zone(name)
    except KeyError:
        names = ", ".join(z.name for z in cfg.zones)
        raise UserError(f"{field}: no zone named {name!r}; use one of: {names}") from None


def _check_zones(cfg: VesselConfig) -> None:
    _positive("vessel.height", cfg.height, " m", "the vessel height in metres")
    if not 0 < cfg.wedge_angle <= MAX_WEDGE_DEG:
        raise UserError(
            f"vessel.wedge_angle: {cfg.wedge_angle:g} deg is outside (0, {MAX_WEDGE_DEG:g}]; "
            "give a small wedge angle, e.g. 5"
        )
    seen: set[str] = set()
    for i, z in enumerate(cfg.zones):
        f = f"zones[{i}]"
        if z.name in seen:
            raise UserError(f"{f}.name: {z.name!r} is used twice; give each zone its own name")
        seen.add(z.name)
        _positive(f"{f}.radius", z.radius, " m", "the zone radius in metres")
        if z.depth_bottom <= z.depth_top + LENGTH_TOL:
            raise UserError(
                f"{f}.depth: [{z.depth_top:g}, {z.depth_bottom:g}] is empty or reversed; give [top, bottom] with top < bottom"
            )
        expected_top = 0.0 if i == 0 else cfg.zones[i - 1].depth_bottom
        if abs(z.depth_top - expected_top) > LENGTH_TOL:
            if i == 0:
                fix = "the first zone must start at depth 0 (the top)"
            elif z.depth_top < expected_top:
                fix = f"it overlaps zones[{i - 1}], which ends at {expected_top:g} m; start it there"
            else:
                fix = f"it leaves a gap after zones[{i - 1}], which ends at {expected_top:g} m; start it there"
            raise UserError(f"{f}.depth: starts at {z.depth_top:g} m but {fix} (zones are listed top to bottom)")
    last = cfg.zones[-1]
    if abs(last.depth_bottom - cfg.height) > LENGTH_TOL:
        raise UserError(
            f"zones[{len(cfg.zones) - 1}].depth: the last zone ends at {last.depth_bottom:g} m but "
            f"vessel.height is {cfg.height:g} m; make the zones cover the whole height"
        )


def _check_area(field: str, area: float, geometric: float, shape: str) -> None:
    _positive(field, area, " m^2", "the port area in m^2")
    if abs(area - geometric) > AREA_TOL * geometric:
        raise UserError(
            f"{field}: {area:.4g} m^2 differs from the {shape} area {geometric:.4g} m^2 by "
            f"{100 * abs(area / geometric - 1):.1f}% (> {100 * AREA_TOL:g}%); make the area and the geometry agree"
        )


def _check_ports(cfg: VesselConfig) -> None:
    p = cfg.ports
    eos = cfg.eos
    top_r = cfg.zones[0].radius
    bottom_r = cfg.zones[-1].radius

    # Main inlet: the whole top.
    _check_area("ports.inlet.area", p.inlet.area, math.pi * top_r**2, f"top (radius {top_r:g} m)")
    _non_negative("ports.inlet.velocity", p.inlet.velocity, " m/s", "the downward speed (a magnitude)")
    if not 0 < p.inlet.r_s < 1:
        raise UserError(f"ports.inlet.r_s: {p.inlet.r_s:g} is outside (0, 1); give a solid volume fraction, e.g. 0.42")
    if p.inlet.solid_pressure is not None:
        _non_negative("ports.inlet.solid_pressure", p.inlet.solid_pressure, " Pa", 'a solid pressure in Pa, or "eos"')
        if p.inlet.r_s <= eos.r_loose:
            raise UserError(
                f"ports.inlet.r_s: {p.inlet.r_s:g} <= {eos.r_loose:g} (eos.r_loose) while ports.inlet.solid_pressure "
                f"imposes {p.inlet.solid_pressure:g} Pa on loose chips; raise r_s above {eos.r_loose:g} "
                'or set solid_pressure = "eos"'
            )

    # Liquid inlets 1 and 2: on the axis, strictly inside the vessel.
    for name in ("inlet1", "inlet2"):
        s: AxisSource = getattr(p, name)
        if not 0 < s.depth < cfg.height:
            raise UserError(
                f"ports.{name}.depth: {s.depth:g} m is not inside the vessel; give a depth between 0 and {cfg.height:g} m"
            )
        _positive(f"ports.{name}.area", s.area, " m^2", "the pipe area in m^2")
        r = cfg.zone_at(s.depth).radius
        if s.area >= math.pi * r * r:
            raise UserError(
                f"ports.{name}.area: {s.area:g} m^2 is not smaller than the vessel section {math.pi * r * r:.4g} m^2 "
                f"at {s.depth:g} m; give the pipe area"
            )
        _non_negative(f"ports.{name}.velocity", s.velocity, " m/s", "the downward speed (a magnitude)")
    if abs(p.inlet1.depth - p.inlet2.depth) <= LENGTH_TOL:
        raise UserError(
            f"ports.inlet2.depth: {p.inlet2.depth:g} m is the depth of ports.inlet1; give the two axis sources different depths"
        )

    # Bottom ports: inside the bottom disc and apart from each other.
    for name, port, shape in (("inlet3", p.inlet3, "annulus"), ("outlet", p.outlet, "disc")):
        f = f"ports.{name}.r"
        if not 0 <= port.r_inner < port.r_outer - LENGTH_TOL:
            raise UserError(f"{f}: [{port.r_inner:g}, {port.r_outer:g}] is not [inner, outer] with 0 <= inner < outer")
        if port.r_outer > bottom_r + LENGTH_TOL:
            raise UserError(
                f"{f}: outer radius {port.r_outer:g} m is outside the bottom (radius {bottom_r:g} m); "
                f"keep it <= {bottom_r:g}"
            )
        _check_area(f"ports.{name}.area", port.area, _annulus_area(port.r_inner, port.r_outer), f"bottom {shape}")
    _non_negative("ports.inlet3.velocity", p.inlet3.velocity, " m/s", "the upward speed (a magnitude)")
    lo = max(p.inlet3.r_inner, p.outlet.r_inner)
    hi = min(p.inlet3.r_outer, p.outlet.r_outer)
    if hi - lo > LENGTH_TOL:
        raise UserError(
            f"ports.inlet3.r: [{p.inlet3.r_inner:g}, {p.inlet3.r_outer:g}] overlaps ports.outlet.r "
            f"[{p.outlet.r_inner:g}, {p.outlet.r_outer:g}]; separate the two bottom ports"
        )

    # Screens: bands of one zone's side wall, not overlapping each other.
    bands = {}
    for name in ("screen1", "screen2"):
        s: Screen = getattr(p, name)
        zone = _zone_or_error(cfg, s.zone, f"ports.{name}.zone")
        _positive(f"ports.{name}.area", s.area, " m^2", "the screen area in m^2")
        _non_negative(f"ports.{name}.velocity", s.velocity, " m/s", "the outward speed (a magnitude)")
        if not zone.depth_top + LENGTH_TOL < s.depth_bottom <= zone.depth_bottom + LENGTH_TOL:
            raise UserError(
                f"ports.{name}.depth_bottom: {s.depth_bottom:g} m is not on the wall of zone {zone.name!r} "
                f"({zone.depth_top:g}-{zone.depth_bottom:g} m); give a depth inside that range"
            )
        d0, d1, r = cfg.screen_band(s)
        if d0 < zone.depth_top - LENGTH_TOL:
            raise UserError(
                f"ports.{name}.area: {s.area:g} m^2 needs a band {d1 - d0:.4g} m high on radius {r:g} m, but only "
                f"{s.depth_bottom - zone.depth_top:.4g} m of zone {zone.name!r}'s wall lies above depth_bottom; "
                "reduce the area or lower the band"
            )
        bands[name] = (zone.name, d0, d1)
    (z1, a0, a1), (z2, b0, b1) = bands["screen1"], bands["screen2"]
    if z1 == z2 and min(a1, b1) - max(a0, b0) > LENGTH_TOL:
        raise UserError(
            f"ports.screen2.depth_bottom: its band {b0:.4g}-{b1:.4g} m overlaps screen1's {a0:.4g}-{a1:.4g} m "
            f"on zone {z1!r}; move one of the screens"
        )


def _check_properties(cfg: VesselConfig) -> None:
    _positive("solid.density", cfg.rho_s, " kg/m^3", "the chip density in kg/m^3 (Table 1: 1132.4)")
    _positive("liquid.density", cfg.rho_f, " kg/m^3", "the liquor density in kg/m^3 (Table 1: 1000)")
    _positive("liquid.viscosity", cfg.mu, " Pa s", "the liquor viscosity in Pa s, e.g. 1e-3")
    e = cfg.eos
    _positive("eos.A", e.A, " Pa", "the EOS coefficient in Pa (Eq. 17: 1e4)")
    _positive("eos.exponent", e.exponent, "", "the EOS exponent (Eq. 17: 1.695)")
    if not 0 < e.kappa < KAPPA_MAX:
        raise UserError(
            f"eos.kappa: {e.kappa:g} is outside (0, {KAPPA_MAX:.1f}), where 0.831 - 0.139 ln(kappa) > 0; "
            "give kappa below that (Eq. 17: 195)"
        )
    if not 0 < e.r_loose < 1:
        raise UserError(f"eos.r_loose: {e.r_loose:g} is outside (0, 1); give the loose-packing fraction (Eq. 17: 0.356)")
    _positive("drag.darcy", cfg.drag.darcy, " kg m^-3 s^-1", "the Darcy coefficient (Table 1: 4.6e3)")
    _non_negative("drag.forchheimer", cfg.drag.forchheimer, " kg m^-4", "the Forchheimer coefficient (Table 1: 3.9e6)")


def validate(cfg: VesselConfig) -> None:
    """Raise UserError (one line, naming the field) if cfg is not a usable vessel."""
    _check_zones(cfg)
    _check_ports(cfg)
    _check_properties(cfg)


def side_flow_warning(cfg: VesselConfig) -> str | None:
    """The warning text when liquid side flows do not balance, else None."""
    f = cfg.side_flows()
    if abs(f.inflow - f.outflow) <= BALANCE_TOL * max(f.inflow, f.outflow, 1e-300):
        return None
    return (
        f"warning: liquid side flows do not balance: in through inlets 1-3 {f.inflow:.4g} m^3/s, "
        f"out through screens 1-2 {f.outflow:.4g} m^3/s (difference {f.inflow - f.outflow:+.3g} m^3/s, "
        f"{100 * f.imbalance:+.2f}% of the inflow); the main outlet takes up the difference"
    )


def _print_warning(msg: str) -> None:
    print(msg, file=sys.stderr)


def load_vessel_config(path: Path | None, warn: Callable[[str], None] = _print_warning) -> VesselConfig:
    """Read and validate a vessel case file (None = the default vessel, DESIGN 3.4).

    Raises UserError naming the TOML field; a liquid side-flow imbalance is passed
    to `warn` (default: printed to stderr) and is not an error.
    """
    file = DEFAULT_CONFIG if path is None else Path(path)
    label = "default" if path is None else str(file)
    try:
        text = file.read_text()
    except FileNotFoundError:
        raise UserError(f"--config: {file} does not exist; give the path of a vessel TOML file") from None
    except OSError as e:
        raise UserError(f"--config: cannot read {file} ({e.strerror}); give a readable vessel TOML file") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise UserError(f"--config: {file} is not valid TOML ({e}); fix the syntax") from None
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
