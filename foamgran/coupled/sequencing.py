"""Grid sequencing for the first stage: its r_s from the same stage solved on a
grid half as fine.

On 72x164 (fixed source zones, the wall cells' shear without the slip) the
d0 = 0.1 stage takes 46 Newton iterations (~30 s) from the slice balance's
column. Solved first on 18x41 and 36x82 and started from the 36x82 state's r_s,
interpolated, it takes 13 (~9 s, ~12 s with the coarse stages), to the same
state (p within 1e-6 Pa). Only r_s is carried over; the other unknowns are the
column's (plug flow, p_rgh = 0). With every unknown interpolated the start's
residual was twice as large (rms 25 against 13) and the stage stalled (1.0 with
Picard steps, 3.8 exact): the wall and jet layers are a cell or two wide, and their
velocities do not interpolate. The first row keeps its interpolated r_s too: set
to the inflow's, as the column has it, the 72x164 stage stalled.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import RegularGridInterpolator

from ..errors import UserError
from ..vessel.model import VesselConfig
from .equations import Equations
from .grid import Grid, vessel_grid

MIN_NR = 18  # no coarser grid than this many columns (the paper's coarsest grid, 18x41)


def coarser_grid(cfg: VesselConfig, g: Grid) -> Grid | None:
    """The vessel's grid at half the cells each way, or None where that is below
    MIN_NR columns or the ports do not fit it."""
    nr, nz = g.nr // 2, g.nz // 2
    if nr < MIN_NR:
        return None
    try:
        return vessel_grid(cfg, nr, nz)
    except UserError:
        return None


def prolong_r_s(coarse: Equations, xc: np.ndarray, fine: Equations) -> np.ndarray:
    """The coarse state's r_s at the fine grid's cell centres: bilinear between
    coarse cell centres, linearly extrapolated past the outer ones (top and bottom
    rows, wall column). A row narrower than the widest one is extended by its wall
    cell's value, so that a fine cell beside a step of the vessel's radius sees it."""
    gc, gf = coarse.g, fine.g
    field = coarse.lay.cell_field(coarse.lay.block(xc, "a"))
    for k in range(gc.nz):  # each row's wall value out to the widest column
        n = int(gc.cell[k].sum())
        field[k, n:] = field[k, n - 1]
    # heights ascending for the interpolator (rows are stored from the top)
    interp = RegularGridInterpolator((gc.yc[::-1], gc.rc), field[::-1], bounds_error=False, fill_value=None)
    k, i = fine.lay.cells.T
    return interp(np.column_stack([gf.yc[k], gf.rc[i]]))
