"""granularTwoPhaseFoam with `algorithm Newton` (granularNewton's vesselNewtonSystem) on the coarse vessel."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import assert_continuity, check_jacobian, jacobian_difference, pattern_difference

from foamgran.post.vessel import mid_radius_mean

pytestmark = pytest.mark.solver

GRID = "18x41"


def test_case2_newton_converges_near_simple(vessel_runs):
    """Case 2 by plain Newton from the uniform start: converged with both phases'
    continuity closed, in a few Newton steps, and near the SIMPLE solution of the
    same grid. The two differ in the pressure stabilisation (Rhie-Chow 1/A with
    the drag eliminated, against the bounded per-phase weights of the Newton
    residual): the mid-radius P (1-11 m) differs by -0.12 % on 18x41, -0.01 % on
    36x82 and -0.02 % on 72x164 (docs/results.md, "Vessel on Newton"; -1.62 % on
    18x41 before the cell gradients were extrapolated at the fixed-velocity
    boundaries)."""
    newton = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton")
    simple = vessel_runs(preset="paper-case2", grid=GRID, algorithm="simple")
    assert newton["converged"], newton["status"]
    assert newton["parameters"]["algorithm"] == "newton"
    assert newton["iterations"] <= 15  # Newton steps (8 measured; 23 before)
    assert_continuity(newton, 1e-5)
    rel = mid_radius_mean(newton["axial"]) / mid_radius_mean(simple["axial"]) - 1
    assert abs(rel) < 0.005, rel
    # the solid fed is the solid discharged, and every liquid port carries its flow
    assert abs(newton["mass_balance"]["solid"]["imbalance"]) < 1e-9
    assert abs(newton["mass_balance"]["liquid"]["imbalance"]) < 1e-6


def _alternating(summary: dict) -> tuple[np.ndarray, np.ndarray]:
    """|u_i - (u_i-1 + u_i+1)/2|/2 of the liquid's axial velocity down the
    mid-radius (summary.json's `axial` profile), and the depths it is at."""
    u, z = np.array(summary["axial"]["v_f_m_s"]), np.array(summary["axial"]["depth_m"])
    return np.abs(u[1:-1] - 0.5 * (u[:-2] + u[2:])) / 2, z[1:-1]


def test_case2_newton_velocities_alternate_no_more_than_simple(vessel_runs):
    """The momentum rows' cell gradients of p_rgh and r_s P are extrapolated at
    the boundaries where the velocities are fixed (newtonFields::extrapolatedGrad):
    with the patch values there (zeroGradient halves the normal gradient) the
    Newton solution's cell velocities carried an odd-even mode of 0.22 m/s down
    the mid-radius, 22x SIMPLE's. Now its largest alternating part, anywhere down
    the column, is SIMPLE's own (at the jets of inlets 1 and 2): 11.2 against 10.1
    mm/s on 18x41 (docs/notebook/2026-12-24-newton-boundary-gradients.md)."""
    newton, _ = _alternating(vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton"))
    simple, _ = _alternating(vessel_runs(preset="paper-case2", grid=GRID, algorithm="simple"))
    assert newton.max() < 1.25 * simple.max(), (newton.max(), simple.max())


def test_case2_newton_two_ranks_equal_serial(vessel_runs):
    serial = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton")
    par = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton", np=2)
    assert par["converged"], par["status"]
    a, b = np.array(serial["axial"]["P_Pa"]), np.array(par["axial"]["P_Pa"])
    assert np.max(np.abs(a - b)) <= 1e-4 * np.max(np.abs(a))


def test_case2_newton_four_ranks_run(vessel_runs):
    """--np 4 (oversubscribed on 2 cores) converges with both phases' continuity
    closed, and its P is the serial one within 1e-4 of the largest P (8.7e-6
    measured; 1.06e-3 while the cell velocities carried the odd-even mode,
    which the four ranks settled differently in the two top rows)."""
    serial = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton")
    par = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton", np=4)
    assert par["converged"], par["status"]
    assert_continuity(par, 1e-6)
    a, b = np.array(serial["axial"]["P_Pa"]), np.array(par["axial"]["P_Pa"])
    assert np.max(np.abs(a - b)) <= 1e-4 * np.max(np.abs(a))


def test_case2_newton_velocities_have_no_odd_even_mode(vessel_runs):
    """In the top 2 m (above the jets of inlets 1 and 2) the alternating part of
    the liquid's axial velocity down the mid-radius (interpolated at r = R/2)
    stays below the inflow speed (2.4 mm/s). SIMPLE on 18x41: 0.39 mm/s; Newton
    1.3 mm/s with the momentum rows' boundary gradients second order in the
    normal direction (9.8 mm/s with first order, 170 mm/s with the patch
    values), 0.38 on 36x82 and 0.14 on 72x164 (SIMPLE 0.39 and 0.28)."""
    s = vessel_runs(preset="paper-case2", grid=GRID, algorithm="newton")
    alternating, z = _alternating(s)
    assert alternating[z < 2.0].max() < s["parameters"]["config"]["ports"]["inlet"]["velocity"]


def test_case3_newton_follows_the_branch_and_stops_diverged(vessel_runs):
    """Case 3 (Mohr-Coulomb) on Newton today, with the defaults of --algorithm
    newton for it (smooth regularisation, harmonic eta, central momentum
    convection): the steps in ln d0 converge from 4.4 down to 7.4e-3 1/s and
    fail there; the pseudo-arclength continuation from the last two steps finds
    the branch turning back and forth between 7.4e-3 and 8.9e-3 (7 turning
    points) until its corrector fails (docs/notebook/2026-12-24-newton-boundary-
    gradients.md; with the boundary cells' patch values the branch got to
    7.2e-5, pushed on by an inconsistent top row). The run ends DIVERGED with
    the last branch point on disk, and post labels it so."""
    s = vessel_runs(preset="paper-case3", grid=GRID, algorithm="newton")
    assert s["parameters"]["regularisation"] == "smooth"
    assert s["status"] == "diverged", s["status"]
    assert "not a converged solution" in s["message"]
    log = (Path(s["case_dir"]) / "log.granularTwoPhaseFoam").read_text()
    start = float(re.search(r"Pseudo-arclength continuation from d0 = (\S+),", log).group(1))
    assert start < 2e-2  # the d0 steps got this far (7.4e-3)
    points = [float(m) for m in re.findall(r"Pseudo-arclength: point at d0 = (\S+) ", log)]
    assert log.count("Pseudo-arclength: turning point") >= 2
    assert max(points) > 1.1 * start  # the branch turned back to larger d0 (8.9e-3)
    assert "DIVERGED: the pseudo-arclength corrector failed" in log
    P = np.array(s["axial"]["P_Pa"])
    assert np.all(np.isfinite(P)) and P.max() > 0


@pytest.mark.parametrize("preset, np_", [("paper-case2", 1), ("paper-case2", 2), ("paper-case3", 1)])
def test_vessel_jacobian_pattern_leaves_out_no_coupling(vessel_runs, build, tmp_path, preset, np_):
    """The Jacobian's pattern pairs the unknowns over only the layers of cells
    their equations reach (vesselNewtonSystem::couplingLayers: the drag in the
    cell, the liquid's viscosity one layer, ...): 82 colours on 18x41 against
    102 for every pair over the two-layer stencil. At case 2's solution and at
    case 3's last branch point (plastic and viscous cells) the coloured Jacobian
    on it is the one on the whole stencil, entry for entry (difference 0
    measured), serial and on 2 ranks (the rows next to a boundary across the
    processor patch). Both differ from PETSc's full finite-difference Jacobian
    by 6.1e-7 (case 2) and 1.4e-6 (case 3): the rows coupled beyond two layers
    of cells (the inlet-load row, the discharge cells along the outlet), which
    neither pattern has, so this comparison cannot see them."""
    s = vessel_runs(preset=preset, grid=GRID, algorithm="newton")
    # (on 2 ranks the comparison of the patterns only: `check pattern`)
    log = check_jacobian(Path(s["case_dir"]), build, tmp_path, np_, "jacobian" if np_ == 1 else "pattern")
    on_pattern, on_stencil, diff = pattern_difference(log)
    assert on_pattern < on_stencil
    assert diff < 1e-12
    if np_ == 1:
        assert jacobian_difference(log) < 1e-5


def test_unknown_algorithm_is_one_line_error(build, tmp_path):
    """granularTwoPhaseFoam's algorithm is a runtime-selectable family
    (vesselAlgorithm): an unknown `algorithm` word is bad input, one line
    naming the valid words, exit code 2 (as granularSimpleFoam's)."""
    from foamgran.errors import UserError
    from foamgran.runner import run_case
    from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

    case = tmp_path / "v"
    setup_vessel(case, vessel_spec_from_args(preset="paper-case2", grid=GRID, algorithm="simple"))
    f = case / "system" / "fvSolution"
    text = f.read_text()
    assert "algorithm       SIMPLE;" in text
    f.write_text(text.replace("algorithm       SIMPLE;", "algorithm       Picard;"))
    with pytest.raises(UserError, match=r"algorithm Picard is unknown; give one of 2\(Newton SIMPLE\)"):
        run_case(case, show_progress=False)


@pytest.mark.parametrize("option, message", [
    ("ksp_tpye=gmres", r"did not use the option\(s\) 1\(ksp_tpye\)"),
    ("pc_factor_mat_solver_type=mumpss", "Could not locate solver type mumpss"),
])
def test_bad_petsc_option_is_refused_at_setup(build, tmp_path, capsys, option, message):
    """The vessel's --petsc as the channel's: granularTwoPhaseFoam -checkSettings
    builds the PETSc solver from the case's options at setup; a bad one is one
    line naming --petsc, exit code 2, and nothing is written."""
    from conftest import cli

    case = tmp_path / "v"
    rc, _, err = cli("setup", "vessel", case, "--preset", "paper-case2", "--grid", GRID, "--algorithm", "newton",
                     "--petsc", option, capsys=capsys)
    assert rc == 2
    # (the default vessel file's side-flow warning comes first)
    lines = [ln for ln in err.strip().splitlines() if not ln.startswith("warning: liquid side flows")]
    assert len(lines) == 1 and lines[0].startswith("foamgran: error: --petsc: ") and "Traceback" not in err
    assert re.search(message, lines[0])
    assert not case.exists() and list(tmp_path.iterdir()) == []


def test_petsc_options_from_setup_reach_the_vessel_solve(build, tmp_path, capsys):
    from conftest import cli

    case = tmp_path / "v"
    rc, _, err = cli("setup", "vessel", case, "--preset", "paper-case2", "--grid", GRID, "--algorithm", "newton",
                     "--petsc", "ksp_converged_reason", capsys=capsys)
    assert rc == 0, err
    assert "Settings checked: usable" in (case / "log.checkSettings").read_text()
    assert not any(case.glob("[1-9]*")), "the check wrote a time folder"
    assert cli("run", case, "--quiet", capsys=capsys)[0] == 0
    log = (case / "log.granularTwoPhaseFoam").read_text()
    assert "PETSc options -ksp_converged_reason" in log
    n = len(re.findall(r"Linear solve converged", log))
    steps = int(json.loads((case / "run.json").read_text())["iterations"])
    assert n >= steps > 0

