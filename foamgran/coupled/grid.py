"""The vessel's structured axisymmetric grid as a staggered (MAC) grid.

The OpenFOAM mesh of foamgran.vessel.mesh is a tensor-product grid: radial faces
shared by all rows, each row holding the columns inside its zone radius. The
coupled solver keeps that grid but stores the unknowns staggered: pore pressure
and r_s at cell centres, radial velocities on radial faces, axial velocities on
axial faces. Everything is per radian of the axisymmetric vessel (volumes
r dr dz, face areas r dz and r dr), so the flows are the vessel's divided by 2 pi.

Index conventions: cell rows k from the top (0 .. NZ-1), columns i from the axis
(0 .. NR-1); radial face (k, i) is at r = rf[i]; axial face (kf, i) is at the
height yf[kf], the top of cell row kf (yf[NZ] = 0 is the bottom); node (kf, i) is
at (rf[i], yf[kf]).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import TypeVar

import numpy as np

from ..vessel.mesh import radial_faces, source_layers, vessel_layout, zone_rings
from ..vessel.model import LENGTH_TOL, VesselConfig

T = TypeVar("T")

# face kinds
NONE, INTERIOR, AXIS, WALL, SCREEN, INLET, OUTLET, INLET3 = range(8)


@dataclass(frozen=True)
class Grid:
    nr: int
    nz: int
    rf: np.ndarray  # (NR+1,) radial face radii
    rc: np.ndarray  # (NR,) cell-centre radii
    yf: np.ndarray  # (NZ+1,) heights of the axial faces, top first
    yc: np.ndarray  # (NZ,)
    cell: np.ndarray  # (NZ, NR) bool: the cell exists
    rkind: np.ndarray  # (NZ, NR+1) kind of each radial face
    ykind: np.ndarray  # (NZ+1, NR) kind of each axial face
    uf_r_fixed: np.ndarray  # (NZ, NR+1) fixed superficial liquid velocity (+r out) at screens
    uf_y_fixed: np.ndarray  # (NZ+1, NR) fixed superficial liquid velocity (+y) at inlet3
    source: np.ndarray  # (NZ, NR) liquid volume source per volume s (1/s), inlets 1 and 2
    source_v: np.ndarray  # (NZ, NR) downward speed of that source's liquor (m/s)
    row_screen: tuple[str | None, ...] = ()  # (NZ,) the screen (port name) on each row's wall, if any

    # computed once per grid (a residual reads them ~100 times per Jacobian), and
    # read-only, so that no caller can change the grid under another
    @cached_property
    def dr(self) -> np.ndarray:
        return _read_only(np.diff(self.rf))

    @cached_property
    def dy(self) -> np.ndarray:
        return _read_only(-np.diff(self.yf))

    @cached_property
    def volume(self) -> np.ndarray:
        """(NZ, NR) cell volumes per radian (zero where no cell)."""
        v = np.outer(self.dy, 0.5 * np.diff(self.rf**2))
        return _read_only(np.where(self.cell, v, 0.0))

    @cached_property
    def area_y(self) -> np.ndarray:
        """(NR,) axial face areas per radian."""
        return _read_only(0.5 * np.diff(self.rf**2))


def _read_only(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


_PER_GRID_KEPT = 8  # entries a per-grid store keeps (a few grids at a time: tests, benchmarks)


def per_grid(store: dict, g: Grid, key: tuple, build: Callable[[], T]) -> T:
    """What build() makes for grid g and key, kept in store: computed once per grid
    object (the entry holds the grid, so a new grid at a reused id() is a miss)."""
    k = (id(g),) + key
    hit = store.get(k)
    if hit is not None and hit[0] is g:
        return hit[1]
    if len(store) >= _PER_GRID_KEPT:
        store.pop(next(iter(store)))
    value = build()
    store[k] = (g, value)
    return value


def vessel_grid(cfg: VesselConfig, nr: int, nz: int) -> Grid:
    """The MAC grid of the vessel at NR x NZ (the OpenFOAM mesh's cells)."""
    lay = vessel_layout(cfg, nr, nz)
    rf = np.array(radial_faces(lay))
    rc = 0.5 * (rf[1:] + rf[:-1])
    depth_f = np.array(lay.cell_depth_edges())
    yf = cfg.height - depth_f
    yc = 0.5 * (yf[1:] + yf[:-1])
    nzc, nrc = len(yc), len(rc)

    # columns present in each cell row, and the screen band the row lies in (the
    # mesh layout's blocks, foamgran.vessel.mesh)
    cum = np.cumsum((0,) + lay.r_cells)
    ncol = np.zeros(nzc, dtype=int)
    screen: list[str | None] = []
    k = 0
    for j, n in enumerate(lay.d_cells):
        ncol[k : k + n] = cum[lay.columns_in_row(j)]
        screen += [lay.row_screen[j]] * n
        k += n
    cell = np.arange(nrc)[None, :] < ncol[:, None]

    rkind = np.full((nzc, nrc + 1), NONE, dtype=int)
    uf_r = np.zeros((nzc, nrc + 1))
    # band areas per radian for the imposed superficial velocity
    band_area: dict[str, float] = {}
    for kk, name in enumerate(screen):
        if name:
            band_area[name] = band_area.get(name, 0.0) + rf[ncol[kk]] * (yf[kk] - yf[kk + 1])
    for kk in range(nzc):
        rkind[kk, 0] = AXIS
        rkind[kk, 1 : ncol[kk]] = INTERIOR
        name = screen[kk]
        if name:
            sc = getattr(cfg.ports, name)
            rkind[kk, ncol[kk]] = SCREEN
            uf_r[kk, ncol[kk]] = sc.velocity * sc.area / (2 * math.pi) / band_area[name]
        else:
            rkind[kk, ncol[kk]] = WALL

    ykind = np.full((nzc + 1, nrc), NONE, dtype=int)
    uf_y = np.zeros((nzc + 1, nrc))
    ykind[0, : ncol[0]] = INLET
    for kf in range(1, nzc):
        both = cell[kf - 1] & cell[kf]
        one = cell[kf - 1] ^ cell[kf]
        ykind[kf, both] = INTERIOR
        ykind[kf, one] = WALL
    p = cfg.ports
    ay = 0.5 * np.diff(rf**2)
    bottom = cell[nzc - 1]
    out_cols = bottom & (rc > p.outlet.r_inner - LENGTH_TOL) & (rc < p.outlet.r_outer + LENGTH_TOL)
    in3_cols = bottom & (rc > p.inlet3.r_inner - LENGTH_TOL) & (rc < p.inlet3.r_outer + LENGTH_TOL)
    ykind[nzc, bottom] = WALL
    ykind[nzc, out_cols] = OUTLET
    ykind[nzc, in3_cols] = INLET3
    uf_y[nzc, in3_cols] = p.inlet3.velocity * p.inlet3.area / (2 * math.pi) / ay[in3_cols].sum()

    source = np.zeros((nzc, nrc))
    source_v = np.zeros((nzc, nrc))
    for s in (p.inlet1, p.inlet2):
        layers = list(source_layers(lay, s))
        rings = zone_rings(lay, s)
        vol = sum((yf[kk] - yf[kk + 1]) * ay[:rings].sum() for kk in layers)
        for kk in layers:
            source[kk, :rings] = s.velocity * s.area / (2 * math.pi) / vol
            source_v[kk, :rings] = s.velocity
    return Grid(nrc, nzc, rf, rc, yf, yc, cell, rkind, ykind, uf_r, uf_y, source, source_v, tuple(screen))
