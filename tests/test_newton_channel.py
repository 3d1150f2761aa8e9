"""granularSimpleFoam with `algorithm Newton` (solver_src/granularNewton) on coarse channels."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from conftest import jacobian_difference, run_solver, set_newton_entry, solver_log

pytestmark = pytest.mark.solver

CELLS = "12x36"


def p_at(s: dict, depth: float) -> float:
    cl = s["centerline"]
    return float(np.interp(depth, cl["depth_m"], cl["P_Pa"]))


def centre_speed(s: dict) -> float:
    cs = s["cross_section"]
    x, v = np.array(cs["x_m"]), np.array(cs["v_m_s"])
    return float(v[np.argmin(np.abs(x - 0.5 * (x.min() + x.max())))])


def test_newton_channel_matches_simple(channel_runs):
    n = channel_runs(phi="30", cells=CELLS, algorithm="newton")
    s = channel_runs(phi="30", cells=CELLS)
    assert n["converged"] is True and n["status"] == "converged"
    assert n["algorithm"] == "newton" and s["algorithm"] == "simple"
    # the same discrete momentum, continuity stabilised differently (an
    # O(h^2) difference): P at 9 m within 0.5 % of SIMPLE's (measured 0.25 %
    # at 12x36, 0.05 % at 24x72, 0.16 % at 48x144); at 3 m, where P still
    # curves, 0.55 % at 12x36, 0.15 % at 24x72 and 0.03 % at 48x144, so 1 %
    # here; the plug moves at the bulk speed
    assert p_at(n, 9.0) == pytest.approx(p_at(s, 9.0), rel=5e-3)
    assert p_at(n, 3.0) == pytest.approx(p_at(s, 3.0), rel=1e-2)
    assert centre_speed(n) == pytest.approx(n["derived"]["outflow_bulk_velocity_m_s"], rel=1e-2)
    # Newton steps, not thousands of SIMPLE iterations
    assert n["iterations"] < 0.5 * s["iterations"]
    log = Path(n["case_dir"]) / "log.granularSimpleFoam"
    text = log.read_text()
    assert re.search(r"^Convergence: residual = \S+ momentum = \S+ continuity = \S+ linear = 1$", text, re.MULTILINE)
    assert "Threshold continuation: d0 = 1e-05" in text


def test_newton_hydrostatic_when_frictionless(channel_runs):
    n = channel_runs(phi="0", cells=CELLS, algorithm="newton")
    assert n["converged"] is True
    assert p_at(n, 9.0) == pytest.approx(1132.4 * 9.81 * 9.0, rel=1e-2)


def test_newton_residual_is_simples_at_a_simple_solution(channel_runs, build, tmp_path):
    """The residual's momentum rows at a converged SIMPLE field equal UEqn.H's
    operators applied to it (SIMPLE's flux in the convection term, which is
    the only difference), and are small there. Continuity is not compared:
    the two discretisations' momentum interpolations differ, and Newton's
    continuity row at SIMPLE's field stays near 0.08 in its max norm
    (0.080 / 0.067 / 0.088 at 6x18 / 12x36 / 24x72, 2026-12-24), so it is only
    checked to be reported and finite."""
    s = channel_runs(phi="30", cells=CELLS)
    case = tmp_path / "c"
    shutil.copytree(s["case_dir"], case)
    f = case / "system" / "fvSolution"
    f.write_text(f.read_text().replace("algorithm       SIMPLE;", "algorithm       Newton;"))
    set_newton_entry(case, "check residual;")
    log = run_solver(case, build)
    m = re.search(r"momentum max\|F\| = (\S+) SIMPLE operators max\|F\| = (\S+) max difference = (\S+)"
                  r" continuity max\|F\| = (\S+)", log)
    assert m, log[-2000:]
    newton, simple, diff, cont = (float(g) for g in m.groups())
    # rows are over the cell's weight: the SIMPLE solution balances them to
    # its iteration tolerance, and Newton's rows are the same numbers
    assert simple < 1e-3
    assert diff < 1e-6
    assert newton < 1e-3
    assert np.isfinite(cont)
    time_dirs = [p for p in case.iterdir() if p.is_dir() and re.fullmatch(r"\d+", p.name)]
    assert (max(time_dirs, key=lambda p: int(p.name)) / "NewtonResidualU").is_file()


@pytest.mark.parametrize("np_", [1, 2])
def test_newton_jacobian_is_finite_differences(channel_runs, build, tmp_path, np_):
    """The coloured Jacobian (two-ring sparsity, across the processor patch
    on 2 ranks) against PETSc's full finite-difference one, at a SIMPLE
    solution (sheared wall cells, plastic and viscous cells)."""
    s = channel_runs(phi="30", cells="4x12")
    case = tmp_path / "c"
    shutil.copytree(s["case_dir"], case)
    f = case / "system" / "fvSolution"
    f.write_text(f.read_text().replace("algorithm       SIMPLE;", "algorithm       Newton;"))
    set_newton_entry(case, "check jacobian;")
    assert jacobian_difference(solver_log(case, build, np_)) < 1e-10


def test_newton_two_ranks_equal_serial(channel_runs):
    serial = channel_runs(phi="30", cells=CELLS, algorithm="newton")
    par = channel_runs(phi="30", cells=CELLS, algorithm="newton", np=2)
    assert par["converged"], par["status"]
    a, b = np.array(serial["centerline"]["P_Pa"]), np.array(par["centerline"]["P_Pa"])
    assert np.max(np.abs(a - b)) <= 1e-6 * np.max(np.abs(a))


def test_unknown_petsc_option_is_one_line_error(build, tmp_path):
    from foamgran.channel.setup import setup_channel
    from foamgran.channel.spec import channel_spec_from_args
    from foamgran.errors import UserError
    from foamgran.runner import run_case

    case = tmp_path / "c"
    setup_channel(case, channel_spec_from_args(cells="4x12", algorithm="newton"))
    f = case / "system" / "fvSolution"
    f.write_text(f.read_text().replace("    petsc\n    {\n", "    petsc\n    {\n        ksp_tpye gmres;\n"))
    with pytest.raises(UserError, match="ksp_tpye"):
        run_case(case, show_progress=False)


@pytest.mark.parametrize("option, message", [
    ("ksp_tpye=gmres", r"did not use the option\(s\) 1\(ksp_tpye\)"),
    ("ksp_type=gmress", "Unable to find requested KSP type gmress"),
    ("pc_factor_mat_solver_type=mumpss", "Could not locate solver type mumpss"),
])
def test_bad_petsc_option_is_refused_at_setup(build, tmp_path, capsys, option, message):
    from conftest import cli

    case = tmp_path / "c"
    rc, _, err = cli("setup", "channel", case, "--cells", "4x12", "--algorithm", "newton", "--petsc", option,
                     capsys=capsys)
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("foamgran: error: --petsc: ") and "Traceback" not in err
    assert re.search(message, lines[0])
    # nothing written: no case, no staging folder left behind
    assert not case.exists() and list(tmp_path.iterdir()) == []


def test_petsc_options_from_setup_reach_the_solve(build, tmp_path, capsys):
    from conftest import cli

    case = tmp_path / "c"
    rc, _, _ = cli("setup", "channel", case, "--cells", "4x12", "--algorithm", "newton",
                   "--petsc", "ksp_type=bcgs", "--petsc", "ksp_converged_reason", capsys=capsys)
    assert rc == 0
    assert "Settings checked: usable" in (case / "log.checkSettings").read_text()
    assert json.loads((case / "foamgran.json").read_text())["parameters"]["petsc"] == [
        ["ksp_type", "bcgs"], ["ksp_converged_reason", ""]]
    assert cli("run", case, "--quiet", capsys=capsys)[0] == 0
    log = (case / "log.granularSimpleFoam").read_text()
    assert "PETSc options -ksp_type bcgs -ksp_converged_reason" in log
    # ksp_converged_reason prints BCGS's verdict once per linear solve
    n = len(re.findall(r"Linear solve converged", log))
    steps = int(json.loads((case / "run.json").read_text())["iterations"])
    assert n >= steps > 0


def test_unknown_algorithm_is_one_line_error(build, tmp_path):
    from foamgran.channel.setup import setup_channel
    from foamgran.channel.spec import channel_spec_from_args
    from foamgran.errors import UserError
    from foamgran.runner import run_case

    case = tmp_path / "c"
    setup_channel(case, channel_spec_from_args(cells="4x12"))
    f = case / "system" / "fvSolution"
    f.write_text(f.read_text().replace("algorithm       SIMPLE;", "algorithm       Picard;"))
    with pytest.raises(UserError, match=r"algorithm Picard is unknown; give one of 2\(Newton SIMPLE\)"):
        run_case(case, show_progress=False)


# Newton dictionary of a run that converges two continuation steps and then
# fails for good: from d0 = 0.05 the first step's steps grow the step in
# ln d0 by maxGrowth (targetSteps/steps > 10), 0.1 -> 1 -> 10, so the third
# solve jumps from 0.05/e to the case's d0 (1e-5) in one, which 6 Newton
# steps cannot do; the stall test cuts it short, it is retried once without
# it (0.5 * 10 < minStep) and fails at maxIter, and the halved step 5 is
# below minStep 6: DIVERGED, nothing to back off to
DIVERGING_NEWTON = {
    "maxIter": 6, "stallSteps": 2, "stallRatio": 0.5,
    "continuation": {"d0Start": 0.05, "initialStep": 0.1, "minStep": 6, "tolerance": 1e-3, "targetSteps": 100,
                     "maxGrowth": 10, "maxSteps": 1000},
}


def test_diverging_newton_keeps_last_converged_step_and_posts(build, tmp_path, capsys):
    """Issue 37, "bad input": a Newton run whose continuation fails for good
    ends DIVERGED (exit 3, run.json diverged), keeps the last converged
    continuation step as its last time folder (named by the Newton steps so
    far), and `foamgran post` reads that step and says it is not a solution."""
    import json

    from conftest import cli

    from foamgran.foamfiles import update_dictionary
    from foamgran.post.foamdata import read_time
    from foamgran.run_record import written_times

    case = tmp_path / "c"
    assert cli("setup", "channel", case, "--algorithm", "newton", "--cells", CELLS, capsys=capsys)[0] == 0
    update_dictionary(case / "system" / "fvSolution", {"Newton": DIVERGING_NEWTON})
    rc, out, err = cli("run", case, "--quiet", capsys=capsys)
    assert rc == 3, (out, err)
    assert "run failed: diverged" in err

    log = (case / "log.granularSimpleFoam").read_text()
    assert len(re.findall(r"^DIVERGED:", log, re.MULTILINE)) == 1  # (PETSc reasons are DIVERGED_*)
    last = [ln for ln in log.splitlines() if ln.strip()][-1]
    m = re.fullmatch(r"DIVERGED: Newton failed at d0 = (\S+) \((\w+)\) with the step in ln d0 down to (\S+); "
                     r"last converged continuation step d0 = (\S+) kept at time (\d+)", last)
    assert m, last
    failed_d0, kept_d0, kept_time = float(m.group(1)), float(m.group(4)), int(m.group(5))
    assert failed_d0 == pytest.approx(1e-5) and float(m.group(3)) == 5
    # each solve: its d0, then whether it converged and the Newton steps so far
    solves = [(float(d0), ok == "converged", int(steps)) for d0, ok, steps in re.findall(
        r"^Threshold continuation: d0 = (\S+)\n(?:.*\n)*?Newton: (converged|failed) in \d+ steps .*; "
        r"(\d+) Newton steps in all$", log, re.MULTILINE)]
    good = [s for s in solves if s[1]]
    assert [d for d, _, _ in good] == pytest.approx([0.05, 0.05 * np.exp(-1)], rel=1e-9)
    assert [(d, ok) for d, ok, _ in solves[len(good):]] == [(pytest.approx(1e-5), False)] * 2  # and its retry
    assert solves[:len(good)] == good
    assert kept_d0 == pytest.approx(good[-1][0], rel=1e-9) and kept_time == good[-1][2]

    run = json.loads((case / "run.json").read_text())
    assert run["status"] == "diverged" and run["converged"] is False
    assert run["iterations"] == solves[-1][2] > kept_time  # every Newton step, the failed ones too
    assert f"last good time {kept_time} kept" in run["message"]
    # the converged steps are the time folders (purgeWrite 2: the last two),
    # the last one the last converged step
    assert sorted(int(t) for t in written_times(case)) == [s[2] for s in good][-2:]
    data = read_time(case, float(kept_time))
    for f in ("P", "U", "eta"):
        assert np.all(np.isfinite(data.fields[f])), f

    rc, out, err = cli("post", case, capsys=capsys)
    assert rc == 0, err
    assert f"DIVERGED at iteration {run['iterations']}, fields of the last good time {kept_time}" in out
    assert "NOT a converged solution" in out
    s = json.loads((case / "post" / "summary.json").read_text())
    assert s["status"] == "diverged" and s["converged"] is False
    assert s["time"] == kept_time and s["iterations"] == run["iterations"]
    assert s["message"].startswith(f"DIVERGED at iteration {run['iterations']}, fields of the last good time "
                                   f"{kept_time}: not a converged solution")
    # the last converged step's fields: P positive down to the bottom and
    # below the hydrostatic head there (the walls carry part of the weight)
    bottom = p_at(s, s["centerline"]["depth_m"][-1])
    assert 0 < bottom < s["derived"]["hydrostatic_bottom_Pa"]
    assert min(s["centerline"]["P_Pa"]) > 0
    assert s["derived"]["outflow_bulk_velocity_m_s"] == pytest.approx(1e-3, rel=1e-3)
