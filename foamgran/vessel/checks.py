"""Validation of a VesselConfig: one-line UserErrors naming the TOML field, and the
liquid side-flow balance (a warning, not an error)."""

from __future__ import annotations

import math
from itertools import pairwise

from ..errors import UserError
from .model import (
    AREA_TOL,
    BALANCE_TOL,
    KAPPA_MAX,
    LENGTH_TOL,
    MAX_AZIMUTHAL_CELLS,
    MAX_WEDGE_DEG,
    MIN_FEATURE_GAP,
    AxisSource,
    Screen,
    VesselConfig,
    Zone,
    annulus_area,
)


def _positive(field: str, v: float, unit: str, what: str) -> None:
    if v <= 0:
        raise UserError(f"{field}: {v:g}{unit} must be > 0; give {what}")


def _non_negative(field: str, v: float, unit: str, what: str) -> None:
    if v < 0:
        raise UserError(f"{field}: {v:g}{unit} must be >= 0; give {what}")


def zone_or_error(cfg: VesselConfig, name: str, field: str) -> Zone:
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
    if not 1 <= cfg.azimuthal_cells <= MAX_AZIMUTHAL_CELLS:
        raise UserError(f"vessel.azimuthal_cells: {cfg.azimuthal_cells} is outside [1, {MAX_AZIMUTHAL_CELLS}]; "
                        "give 1 (the axisymmetric wedge) or up to that many cells across a 3-D sector")
    seen: set[str] = set()
    for i, z in enumerate(cfg.zones):
        f = f"zones[{i}]"
        if z.name in seen:
            raise UserError(f"{f}.name: {z.name!r} is used twice; give each zone its own name")
        seen.add(z.name)
        _positive(f"{f}.radius", z.radius, " m", "the zone radius in metres")
        if z.depth_bottom <= z.depth_top + LENGTH_TOL:
            raise UserError(
                f"{f}.depth: [{z.depth_top:g}, {z.depth_bottom:g}] is empty or reversed; "
                "give [top, bottom] with top < bottom"
            )
        expected_top = 0.0 if i == 0 else cfg.zones[i - 1].depth_bottom
        if abs(z.depth_top - expected_top) > LENGTH_TOL:
            if i == 0:
                problem = "not at the top"
            elif z.depth_top < expected_top:
                problem = f"overlapping zones[{i - 1}], which ends at {expected_top:g} m"
            else:
                problem = f"leaving a gap after zones[{i - 1}], which ends at {expected_top:g} m"
            raise UserError(
                f"{f}.depth: starts at {z.depth_top:g} m, {problem}; start it at {expected_top:g} m "
                "(zones are listed top to bottom, each starting where the one above ends)"
            )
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


def _check_source_zones(cfg: VesselConfig) -> None:
    """The optional fixed-size zones of the axis sources: inside the vessel, apart."""
    p = cfg.ports
    for name in ("inlet1", "inlet2"):
        s: AxisSource = getattr(p, name)
        bottom = s.depth + (s.zone_height or 0.0)
        if s.zone_height is not None:
            _positive(f"ports.{name}.zone_height", s.zone_height, " m", "the zone's height in metres, or leave it out")
            if bottom > cfg.height - LENGTH_TOL:
                raise UserError(
                    f"ports.{name}.zone_height: {s.zone_height:g} m reaches below the bottom ({s.depth:g} + "
                    f"{s.zone_height:g} > {cfg.height:g} m); give less than {cfg.height - s.depth:g} m"
                )
        if s.zone_radius is not None:
            _positive(f"ports.{name}.zone_radius", s.zone_radius, " m", "the zone's radius in metres, or leave it out")
            # The zone starts at the depth and goes down (at least into the cell below).
            below = max(bottom, s.depth + MIN_FEATURE_GAP)
            narrowest = min(z.radius for z in cfg.zones if z.depth_top < below and z.depth_bottom > s.depth)
            if s.zone_radius >= narrowest:
                raise UserError(
                    f"ports.{name}.zone_radius: {s.zone_radius:g} m is not inside the vessel (radius {narrowest:g} m "
                    "over the zone's height); give a smaller radius"
                )
    upper, lower = sorted((p.inlet1, p.inlet2), key=lambda s: s.depth)
    if lower.depth < upper.depth + (upper.zone_height or 0.0) - LENGTH_TOL:
        name = "inlet1" if upper is p.inlet1 else "inlet2"
        raise UserError(
            f"ports.{name}.zone_height: {upper.zone_height:g} m reaches the other axis source at {lower.depth:g} m; "
            f"give less than {lower.depth - upper.depth:g} m"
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
                f"ports.{name}.depth: {s.depth:g} m is not inside the vessel; "
                f"give a depth between 0 and {cfg.height:g} m"
            )
        _positive(f"ports.{name}.area", s.area, " m^2", "the pipe area in m^2")
        r = cfg.zone_at(s.depth).radius
        if s.area >= math.pi * r * r:
            raise UserError(
                f"ports.{name}.area: {s.area:g} m^2 is not smaller than the vessel section {math.pi * r * r:.4g} m^2 "
                f"at {s.depth:g} m; give the pipe area"
            )
        _non_negative(f"ports.{name}.velocity", s.velocity, " m/s", "the downward speed (a magnitude)")
    if abs(p.inlet1.depth - p.inlet2.depth) < MIN_FEATURE_GAP:
        raise UserError(
            f"ports.inlet2.depth: {p.inlet2.depth:g} m is within {1000 * MIN_FEATURE_GAP:g} mm of ports.inlet1.depth "
            f"({p.inlet1.depth:g} m); give the two axis sources different depths"
        )
    _check_source_zones(cfg)

    # Bottom ports: inside the bottom disc and apart from each other.
    for name, port, shape in (("inlet3", p.inlet3, "annulus"), ("outlet", p.outlet, "disc")):
        f = f"ports.{name}.r"
        if not 0 <= port.r_inner < port.r_outer - LENGTH_TOL:
            raise UserError(
                f"{f}: [{port.r_inner:g}, {port.r_outer:g}] is not [inner, outer] with 0 <= inner < outer; "
                "give the radii in metres, inner first"
            )
        if port.r_outer > bottom_r + LENGTH_TOL:
            raise UserError(
                f"{f}: outer radius {port.r_outer:g} m is outside the bottom (radius {bottom_r:g} m); "
                f"keep it <= {bottom_r:g}"
            )
        _check_area(f"ports.{name}.area", port.area, annulus_area(port.r_inner, port.r_outer), f"bottom {shape}")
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
        sc: Screen = getattr(p, name)
        zone = zone_or_error(cfg, sc.zone, f"ports.{name}.zone")
        _positive(f"ports.{name}.area", sc.area, " m^2", "the screen area in m^2")
        _non_negative(f"ports.{name}.velocity", sc.velocity, " m/s", "the outward speed (a magnitude)")
        if not zone.depth_top + LENGTH_TOL < sc.depth_bottom <= zone.depth_bottom + LENGTH_TOL:
            raise UserError(
                f"ports.{name}.depth_bottom: {sc.depth_bottom:g} m is not on the wall of zone {zone.name!r} "
                f"({zone.depth_top:g}-{zone.depth_bottom:g} m); give a depth inside that range"
            )
        d0, d1, r = cfg.screen_band(sc)
        if d0 < zone.depth_top - LENGTH_TOL:
            raise UserError(
                f"ports.{name}.area: {sc.area:g} m^2 needs a band {d1 - d0:.4g} m high on radius {r:g} m, but only "
                f"{sc.depth_bottom - zone.depth_top:.4g} m of zone {zone.name!r}'s wall lies above depth_bottom; "
                "reduce the area or lower the band"
            )
        bands[name] = (zone.name, d0, d1)
    (z1, a0, a1), (z2, b0, b1) = bands["screen1"], bands["screen2"]
    if z1 == z2 and min(a1, b1) - max(a0, b0) > LENGTH_TOL:
        raise UserError(
            f"ports.screen2.depth_bottom: its band {b0:.4g}-{b1:.4g} m overlaps screen1's {a0:.4g}-{a1:.4g} m "
            f"on zone {z1!r}; move one of the screens"
        )


def _check_spacing(cfg: VesselConfig) -> None:
    """Radii (zones, bottom ports) and depths (zone ends, screen-band edges) become
    block edges of the mesh; two that nearly coincide would make a sliver block of
    needle cells, so they must be equal or at least MIN_FEATURE_GAP apart."""
    p = cfg.ports
    radii = [(f"zones[{i}].radius", z.radius) for i, z in enumerate(cfg.zones)]
    for name, port in (("inlet3", p.inlet3), ("outlet", p.outlet)):
        radii += [(f"ports.{name}.r[0]", port.r_inner), (f"ports.{name}.r[1]", port.r_outer)]
    depths = [(f"zones[{i}].depth[1]", z.depth_bottom) for i, z in enumerate(cfg.zones)]
    for name in ("screen1", "screen2"):
        d0, d1, _ = cfg.screen_band(getattr(p, name))
        depths += [(f"ports.{name}.area", d0), (f"ports.{name}.depth_bottom", d1)]
    for kind, items in (("radius", radii), ("depth", depths)):
        items = sorted(items, key=lambda fv: fv[1])
        for (f0, v0), (f1, v1) in pairwise(items):
            if LENGTH_TOL < v1 - v0 < MIN_FEATURE_GAP:
                # Name the port rather than the zone: ports are the usual thing to move.
                (fa, va), (fb, vb) = ((f0, v0), (f1, v1)) if f0.startswith("ports.") else ((f1, v1), (f0, v0))
                raise UserError(
                    f"{fa}: gives the {kind} {va:.6g} m, {1000 * (v1 - v0):.3g} mm from the {kind} {vb:.6g} m "
                    f"of {fb}; make them equal or at least {1000 * MIN_FEATURE_GAP:g} mm apart"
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
        raise UserError(f"eos.r_loose: {e.r_loose:g} is outside (0, 1); "
                        "give the loose-packing fraction (Eq. 17: 0.356)")
    _positive("drag.darcy", cfg.drag.darcy, " kg m^-3 s^-1", "the Darcy coefficient (Table 1: 4.6e3)")
    _non_negative("drag.forchheimer", cfg.drag.forchheimer, " kg m^-4", "the Forchheimer coefficient (Table 1: 3.9e6)")


def validate(cfg: VesselConfig) -> None:
    """Raise UserError (one line, naming the field) if cfg is not a usable vessel."""
    _check_zones(cfg)
    _check_properties(cfg)  # before the ports: the inlet check uses eos.r_loose
    _check_ports(cfg)
    _check_spacing(cfg)


def side_flow_warning(cfg: VesselConfig) -> str | None:
    """The warning text when liquid side flows do not balance, else None."""
    f = cfg.side_flows()
    if abs(f.inflow - f.outflow) <= BALANCE_TOL * max(f.inflow, f.outflow, 1e-300):
        return None
    return (
        f"warning: liquid side flows do not balance: in through inlets 1-3 {f.inflow:.3e} m^3/s, "
        f"out through screens 1-2 {f.outflow:.3e} m^3/s (difference {f.inflow - f.outflow:+.3g} m^3/s, "
        f"{100 * f.imbalance:+.2f}% of the inflow); the main outlet takes up the difference"
    )
