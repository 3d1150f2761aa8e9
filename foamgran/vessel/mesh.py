"""The vessel as an axisymmetric block-structured wedge mesh (or a 3-D sector), and per-port data.

Geometry. The axis is along y (vertical, top at y = height, gravity -y), the radius
along x; the mesh is a wedge of `wedge_angle` degrees symmetric about the x-y plane
(OpenFOAM `wedge` patches `back`, z < 0, and `front`, z > 0), one cell in the
azimuthal direction, collapsed onto the axis (the `axis` patch, type empty, ends up
with no faces). A point at radius r is meshed at (r cos a, y, +-r sin a), a = half
the wedge angle. With `azimuthal_cells` N > 1 the same blocks get N cells
azimuthally (blockMesh places them on the flat chord between the two sides, and
makes the axis cells prisms) and the sides are `symmetryPlane` patches: a 3-D
sector with the wedge's geometry, areas and port velocities.

Representation of the cross-section steps. The mesh is a grid of blocks: radial
columns between the radii {0, outlet and inlet-3 radii, every zone radius} and axial
rows between the depths {zone boundaries, screen-band edges}. A block exists where
its column lies inside its row's zone radius, so a wider zone below a narrower one
simply has extra outer ring columns (0.1766-0.185, 0.185-0.195, 0.195-0.205 m by
default), and each step is a horizontal annular face of patch `wall`, at its true
depth and radii. Blocks share whole faces, so the mesh is conforming; radial cell
counts are shared by all rows of a column. Consequences (default vessel):
  * the radii, depths and steps are exact; no conical transition is introduced;
  * NR counts the cells across the widest (bottom) section; narrower zones have
    fewer (15 of 18 in the impregnation zone at 18x41);
  * each ring column has at least one cell and is split like the others in
    proportion to its width: at 18x41 the radial cells are 0.0084-0.0128 m wide
    (one cell per ring), at 72x164 0.0025-0.0033 m (3-4 cells per ring).

Errors of the wedge. The outer faces are flat chords, not arcs, so the meshed
volume and the top/bottom port areas are the axisymmetric ones times
sin(theta)/theta (-0.127 % at 5 deg), side-wall (screen) areas times
sin(theta/2)/(theta/2) (-0.032 %). Each port's imposed velocity is the Table-1 flow
rate divided by the meshed area, so the flow rates are exact.

Thin screens. A screen band (0.163 m and 0.090 m high by default) is its own row of
blocks with at least one cell layer, thinner than its neighbours when the band is
thinner than a cell (at 18x41 the cells are ~0.30 m high: screen 1 gets one layer
of 0.163 m, screen 2 one of 0.090 m, a 3.4:1 jump in cell height; at 72x164 the
bands get 2 and 1 layers beside 0.072 m cells). The meshed band has the band's
true height, so its area is the config area times the chord factor above, and the
imposed velocity is raised by the inverse of that factor to keep Table 1's flow.

Liquid inlets 1 and 2 are cell zones (`inlet1`, `inlet2`, made by topoSet) in the
cell layer just below the port depth (a depth on a cell face belongs to the cell
below, where the central pipe discharges): the cells next to the axis whose centres
lie within the pipe's radius sqrt(area/pi) (8.9 mm by default), at least the axis
cell. On coarse grids that is the axis cell alone; on fine grids the source covers
the pipe's cross-section, so the injected liquid does not have to squeeze through
one tiny axis cell (at 72x164 a single axis cell is 2.6 mm wide and the jet would
leave it at ~3 m/s instead of the pipe's 1.27 m/s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise
from typing import Any

from ..errors import UserError
from .model import LENGTH_TOL, AxisSource, VesselConfig

MAX_CELLS = 5_000_000  # beyond this a 2-D wedge case is a typo, not a study

WEDGE, FRONT, BACK, AXIS, WALL = "wedge", "front", "back", "axis", "wall"
SYMMETRY = "symmetryPlane"  # the sides of a 3-D sector (vessel.azimuthal_cells > 1)


def side_type(cfg: VesselConfig) -> str:
    """OpenFOAM patch type of the sector's sides front and back: wedge for the
    axisymmetric one-cell wedge, symmetryPlane for a 3-D sector."""
    return WEDGE if cfg.azimuthal_cells == 1 else SYMMETRY


@dataclass(frozen=True)
class Layout:
    """Blocks and cell counts of the mesh (columns from the axis, rows from the top)."""

    r_edges: tuple[float, ...]  # column edges (m), 0 .. widest radius
    r_cells: tuple[int, ...]  # cells per column
    d_edges: tuple[float, ...]  # row edges in depth (m), 0 .. height
    d_cells: tuple[int, ...]  # cells per row
    row_radius: tuple[float, ...]  # vessel radius in each row
    row_screen: tuple[str | None, ...]  # screen whose band the row is, if any

    def columns_in_row(self, j: int) -> int:
        """Number of columns (from the axis) that exist in row j."""
        return sum(1 for r in self.r_edges[1:] if r <= self.row_radius[j] + LENGTH_TOL)

    def cell_depth_edges(self) -> list[float]:
        """Depths of all axial cell faces, top to bottom."""
        out = [self.d_edges[0]]
        for j, n in enumerate(self.d_cells):
            d0, d1 = self.d_edges[j], self.d_edges[j + 1]
            out += [d0 + (d1 - d0) * (k + 1) / n for k in range(n)]
        return out


def _merged(values: list[float]) -> tuple[float, ...]:
    """Sorted values with near-duplicates (TOML decimals) merged."""
    out: list[float] = []
    for v in sorted(values):
        if not out or v - out[-1] > LENGTH_TOL:
            out.append(v)
    return tuple(out)


def column_edges(cfg: VesselConfig) -> tuple[float, ...]:
    p = cfg.ports
    return _merged(
        [0.0]
        + [z.radius for z in cfg.zones]
        + [p.inlet3.r_inner, p.inlet3.r_outer, p.outlet.r_inner, p.outlet.r_outer]
    )


def row_edges(cfg: VesselConfig) -> tuple[float, ...]:
    edges = [0.0, cfg.height] + [z.depth_bottom for z in cfg.zones]
    for s in (cfg.ports.screen1, cfg.ports.screen2):
        d0, d1, _ = cfg.screen_band(s)
        edges += [d0, d1]
    return _merged(edges)


def allocate_cells(lengths: list[float], total: int) -> list[int]:
    """Split `total` cells over segments in proportion to length, at least one each.

    Segments whose share is below one cell get exactly one; the rest share what is
    left, rounded by largest remainder (ties to the longer, then the first segment).
    Requires total >= len(lengths).
    """
    n = len(lengths)
    if total < n:
        raise ValueError("fewer cells than segments")
    forced: set[int] = set()
    while True:
        free = [i for i in range(n) if i not in forced]
        budget = total - len(forced)
        length = sum(lengths[i] for i in free)
        ideal = {i: budget * lengths[i] / length for i in free}
        small = {i for i in free if ideal[i] < 1}
        if not small:
            break
        forced |= small
    counts = [1] * n
    for i in free:
        counts[i] = math.floor(ideal[i])
    left = total - sum(counts)
    order = sorted(free, key=lambda i: (-(ideal[i] - math.floor(ideal[i])), -lengths[i], i))
    for i in order[:left]:
        counts[i] += 1
    return counts


def _row_screens(cfg: VesselConfig, d_edges: tuple[float, ...]) -> tuple[str | None, ...]:
    out: list[str | None] = []
    for j in range(len(d_edges) - 1):
        mid = 0.5 * (d_edges[j] + d_edges[j + 1])
        name = None
        for s in ("screen1", "screen2"):
            d0, d1, _ = cfg.screen_band(getattr(cfg.ports, s))
            if d0 < mid < d1:
                name = s
        out.append(name)
    return tuple(out)


def _layout(cfg: VesselConfig, nr: int, nz: int) -> Layout:
    r_edges = column_edges(cfg)
    d_edges = row_edges(cfg)
    r_cells = allocate_cells([b - a for a, b in pairwise(r_edges)], nr)
    d_cells = allocate_cells([b - a for a, b in pairwise(d_edges)], nz)
    rows = len(d_edges) - 1
    radius = tuple(cfg.zone_at(0.5 * (d_edges[j] + d_edges[j + 1])).radius for j in range(rows))
    return Layout(r_edges, tuple(r_cells), d_edges, tuple(d_cells), radius, _row_screens(cfg, d_edges))


def source_rings(r_pipe: float, dr: float, n_max: int) -> int:
    """Cells from the axis whose centres lie within the pipe radius (at least 1)."""
    n = 1
    while n < n_max and (n + 0.5) * dr < r_pipe - LENGTH_TOL:
        n += 1
    return n


def _source_cell(layout: Layout, depth: float) -> int:
    """Index (from the top) of the cell layer holding `depth`; a face goes to the cell below."""
    first = 0
    last_row = len(layout.d_cells) - 1
    for j, n in enumerate(layout.d_cells):
        d0, d1 = layout.d_edges[j], layout.d_edges[j + 1]
        if depth < d1 - LENGTH_TOL or j == last_row:
            dz = (d1 - d0) / n
            return first + min(max(math.floor((depth - d0 + LENGTH_TOL) / dz), 0), n - 1)
        first += n
    raise AssertionError("unreachable: the rows cover the height")


def source_layers(layout: Layout, s: AxisSource) -> range:
    """Cell layers (from the top) of an axis source's zone: the layer holding its
    depth, and with a zone_height every layer whose centre lies in [depth, depth + height]."""
    k0 = _source_cell(layout, s.depth)
    if s.zone_height is None:
        return range(k0, k0 + 1)
    edges = layout.cell_depth_edges()
    inside = [k for k in range(len(edges) - 1) if s.depth <= 0.5 * (edges[k] + edges[k + 1]) <= s.depth + s.zone_height]
    return range(min([k0] + inside), max([k0] + inside) + 1)


def radial_faces(layout: Layout) -> list[float]:
    """Radii of all radial cell faces from the axis to the widest column."""
    out = [layout.r_edges[0]]
    for i, n in enumerate(layout.r_cells):
        r0, r1 = layout.r_edges[i], layout.r_edges[i + 1]
        out += [r0 + (r1 - r0) * (k + 1) / n for k in range(n)]
    return out


def zone_rings(layout: Layout, s: AxisSource) -> int:
    """Cells from the axis in an axis source's zone: centres within zone_radius, or
    within the pipe radius when it is not given (at least the axis cell)."""
    if s.zone_radius is None:
        dr = layout.r_edges[1] / layout.r_cells[0]  # radial cell size next to the axis
        return source_rings(math.sqrt(s.area / math.pi), dr, layout.r_cells[0])
    faces = radial_faces(layout)
    return max(1, sum(1 for a, b in pairwise(faces) if 0.5 * (a + b) < s.zone_radius - LENGTH_TOL))


def _fits(cfg: VesselConfig, nr: int, nz: int) -> bool:
    n_cols = len(column_edges(cfg)) - 1
    n_rows = len(row_edges(cfg)) - 1
    if nr < n_cols or nz < n_rows:
        return False
    lay = _layout(cfg, nr, nz)
    return not set(source_layers(lay, cfg.ports.inlet1)) & set(source_layers(lay, cfg.ports.inlet2))


def _next_fitting_nz(cfg: VesselConfig, nr: int, nz: int) -> int | None:
    """Smallest NZ >= nz that fits with NR = nr (None beyond MAX_CELLS)."""
    while nr * nz <= MAX_CELLS:
        if _fits(cfg, nr, nz):
            return nz
        nz += 1
    return None


def minimum_grid(cfg: VesselConfig) -> tuple[int, int]:
    """Smallest NR x NZ with a cell per block (ports, bands, steps) and the two axis
    sources in different cells (UserError if none within MAX_CELLS)."""
    nr = len(column_edges(cfg)) - 1
    nz = _next_fitting_nz(cfg, nr, len(row_edges(cfg)) - 1)
    if nz is None:
        raise UserError(
            "ports.inlet2.depth: inlets 1 and 2 are too close to get separate cells on any grid "
            f"below {MAX_CELLS} cells; move them apart"
        )
    return nr, nz


def vessel_layout(cfg: VesselConfig, nr: int, nz: int) -> Layout:
    """Block layout for an NR x NZ grid; UserError naming --grid if it cannot work."""
    if nr * nz * cfg.azimuthal_cells > MAX_CELLS:
        across = f" x {cfg.azimuthal_cells} azimuthal cells" if cfg.azimuthal_cells > 1 else ""
        raise UserError(f"--grid: {nr}x{nz}{across} has more than {MAX_CELLS} cells; give a coarser grid, e.g. "
                        "72x164")
    if not _fits(cfg, nr, nz):
        mr, mz = minimum_grid(cfg)
        what = f"{mr} radial blocks and {len(row_edges(cfg)) - 1} axial ones, and inlets 1 and 2 need separate cells"
        if nr >= mr and nz >= mz:
            # Between fitting grids the two axis sources can fall into one cell layer.
            near = _next_fitting_nz(cfg, nr, nz)
            fix = f"give --grid {nr}x{near}" if near else f"give at least --grid {mr}x{mz}"
            raise UserError(f"--grid: {nr}x{nz} puts inlets 1 and 2 into one cell; {fix}")
        raise UserError(
            f"--grid: {nr}x{nz} is too coarse for the vessel's ports, screens and steps ({what}); "
            f"give at least --grid {mr}x{mz}"
        )
    return _layout(cfg, nr, nz)


# --------------------------------------------------------------------------- blocks


class _Vertices:
    """Vertex list built on demand: grid point (i, j) on the back or front plane."""

    def __init__(self, cfg: VesselConfig, lay: Layout, half_angle: float) -> None:
        self.cfg, self.lay = cfg, lay
        self.cos, self.sin = math.cos(half_angle), math.sin(half_angle)
        self.index: dict[tuple[int, int, int], int] = {}
        self.items: list[dict[str, Any]] = []

    def __call__(self, i: int, j: int, side: int) -> int:
        """side -1 = back (z < 0), +1 = front; the axis (i = 0) has one vertex."""
        key = (i, j, 0 if i == 0 else side)
        if key not in self.index:
            r = self.lay.r_edges[i]
            d = self.lay.d_edges[j]
            self.index[key] = len(self.items)
            self.items.append(
                {
                    "x": r * self.cos,
                    "y": self.cfg.height - d,
                    "z": key[2] * r * self.sin,
                    "label": f"r={r:g} depth={d:g}" + ("" if i == 0 else (" front" if side > 0 else " back")),
                }
            )
        return self.index[key]


Items = list[dict[str, Any]]


def _blocks_and_patches(cfg: VesselConfig, lay: Layout, half_angle: float) -> tuple[Items, Items, Items]:
    """(vertices, blocks, patches) for blockMeshDict; patches list their block faces."""
    vx = _Vertices(cfg, lay, half_angle)
    p = cfg.ports
    exists = {(i, j) for j in range(len(lay.d_cells)) for i in range(lay.columns_in_row(j))}
    order = ["inlet", "outlet", "inlet3", "screen1", "screen2", WALL, FRONT, BACK, AXIS]
    faces: dict[str, list[list[int]]] = {name: [] for name in order}
    n_cell_faces = dict.fromkeys(order, 0)  # mesh faces, not block faces
    blocks: Items = []

    def add(name: str, face: list[int], n: int) -> None:
        faces[name].append(face)
        n_cell_faces[name] += n

    def bottom_patch(i: int) -> str:
        r0, r1 = lay.r_edges[i], lay.r_edges[i + 1]
        for name, port in (("outlet", p.outlet), ("inlet3", p.inlet3)):
            if port.r_inner - LENGTH_TOL <= r0 and r1 <= port.r_outer + LENGTH_TOL:
                return name
        return WALL

    # Rows from the bottom up so that block order follows y.
    for j in reversed(range(len(lay.d_cells))):
        for i in range(lay.columns_in_row(j)):
            # Local x1 = radial, x2 = axial (up), x3 = azimuthal (back -> front).
            v = [vx(i, j + 1, -1), vx(i + 1, j + 1, -1), vx(i + 1, j, -1), vx(i, j, -1),
                 vx(i, j + 1, 1), vx(i + 1, j + 1, 1), vx(i + 1, j, 1), vx(i, j, 1)]  # fmt: skip
            zone = cfg.zone_at(0.5 * (lay.d_edges[j] + lay.d_edges[j + 1])).name
            blocks.append(
                {
                    "vertices": v,
                    "cells": [lay.r_cells[i], lay.d_cells[j], cfg.azimuthal_cells],
                    "label": f"{zone} r {lay.r_edges[i]:g}-{lay.r_edges[i + 1]:g} "
                    f"depth {lay.d_edges[j]:g}-{lay.d_edges[j + 1]:g}",
                }
            )
            inner, outer = [v[0], v[4], v[7], v[3]], [v[1], v[2], v[6], v[5]]
            bottom, top = [v[0], v[1], v[5], v[4]], [v[3], v[7], v[6], v[2]]
            nr, nz, na = lay.r_cells[i], lay.d_cells[j], cfg.azimuthal_cells
            add(BACK, [v[0], v[3], v[2], v[1]], nr * nz)
            add(FRONT, [v[4], v[5], v[6], v[7]], nr * nz)
            if i == 0:
                add(AXIS, inner, 0)  # collapsed onto the axis: blockMesh drops it
            if j == 0:
                add("inlet", top, nr * na)
            elif (i, j - 1) not in exists:
                add(WALL, top, nr * na)  # step face (zone above is narrower)
            if j == len(lay.d_cells) - 1:
                add(bottom_patch(i), bottom, nr * na)
            elif (i, j + 1) not in exists:
                add(WALL, bottom, nr * na)  # step face (zone below is narrower)
            if (i + 1, j) not in exists:
                add(lay.row_screen[j] or WALL, outer, nz * na)

    types = {WALL: "wall", FRONT: side_type(cfg), BACK: side_type(cfg), AXIS: "empty"}
    patches = [
        {"name": n, "type": types.get(n, "patch"), "faces": faces[n], "n_faces": n_cell_faces[n]} for n in order
    ]
    return vx.items, blocks, patches


# --------------------------------------------------------------------------- context


def _patch_port(name: str, area: float, geometric: float, meshed_wedge: float, n_faces: int, factor: float) -> dict:
    return {
        "patch": name,
        "kind": "patch",
        "area_m2": area,  # config (Table 1), full 360 degrees
        "area_geometric_m2": geometric,  # exact axisymmetric area of the port's shape
        "area_meshed_m2": meshed_wedge * factor,  # meshed patch area x 360/wedge
        "area_meshed_wedge_m2": meshed_wedge,
        "n_faces": n_faces,
    }


def _with_flow(port: dict, velocity: float, area: float, direction: list[float], factor: float) -> dict:
    flow = velocity * area  # Table 1's v A
    v = flow / port["area_meshed_m2"]  # what the patch needs for that flow
    return port | {
        "velocity_table_m_s": velocity,
        "velocity_m_s": v,
        "direction": direction,
        "velocity_vector": [c * v for c in direction],
        "flow_m3_s": flow,
        "flow_wedge_m3_s": flow / factor,
    }


def vessel_mesh_context(cfg: VesselConfig, nr: int, nz: int) -> dict[str, Any]:
    """Jinja2 context for system/blockMeshDict and system/topoSetDict, plus per-port data.

    Keys: `mesh` (vertices, blocks, patches, cell_sets, grid, volumes), `ports`
    (one dict per port, see foamgran/vessel/README.md) and `vessel` (zones, sizes).
    UserError naming --grid if NR x NZ is too coarse for the ports.
    """
    lay = vessel_layout(cfg, nr, nz)
    theta = math.radians(cfg.wedge_angle)
    a = 0.5 * theta
    factor = 360.0 / cfg.wedge_angle  # wedge -> full revolution
    sc = math.sin(a) * math.cos(a)  # top/bottom face area per (r2^2 - r1^2)
    vertices, blocks, patches = _blocks_and_patches(cfg, lay, a)
    n_faces = {pt["name"]: pt["n_faces"] for pt in patches}
    p = cfg.ports

    # Ports that are patches: meshed areas from the vertex layout (exact for flat faces).
    top_r = cfg.zones[0].radius
    inlet = _patch_port("inlet", p.inlet.area, math.pi * top_r**2, top_r**2 * sc, n_faces["inlet"], factor)
    inlet = _with_flow(inlet, p.inlet.velocity, p.inlet.area, [0.0, -1.0, 0.0], factor)
    inlet |= {
        "r_s": p.inlet.r_s,
        "solid_pressure_mode": "eos" if p.inlet.solid_pressure is None else "fixed",
        "solid_pressure_Pa": p.inlet.solid_pressure,  # imposed value, None in "eos" mode
        "solid_pressure_eos_Pa": cfg.eos.pressure(p.inlet.r_s),  # P(r_s) mirrored for checks only
        "solid_flow_m3_s": p.inlet.r_s * inlet["flow_m3_s"],
        "liquid_flow_m3_s": (1 - p.inlet.r_s) * inlet["flow_m3_s"],
    }
    ports: dict[str, dict[str, Any]] = {"inlet": inlet}
    for name, port in (("inlet3", p.inlet3), ("outlet", p.outlet)):
        geo = math.pi * (port.r_outer**2 - port.r_inner**2)
        d = _patch_port(name, port.area, geo, (port.r_outer**2 - port.r_inner**2) * sc, n_faces[name], factor)
        d["r_range_m"] = [port.r_inner, port.r_outer]
        ports[name] = d
    ports["inlet3"] = _with_flow(ports["inlet3"], p.inlet3.velocity, p.inlet3.area, [0.0, 1.0, 0.0], factor)
    ports["outlet"]["pressure_Pa"] = p.outlet.pressure
    for name in ("screen1", "screen2"):
        s = getattr(p, name)
        d0, d1, r = cfg.screen_band(s)
        d = _patch_port(name, s.area, 2 * math.pi * r * (d1 - d0), 2 * r * math.sin(a) * (d1 - d0), n_faces[name],
                        factor)
        d |= {"radius_m": r, "depth_range_m": [d0, d1], "band_height_m": d1 - d0,
              "cell_layers": n_faces[name] // cfg.azimuthal_cells}
        ports[name] = _with_flow(d, s.velocity, s.area, [1.0, 0.0, 0.0], factor)

    # Liquid inlets 1 and 2: the axis-adjacent cells within the pipe radius (or the
    # zone_radius) in one cell layer (or zone_height), as mass and momentum sources.
    cell_edges = lay.cell_depth_edges()
    faces = radial_faces(lay)
    cell_sets = []
    for name in ("inlet1", "inlet2"):
        s = getattr(p, name)
        n_ring = zone_rings(lay, s)
        layers = source_layers(lay, s)
        r1 = faces[n_ring]  # outer radius of the source zone
        c0, c1 = cell_edges[layers[0]], cell_edges[layers[-1] + 1]
        vol_w = r1 * r1 * sc * (c1 - c0)  # prism of the axis cells and the rings beside them
        flow = s.velocity * s.area
        flow_w = flow / factor
        ports[name] = {
            "cell_zone": name,
            "kind": "cellZone",
            "depth_m": s.depth,
            "cell_depth_range_m": [c0, c1],
            "cell_radius_m": r1,
            "n_rings": n_ring,
            "n_layers": len(layers),
            "n_cells": n_ring * len(layers) * cfg.azimuthal_cells,
            "zone_volume_wedge_m3": vol_w,
            "zone_volume_m3": vol_w * factor,
            "area_m2": s.area,
            "velocity_m_s": s.velocity,
            "direction": [0.0, -1.0, 0.0],
            "flow_m3_s": flow,
            "flow_wedge_m3_s": flow_w,
            "volume_source_1_s": flow_w / vol_w,  # liquid volume per cell volume per second
            "mass_source_kg_m3_s": cfg.rho_f * flow_w / vol_w,
            "momentum_source_N_m3": cfg.rho_f * s.velocity * flow_w / vol_w,  # rho v^2 A / V, along direction
        }
        # A box for boxToCell (cell centroids): a quarter layer inside the zone's top
        # and bottom faces, and radially on the outer face of the last ring (ring
        # centroids lie strictly between their faces).
        top_dz = cell_edges[layers[0] + 1] - c0
        bottom_dz = c1 - cell_edges[layers[-1]]
        cell_sets.append(
            {
                "name": name,
                "box_min": [-r1, cfg.height - c1 + 0.25 * bottom_dz, -r1],
                "box_max": [r1 * math.cos(a), cfg.height - c0 - 0.25 * top_dz, r1],
            }
        )

    zones = []
    vol = vol_w_total = 0.0
    for z in cfg.zones:
        h = z.depth_bottom - z.depth_top
        zones.append(
            {
                "name": z.name,
                "depth_range_m": [z.depth_top, z.depth_bottom],
                "y_range_m": [cfg.height - z.depth_bottom, cfg.height - z.depth_top],
                "radius_m": z.radius,
                "volume_m3": math.pi * z.radius**2 * h,
            }
        )
        vol += math.pi * z.radius**2 * h
        vol_w_total += z.radius**2 * sc * h

    grid = {
        "nr": nr,
        "nz": nz,
        "n_cells": cfg.azimuthal_cells * sum(lay.d_cells[j] * sum(lay.r_cells[: lay.columns_in_row(j)])
                                             for j in range(len(lay.d_cells))),
        "azimuthal_cells": cfg.azimuthal_cells,
        "radial_edges_m": list(lay.r_edges),
        "radial_cells": list(lay.r_cells),
        "axial_edges_depth_m": list(lay.d_edges),
        "axial_cells": list(lay.d_cells),
    }
    return {
        "mesh": {
            "wedge_angle_deg": cfg.wedge_angle,
            "side_type": side_type(cfg),
            "vertices": vertices,
            "blocks": blocks,
            "patches": patches,
            "cell_sets": cell_sets,
            "grid": grid,
            "volume_meshed_wedge_m3": vol_w_total,
            "volume_meshed_m3": vol_w_total * factor,
            "chord_factor_area": math.sin(theta) / theta,  # top/bottom areas and volume
            "chord_factor_wall": math.sin(a) / a,  # side-wall areas
        },
        "ports": ports,
        "vessel": {
            "height_m": cfg.height,
            "wedge_angle_deg": cfg.wedge_angle,
            "zones": zones,
            "volume_m3": vol,
            "rho_s": cfg.rho_s,
            "rho_f": cfg.rho_f,
            "mu": cfg.mu,
        },
    }
