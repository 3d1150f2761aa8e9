"""Typed description of a vessel: zones, ports, properties (all SI units).

Depths are measured downward from the top; velocities are magnitudes whose
direction is fixed by the port (down at the top and the axis sources, up through
inlet 3, outward through the screens).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

# Lengths closer than this are the same point (m): TOML decimals are not exact.
LENGTH_TOL = 1e-9
# A stated port area may differ from the area of its geometry by at most this.
AREA_TOL = 0.01
# Liquid side flows that differ by more than this (relative) get a warning.
BALANCE_TOL = 1e-6
# Wedge angles above this make the flat-chord wedge error (theta^2/6) exceed 0.5 %.
MAX_WEDGE_DEG = 10.0
# Cells across a 3-D sector (vessel.azimuthal_cells): beyond this a typo, not a mesh
MAX_AZIMUTHAL_CELLS = 64
# Eq. 17's denominator 0.831 - 0.139 ln(kappa) vanishes at kappa = exp(0.831/0.139).
EOS_C0, EOS_C1 = 0.831, 0.139
KAPPA_MAX = math.exp(EOS_C0 / EOS_C1)

# Block edges (radii, depths) closer than this but not equal make sliver blocks.
MIN_FEATURE_GAP = 1e-3

PORT_NAMES = ("inlet", "inlet1", "inlet2", "inlet3", "screen1", "screen2", "outlet")


def annulus_area(r0: float, r1: float) -> float:
    """Area (m^2) of the annulus r0 < r < r1."""
    return math.pi * (r1 * r1 - r0 * r0)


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
    """A liquid source on the axis (central-pipe outlet), in a zone of cells."""

    depth: float  # m
    area: float  # m^2, pipe area (Table 1)
    velocity: float  # m/s downward
    # Optional source zone of fixed size, so that it does not shrink with the grid:
    # the cells with centres within zone_radius of the axis and between depth and
    # depth + zone_height. None: the cells within the pipe radius / one cell layer.
    zone_radius: float | None = None  # m
    zone_height: float | None = None  # m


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

    def r_s(self, P: float) -> float:
        """Inverse of `pressure` (the loose limit where P <= 0)."""
        return self.r_loose + (P / self.C) ** (1.0 / self.exponent) if P > 0 else self.r_loose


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
    # cells across the meshed sector: 1 = the axisymmetric wedge (OpenFOAM wedge sides); more = a 3-D
    # sector of wedge_angle with symmetryPlane sides
    azimuthal_cells: int = 1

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
