"""Real granularSimpleFoam runs on coarse meshes against the paper's statements.

Grids keep the cell size near 0.125 m across and 0.25 m along the height,
so widths 1, 2, 3 m use 8, 16, 24 cells across.
"""

from __future__ import annotations

import json
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from foamgran.post.janssen import G

RHO = 1132.4
pytestmark = pytest.mark.solver


def p_at(s: dict, depth: float) -> float:
    cl = s["centerline"]
    return float(np.interp(depth, cl["depth_m"], cl["P_Pa"]))


def test_frictionless_is_hydrostatic_with_flat_profile(channel_runs):
    s = channel_runs(phi="0", cells="16x48")
    assert s["converged"] is True
    # P at 10 m depth within 2% of rho g z = 111.1 kPa
    assert p_at(s, 10.0) == pytest.approx(RHO * G * 10.0, rel=0.02)
    # ~1.33e5 Pa at the bottom (last cell centre, 0.125 m above the exit)
    cl = s["centerline"]
    assert cl["P_Pa"][-1] == pytest.approx(RHO * G * cl["depth_m"][-1], rel=0.02)
    assert cl["P_Pa"][-1] > 1.3e5
    v = np.array(s["cross_section"]["v_m_s"])
    assert len(v) == 16
    assert v.min() / v.max() > 0.95


@pytest.mark.parametrize("width, nx", [(1, 8), (2, 16), (3, 24)])
def test_friction_rises_then_saturates(channel_runs, width, nx):
    s = channel_runs(phi="30", width=str(width), cells=f"{nx}x48")
    assert s["converged"] is True
    sat = RHO * G * width / (2 * np.sin(np.radians(30)))
    # near the top P grows at a good part of the hydrostatic rate; at 8-9 m
    # (clear of the exit distortion, which reaches ~D/2 up) it has levelled off
    slope_top = (p_at(s, 1.25) - p_at(s, 0.25)) / 1.0
    slope_deep = (p_at(s, 9.0) - p_at(s, 8.0)) / 1.0
    assert slope_top > 0.3 * RHO * G
    assert 0 <= slope_deep < 0.1 * RHO * G
    assert p_at(s, 1.0) < p_at(s, 3.0) < p_at(s, 9.0)
    assert p_at(s, 9.0) < 0.5 * RHO * G * 9.0  # far below hydrostatic
    assert p_at(s, 9.0) == pytest.approx(sat * (1 - np.exp(-2 * 0.5 * 9.0 / width)), rel=0.1)


def test_saturated_pressure_proportional_to_width(channel_runs):
    # 9 m: saturated for D = 1 and 3 m (Janssen: 100% and 95%), above the exit
    p = {w: p_at(channel_runs(phi="30", width=str(w), cells=f"{n}x48"), 9.0) for w, n in ((1, 8), (3, 24))}
    ratio = p[3] / p[1]
    assert 2.7 <= ratio <= 3.3, ratio


def test_pressure_decreases_with_friction(channel_runs):
    phis = [0, 10, 20, 30, 45]
    runs = [channel_runs(phi=str(phi), cells="16x48") for phi in phis]
    assert all(r["converged"] for r in runs)
    p9 = [p_at(r, 9.0) for r in runs]
    assert all(a > b for a, b in pairwise(p9)), p9


def test_smooth_regularisation_gives_the_same_column(channel_runs):
    # Delta = sqrt(rate^2 + d0^2) instead of the paper's max(rate, d0): no
    # kink at d0, the same rigid-plastic limit, so the Janssen column must be
    # the paper's (measured: P(3 / 9 m) 17636 / 22082 Pa against 17854 /
    # 22016 Pa)
    paper = channel_runs(phi="30", cells="16x48")
    smooth = channel_runs(phi="30", cells="16x48", regularisation="smooth")
    assert smooth["converged"] is True
    log = (Path(smooth["case_dir"]) / "log.granularSimpleFoam").read_text()
    assert "regularisation smooth" in log
    for depth in (1.0, 3.0, 6.0, 9.0):
        assert p_at(smooth, depth) == pytest.approx(p_at(paper, depth), rel=0.02)
    sat = RHO * G * 2.0 / (2 * np.sin(np.radians(30)))
    assert p_at(smooth, 9.0) == pytest.approx(sat * (1 - np.exp(-2 * 0.5 * 9.0 / 2.0)), rel=0.1)


def _patch_flux(case: Path, time: float, patch: str) -> float:
    """The solver's volume flux phi through a patch at a written time (m^3/s
    through the 2-D case's one cell of thickness; positive out)."""
    from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

    phi = ParsedParameterFile(str(case / f"{time:g}" / "phi"))["boundaryField"][patch]["value"]
    if phi.isUniform():  # one value for every face of the patch
        faces = ParsedParameterFile(str(case / "constant" / "polyMesh" / "boundary"), boundaryDict=True)
        n = next(int(d["nFaces"]) for name, d in zip(faces[::2], faces[1::2]) if name == patch)
        return n * float(phi.val)
    return float(np.sum(np.asarray(phi.val, dtype=float)))


def test_plug_flow_and_outflow(channel_runs):
    # The template fixes the bottom's outflow (templates/channel/0/U); the rest is
    # the solver's: the open top (zeroGradient U, P = 0) takes in what continuity
    # asks, every cross-section carries it, and the core moves as one block, a
    # little faster than the bulk because the wall cells lag behind.
    s = channel_runs(phi="20", cells="16x48")
    assert s["converged"] is True
    case, par = Path(s["case_dir"]), s["parameters"]
    v_out = par["outflow_velocity"]
    bottom = _patch_flux(case, s["time"], "bottom")
    top = _patch_flux(case, s["time"], "top")
    # in at the top what leaves at the bottom, to the iteration's tolerance
    # (1e-6, tol_P and tol_U; measured 3e-10)
    assert top < 0 < bottom
    assert -top == pytest.approx(bottom, rel=1e-6)
    x = np.array(s["cross_section"]["x_m"])
    v = np.array(s["cross_section"]["v_m_s"])
    # the section at mid-height carries the outflow: its cell-centre velocities
    # (uniform cells) average to the bulk velocity, within what the momentum
    # interpolation lets cell-centre velocities differ from the face fluxes
    # (measured 4e-8 here, 2e-5 in the exit's row)
    assert np.mean(v) == pytest.approx(v_out, rel=1e-3)
    core = np.abs(x - 0.5 * par["width"]) <= 0.25 * par["width"]
    # the core moves as one block: spread below 1% across the middle half
    assert v[core].min() / v[core].max() > 0.99
    assert v[core].min() > v_out > v.min()


def test_cross_section_is_mirror_symmetric(channel_runs):
    # The channel's mesh, walls and boundary values are symmetric about the
    # centreline x = D/2, so the converged state must be: P and the downward
    # velocity even in x - D/2, the cross-flow odd. Only the order of the
    # linear solvers' sweeps is not symmetric, and at convergence (relative
    # change per iteration below tol_P = tol_U = 1e-6) an asymmetry above that
    # order would be a one-sided term (a wall law on one wall, a one-sided
    # gradient). Measured below float32 resolution (P, v) and 6e-11 (u).
    from foamgran.post.foamdata import read_latest

    s = channel_runs(phi="20", cells="16x48")
    data = read_latest(Path(s["case_dir"]))
    H = s["parameters"]["height"]
    c, P, U = data.centres, data.fields["P"], data.fields["U"]
    x, y = np.round(c[:, 0], 9), np.round(c[:, 1], 9)
    heights = np.unique(y)
    for depth in (1.0, 3.0, 6.0, 9.0, 11.0):
        row = np.where(y == heights[np.argmin(np.abs(heights - (H - depth)))])[0]
        row = row[np.argsort(x[row])]
        assert len(row) == s["parameters"]["nx"]
        assert x[row] + x[row][::-1] == pytest.approx(s["parameters"]["width"])  # mirror images
        Pr, v, u = P[row], -U[row, 1], U[row, 0]
        assert np.max(np.abs(Pr - Pr[::-1])) < 1e-6 * np.max(np.abs(Pr)), depth
        assert np.max(np.abs(v - v[::-1])) < 1e-6 * np.max(np.abs(v)), depth
        assert np.max(np.abs(u + u[::-1])) < 1e-6 * np.max(np.abs(v)), depth


def test_summary_contract(channel_runs, tmp_path):
    s = channel_runs(phi="20", cells="16x48")
    on_disk = json.loads((Path(s["case_dir"]) / "post" / "summary.json").read_text())
    for key in ("kind", "converged", "iterations", "wall_time_s", "parameters", "centerline", "cross_section"):
        assert key in on_disk
    assert on_disk["kind"] == "channel"
    cl, cs = on_disk["centerline"], on_disk["cross_section"]
    assert len(cl["depth_m"]) == len(cl["P_Pa"]) == len(cl["v_m_s"]) == 48
    assert np.all(np.diff(cl["depth_m"]) > 0) and 0 < cl["depth_m"][0] < cl["depth_m"][-1] < 12
    assert cs["depth_m"] == pytest.approx(6.0)
    assert np.all(np.diff(cs["x_m"]) > 0) and 0 < cs["x_m"][0] and cs["x_m"][-1] < 2
    assert on_disk["parameters"]["phi"] == 20 and on_disk["parameters"]["phi_wall"] == 20
    assert on_disk["iterations"] > 0 and on_disk["wall_time_s"] > 0


def test_paraview_files_open(channel_runs):
    import pyvista as pv

    case = Path(channel_runs(phi="20", cells="16x48")["case_dir"])
    r = pv.OpenFOAMReader(str(case / "case.foam"))
    r.set_active_time_value(r.time_values[-1])
    m = r.read()["internalMesh"]
    assert {"P", "U", "eta"} <= set(m.cell_data.keys())
    vtm = sorted((case / "VTK").glob("*.vtm"))
    assert vtm
    blocks = pv.read(vtm[-1])
    assert "P" in blocks["internal"].cell_data.keys()
