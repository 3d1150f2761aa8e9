"""`foamgran setup vessel --solver coupled`, run and post: the coupled solver on
a real case folder, stopped and resumed, read by post like an OpenFOAM run."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import assert_continuity, cli
from foamgran.coupled.foam_fields import read_state
from foamgran.post.foamdata import read_latest
from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.slice_balance import slice_profile

pytestmark = pytest.mark.solver

# the coupled solver's converged residual (case_run.TOL 1e-8, rms) allows a
# cell-by-cell continuity error of at most 3e-6 of the solid inflow on 18x41
# (tests/test_coupled_newton.py, _assert_continuity)
COUPLED_CONTINUITY_TOL = 1e-5

PAPER_CASE3_P = 5.3e3  # Pa, the paper's nearly constant mid-radius level (Fig. 8)


def _times(case):
    return sorted(int(p.name) for p in case.iterdir() if p.is_dir() and p.name.isdigit() and p.name != "0")


def _wait_for(cond, timeout: float, poll: float = 0.2) -> None:
    t0 = time.monotonic()
    while not cond():
        assert time.monotonic() - t0 < timeout, "timed out"
        time.sleep(poll)


def test_case3_stopped_resumed_and_posted_on_18x41(build, vessel_runs, tmp_path, capsys):
    case = tmp_path / "c3"
    assert cli("setup", "vessel", case, "--grid", "18x41", "--solver", "coupled", capsys=capsys)[0] == 0
    meta = json.loads((case / "foamgran.json").read_text())
    assert meta["solver"] == "coupled"
    assert meta["parameters"]["regularisation"] == "smooth" and meta["parameters"]["eta_interpolation"] == "harmonic"
    # the coupled solver runs in one process: --np is refused, nothing is run
    rc, _, err = cli("run", case, "--np", "2", capsys=capsys)
    assert rc == 2 and "--np" in err and len(err.strip().splitlines()) == 1
    assert not (case / "run.json").exists()

    # stop it on the branch, once a branch point below the first stage is written
    # (the log says so after the time folder is in place)
    # (SIGINT at its default, as a user's Ctrl-C finds it: a background CI job
    # hands it down ignored, and then nothing would stop the run)
    proc = subprocess.Popen([sys.executable, "-m", "foamgran", "run", str(case), "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        # at once: the whole 18x41 branch now takes ~1.5 s, and a signal 1 s later
        # (as before) found the run already finished, its handler gone (CI: -2)
        _wait_for(lambda: "branch-point state" in (case / "log.coupled").read_text(errors="replace")
                  if (case / "log.coupled").exists() else False, 600, poll=0.02)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, err
    run = json.loads((case / "run.json").read_text())
    assert run["status"] == "interrupted" and run["solver"] == "coupled"
    assert "STOPPED" in (case / "log.coupled").read_text()
    times = _times(case)
    first = run["stages"][1][1]  # the first stage (d0 = 0.1) converged here; its folder stays
    assert run["stages"][0][0] == pytest.approx(0.1) and first in times
    last = read_state(case / str(times[-1]))
    assert last is not None and 1e-5 < last["d0"] < 0.1  # the last converged branch point
    assert not list(case.glob(".*.writing"))

    # a second run goes on from it and reaches the case's d0
    rc, out, _ = cli("run", case, "--quiet", capsys=capsys)
    assert rc == 0, out
    run = json.loads((case / "run.json").read_text())
    assert run["converged"] and run["restart_from"] == times[-1]
    assert (case / "log.coupled.1").is_file()  # the stopped run's log is kept
    end = read_state(case / str(_times(case)[-1]))
    assert end["d0"] == pytest.approx(1e-5) and end["kind"] == "converged"

    assert cli("post", case)[0] == 0
    s = json.loads((case / "post" / "summary.json").read_text())
    assert s["converged"]
    assert_continuity(s, COUPLED_CONTINUITY_TOL)
    # the written P is the EOS of the written r_s (to float32, which pyvista reads:
    # near the loose limit dP/P = 1.7 dr_s / (r_s - 0.356) ~ 1e-5)
    data = read_latest(case)
    cfg = load_vessel_config(None, warn=lambda m: None)
    eos = np.vectorize(cfg.eos.pressure)
    assert np.allclose(data.fields["P"], eos(data.fields["alpha.solid"]), rtol=1e-4, atol=1e-6)
    # the state at d0 = 1e-5 does not depend on where the branch was stopped: the
    # column is the uninterrupted run's of the same case (both converged to the
    # solver's TOL 1e-8; branch ends converged so agree within 1e-4 of max P,
    # tests/test_coupled_newton.py)
    a = s["axial"]
    depth, P = np.array(a["depth_m"]), np.array(a["P_Pa"])
    whole = vessel_runs(grid="18x41", solver="coupled")
    assert whole["converged"] and whole["axial"]["depth_m"] == pytest.approx(a["depth_m"])
    P_whole = np.array(whole["axial"]["P_Pa"])
    assert np.max(np.abs(P - P_whole)) < 1e-4 * P_whole.max()
    col = (depth > 1) & (depth < 11)
    sb = slice_profile(cfg, 45.0, 5000.0)  # fully mobilised wall friction: the least P can be
    assert np.interp(depth[col], sb.depth_m, sb.P_Pa).mean() < P[col].mean() < 0.2 * PAPER_CASE3_P
    # liquorPath transports the written liquid fluxes: each inlet's liquor leaves
    for name, lp in s["liquor_path"].items():
        assert lp["outflow_m3_s"] == pytest.approx(lp["inflow_m3_s"], rel=1e-2), name
    assert [k["d0_1_s"] for k in s["stages"]] == [pytest.approx(0.1)]
    assert "fig08_pressure_mid_radius.png" in s["figures"] and s["vtk"]["cells"] == 680


def test_case2_with_the_coupled_solver_on_18x41(vessel_runs):
    s = vessel_runs(grid="18x41", preset="paper-case2", solver="coupled")
    case = Path(s["case_dir"])
    run = json.loads((case / "run.json").read_text())
    assert run["converged"] and run["iterations"] <= 30 and run["stages"] == [[1e-5, 0]]
    assert_continuity(s, COUPLED_CONTINUITY_TOL)
    # paper: P rises roughly linearly to ~1.8e4 Pa at the bottom; of order 1e4 here
    a = s["axial"]
    depth, P = np.array(a["depth_m"]), np.array(a["P_Pa"])
    assert 5e3 < P[np.argmin(np.abs(depth - 11.0))] < 5e4
    assert P[np.argmin(np.abs(depth - 9.0))] > 2 * P[np.argmin(np.abs(depth - 3.0))]


def test_a_coupled_case_without_its_mesh_gets_one_line(build, tmp_path, capsys):
    case = tmp_path / "c"
    assert cli("setup", "vessel", case, "--grid", "18x41", "--solver", "coupled", capsys=capsys)[0] == 0
    (case / "constant" / "polyMesh" / "owner").unlink()
    rc, _, err = cli("run", case, "--quiet", capsys=capsys)
    assert rc == 2 and "polyMesh" in err and "owner" in err and len(err.strip().splitlines()) == 1
    assert not (case / "run.json").exists() and not (case / "log.coupled").exists()
