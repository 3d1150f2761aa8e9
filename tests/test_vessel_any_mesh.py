"""The two-fluid Newton solver on meshes foamgran's blockMesh writer did not shape
(issue 38, "Any mesh"): a perturbed, non-orthogonal wedge, and a 3-D sector.
Case 2 (viscous) by plain Newton; each must converge with both phases'
continuity closed and give the pressure of the regular wedge."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from conftest import assert_continuity, check_jacobian, pattern_difference

from foamgran.casefiles import run_utility
from foamgran.foamfiles import read_boundary, read_list, write_points
from foamgran.post.dispatch import post_case
from foamgran.runner import run_case
from foamgran.vessel.config import DEFAULT_CONFIG
from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

pytestmark = pytest.mark.solver

GRID = "18x41"
DEPTHS = (3.0, 6.0, 9.0)  # m


def perturb_points(case: Path, amplitude: float, seed: int = 1) -> None:
    """Move every point of the wedge that is on no patch but its sides (front,
    back) by a random offset of up to `amplitude` x the smallest radial spacing,
    radially and axially, the same for a point's front and back copy (so the
    sides stay planes through the axis). The walls, ports, screens and the axis
    keep their points."""
    poly = case / "constant" / "polyMesh"
    pts = np.asarray(read_list(poly / "points"), dtype=float)
    faces = read_list(poly / "faces")
    fixed = np.zeros(len(pts), dtype=bool)
    for _, d in read_boundary(poly / "boundary"):
        if d["type"] not in ("wedge", "empty"):
            start = int(d["startFace"])
            for f in faces[start:start + int(d["nFaces"])]:
                fixed[np.asarray(f, dtype=int)] = True
    r = np.hypot(pts[:, 0], pts[:, 2])
    fixed |= r < 1e-9
    dr = np.diff(np.unique(np.round(r, 9))).min()
    _, node = np.unique(np.round(np.c_[r, pts[:, 1]], 9), axis=0, return_inverse=True)
    node = node.ravel()
    d = np.random.default_rng(seed).uniform(-1, 1, size=(node.max() + 1, 2))[node] * amplitude * dr
    d[fixed] = 0
    scale = (r + d[:, 0]) / np.where(r > 0, r, 1)
    new = pts * np.c_[scale, np.ones(len(pts)), scale]
    new[:, 1] += d[:, 1]
    write_points(poly / "points", new)


def p_at(s: dict, depths: tuple[float, ...] = DEPTHS) -> np.ndarray:
    a = s["axial"]
    return np.interp(depths, a["depth_m"], a["P_Pa"])


def test_perturbed_wedge_converges_near_the_regular_one(vessel_runs, build, tmp_path):
    """Interior points moved by up to 0.1 of the smallest radial cell (checkMesh:
    non-orthogonality 11 deg on average, 49 deg at most on 18x41, against 0 on
    the blockMesh wedge): Newton converges in 7 steps (8 on the regular mesh),
    the continuity errors stay below 1e-5, the bound of the regular mesh's test
    (the stopping rule is the max norm of the scaled rows, 1e-9, which lets the
    summed error reach ~1e-6: 1.3e-6 measured for the solid after 7 steps, 8
    steps and far less with the Jacobian's colouring before), and P at 3, 6 and
    9 m is within 1 % of the regular wedge's (measured +0.11, +0.57, +0.98 %)."""
    from foamgran import toolchain

    regular = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton")
    case = tmp_path / "perturbed"
    setup_vessel(case, vessel_spec_from_args(preset="paper-case2", grid=GRID, algorithm="newton"))
    perturb_points(case, 0.1)
    run_utility(["checkMesh"], case, toolchain.run_env(build), "log.checkMesh")
    check = (case / "log.checkMesh").read_text()
    m = re.search(r"Mesh non-orthogonality Max: (\S+) average: (\S+)", check)
    assert m and float(m.group(2)) > 5 and float(m.group(1)) > 30, m and m.group(0)
    assert "Mesh OK." in check
    result = run_case(case, show_progress=False)
    assert result.converged, result.status
    s = post_case(case)
    assert s["converged"]
    assert_continuity(s, 1e-5)
    assert abs(s["mass_balance"]["solid"]["imbalance"]) < 1e-9
    assert abs(s["mass_balance"]["liquid"]["imbalance"]) < 1e-6
    rel = p_at(s) / p_at(regular) - 1
    assert np.all(np.abs(rel) < 0.01), rel
    # on a non-orthogonal mesh the liquid's corrected Laplacian reaches the
    # second layer too, and the Jacobian's pattern has it (102 colours, the
    # whole stencil's count; 82 on the regular wedge)
    on_pattern, on_stencil, diff = pattern_difference(check_jacobian(case, build, tmp_path, check="pattern"))
    assert diff < 1e-12
    assert on_pattern == on_stencil


def test_three_d_sector_converges_to_the_wedge(vessel_runs, build, tmp_path):
    """The same 5 deg of the vessel as a 3-D sector, 3 cells across with
    symmetryPlane sides (vessel.azimuthal_cells = 3; 2040 cells, 8 unknowns
    each: both phases' three velocity components): Newton converges in 8
    steps, and the axisymmetric flow comes out, P at 3, 6 and 9 m equal to the
    wedge's to 1e-4."""
    wedge = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton")
    cfg = tmp_path / "sector.toml"
    text = DEFAULT_CONFIG.read_text()
    assert "\nwedge_angle = " in text
    cfg.write_text(text.replace("\nwedge_angle = ", "\nazimuthal_cells = 3\nwedge_angle = ", 1))
    s = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton", config=cfg)
    assert s["converged"], s["status"]
    case = Path(s["case_dir"])
    boundary = dict(read_boundary(case / "constant" / "polyMesh" / "boundary"))
    assert boundary["front"]["type"] == boundary["back"]["type"] == "symmetryPlane"
    log = (case / "log.granularTwoPhaseFoam").read_text()
    assert "Newton: 16320 unknowns (8 per cell)" in log
    assert "Sector of 5 deg, sector fraction 0.0138888" in log
    assert_continuity(s, 1e-6)
    assert abs(s["mass_balance"]["liquid"]["imbalance"]) < 1e-6
    rel = p_at(s) / p_at(wedge) - 1
    assert np.all(np.abs(rel) < 1e-4), rel
    # the symmetryPlane sides are no boundary for the Jacobian's pattern (a
    # cell's own values, mirrored), and it leaves out nothing there either;
    # the sector's faces are up to 1.7 deg non-orthogonal (checkMesh), so the
    # liquid reaches two layers and the colours are the whole stencil's (256)
    on_pattern, on_stencil, diff = pattern_difference(check_jacobian(case, build, tmp_path, check="pattern"))
    assert diff < 1e-12
    assert on_pattern <= on_stencil
    # liquorPath scales the sector to the whole vessel as the solver does: the
    # liquor paths are the wedge's
    for source, path in wedge["liquor_path"].items():
        other = s["liquor_path"][source]
        assert other["inflow_m3_s"] == pytest.approx(path["inflow_m3_s"], rel=1e-3), source
        for port, share in path["to"].items():
            assert other["to"][port]["fraction"] == pytest.approx(share["fraction"], abs=1e-3), (source, port)
