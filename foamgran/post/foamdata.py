"""Reading OpenFOAM results with pyvista's OpenFOAMReader (case.foam)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyvista as pv

from ..errors import UserError


@dataclass
class CellData:
    time: float
    centres: np.ndarray  # (n, 3)
    fields: dict[str, np.ndarray]
    patches: dict[str, dict[str, np.ndarray]]  # patch -> field -> face values
    patch_centres: dict[str, np.ndarray]
    patch_areas: dict[str, np.ndarray]
    volumes: np.ndarray
    heights: np.ndarray | None = None  # (n,) each cell's extent in y, the vertical

    @property
    def radii(self) -> np.ndarray:
        """Distance of the cell centres from the y axis (a wedge's or a 3-D sector's)."""
        return np.hypot(self.centres[:, 0], self.centres[:, 2])


def read_latest(case: Path) -> CellData:
    """Cell-centre fields and patch face values at the latest written time."""
    return read_time(case, None)


def read_time(case: Path, time: float | None) -> CellData:
    """Cell-centre fields and patch face values at written time `time` (None:
    the latest)."""
    foam = case / "case.foam"
    if not foam.exists():
        foam.touch()
    r = pv.OpenFOAMReader(str(foam))
    times = [t for t in r.time_values if t > 0]
    if not times:
        raise UserError(f"CASE: {case} has no results yet; run `foamgran run {case}` first")
    if time is not None and time not in times:
        raise UserError(f"CASE: {case} has no written time {time:g}")
    r.set_active_time_value(times[-1] if time is None else time)
    r.cell_to_point_creation = False
    r.enable_all_patch_arrays()
    data = r.read()
    internal = data["internalMesh"]
    fields = {k: np.asarray(internal.cell_data[k]) for k in internal.cell_data.keys()}
    patches, pcentres, pareas = {}, {}, {}
    if "boundary" in data.keys():
        b = data["boundary"]
        for name in b.keys():
            blk = b[name]
            if blk is None or blk.n_cells == 0:
                continue
            patches[name] = {k: np.asarray(blk.cell_data[k]) for k in blk.cell_data.keys()}
            pcentres[name] = np.asarray(blk.cell_centers().points)
            pareas[name] = np.asarray(blk.compute_cell_sizes(length=False, volume=False)["Area"])
    vols = np.asarray(internal.compute_cell_sizes(length=False, area=False)["Volume"])
    return CellData(float(r.active_time_value), np.asarray(internal.cell_centers().points), fields, patches, pcentres,
                    pareas, vols, _cell_heights(internal))


def _cell_heights(mesh: pv.UnstructuredGrid) -> np.ndarray:
    """Each cell's extent in y (max - min over its points)."""
    y = np.asarray(mesh.points)[np.asarray(mesh.cell_connectivity), 1]
    starts = np.asarray(mesh.cell_offsets)[:-1]
    return np.maximum.reduceat(y, starts) - np.minimum.reduceat(y, starts)


def column_average(centres: np.ndarray, values: np.ndarray, x0: float, axis: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Values on the line {coord[axis] = x0}, averaging the two nearest cell columns
    when x0 falls between them; returns (other coordinate sorted, values)."""
    coords = np.round(centres[:, axis], 9)
    cols = np.unique(coords)
    d = np.abs(cols - x0)
    nearest = cols[np.argsort(d)[:2]]
    if len(cols) == 1 or not np.isclose(d.min(), np.sort(d)[1], rtol=1e-6, atol=1e-9):
        nearest = nearest[:1]
    other = 1 - axis if axis in (0, 1) else 0
    parts = []
    for c in nearest:
        sel = coords == c
        o = np.argsort(centres[sel, other])
        parts.append((centres[sel, other][o], values[sel][o]))
    pos = parts[0][0]
    val = np.mean([p[1] for p in parts], axis=0)
    return pos, val
