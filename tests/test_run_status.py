"""The run reports its outcome honestly and keeps its logs and last good time."""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest
from conftest import cli

pytestmark = pytest.mark.solver


def _edit(path, pattern, repl):
    text = path.read_text()
    new, n = re.subn(pattern, repl, text, flags=re.M)
    assert n == 1, pattern
    path.write_text(new)


def test_iteration_cap_is_not_converged(build, tmp_path, capsys):
    case = tmp_path / "c"
    assert cli("setup", "channel", case, "--cells", "8x24", capsys=capsys)[0] == 0
    _edit(case / "system" / "controlDict", r"^endTime\s+\d+;", "endTime         40;")
    rc, out, _ = cli("run", case, "--quiet", capsys=capsys)
    assert rc == 1 and "not converged" in out
    run = json.loads((case / "run.json").read_text())
    assert run["status"] == "not_converged" and run["converged"] is False
    rc, _, _ = cli("post", case, capsys=capsys)
    assert rc == 0
    s = json.loads((case / "post" / "summary.json").read_text())
    assert s["converged"] is False and s["iterations"] == 40


def test_divergence_stops_and_keeps_last_good_time(build, tmp_path, capsys):
    case = tmp_path / "c"
    assert cli("setup", "channel", case, "--cells", "8x24", capsys=capsys)[0] == 0
    # An aggressive pressure relaxation with no velocity relaxation blows up
    # this stiff problem; write every iteration so a good time exists.
    _edit(case / "system" / "fvSolution", r"^(\s*)P_rgh(\s+)[0-9.]+;", r"\1P_rgh\g<2>1.9;")
    _edit(case / "system" / "controlDict", r"^writeInterval\s+\d+;", "writeInterval   1;")
    rc, _, err = cli("run", case, "--quiet", capsys=capsys)
    assert rc == 3, err
    assert "diverged" in err
    run = json.loads((case / "run.json").read_text())
    assert run["status"] == "diverged" and run["converged"] is False
    assert (case / "log.granularSimpleFoam").read_text().count("DIVERGED") == 1
    times = [p for p in case.iterdir() if p.name.isdigit() and p.name != "0"]
    assert times, "the last good time directory is kept"
    assert (case / "0" / "U").is_file()


def test_parallel_matches_serial(channel_runs, tmp_path, capsys):
    import numpy as np

    from foamgran.post.foamdata import read_latest

    res = {1: read_latest(Path(channel_runs(cells="16x48")["case_dir"]))}
    case = tmp_path / "np2"
    assert cli("setup", "channel", case, "--cells", "16x48", capsys=capsys)[0] == 0
    rc, out, err = cli("run", case, "--np", "2", "--quiet", capsys=capsys)
    assert rc == 0, (out, err)
    res[2] = read_latest(case)
    assert (tmp_path / "np2" / "processor1").is_dir()
    for f in ("P",):
        a, b = res[1].fields[f], res[2].fields[f]
        assert np.max(np.abs(a - b)) / np.max(np.abs(a)) < 1e-3
    ua, ub = res[1].fields["U"], res[2].fields["U"]
    assert np.max(np.abs(ua - ub)) < 1e-3 * 1e-3


def _solvers_in(folder: Path) -> list[int]:
    """PIDs of processes whose working directory is `folder`."""
    pids = []
    for p in Path("/proc").iterdir():
        try:
            if p.name.isdigit() and Path(os.readlink(p / "cwd")) == folder:
                pids.append(int(p.name))
        except OSError:  # gone, or not ours to read
            pass
    return pids


def _written_times(folder: Path) -> list[int]:
    from foamgran.run_record import written_times as written

    return [int(float(t)) for t in written(folder)]


@pytest.mark.parametrize("signame,np_,algorithm", [("SIGINT", 1, "simple"), ("SIGTERM", 1, "simple"),
                                                    ("SIGTERM", 2, "simple"), ("SIGINT", 1, "newton"),
                                                    ("SIGTERM", 2, "newton")])
def test_interrupted_run_keeps_log_and_last_written_time(build, tmp_path, capsys, signame, np_, algorithm):
    import signal
    import subprocess
    import sys
    import time

    case = tmp_path / "c"
    assert cli("setup", "channel", case, "--cells", "48x144", "--algorithm", algorithm, capsys=capsys)[0] == 0
    _edit(case / "system" / "controlDict", r"^writeInterval\s+\d+;", "writeInterval   20;")
    # A user's Ctrl-C reaches a process whose SIGINT is at its default; a
    # suite started in the background (`cmd &` without job control) passes
    # SIGINT down as ignored, and Python then installs no KeyboardInterrupt
    # handler. Restore the default in the child so the test sees what a user does.
    proc = subprocess.Popen([sys.executable, "-m", "foamgran", "run", str(case), "--quiet", "--np", str(np_)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    log = case / "log.granularSimpleFoam"
    # a parallel run writes its times in processor*/ first
    written = case / "processor0" if np_ > 1 else case
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not _written_times(written):
        time.sleep(0.2)
    # Ctrl-C, or `kill` / a batch system's stop: both stop the solver too
    proc.send_signal(getattr(signal, signame))
    out, err = proc.communicate(timeout=60)
    assert _solvers_in(case.resolve()) == []
    assert proc.returncode == 130, (out, err)
    assert "interrupted" in err and "Traceback" not in err
    run = json.loads((case / "run.json").read_text())
    assert run["status"] == "interrupted" and run["converged"] is False
    assert log.is_file() and "Time = " in log.read_text()
    # stopped through CASE/foamgran.stop (controlDict's abort function
    # object, which every rank acts on at the same iteration: SIGUSR2 through
    # mpirun could leave one rank iterating alone, waiting for the others until
    # the runner's SIGTERM 60 s later), it wrote the
    # iterate it got to, whole, and (parallel) that time is reconstructed
    # into the case, where post reads it and a second run goes on from it
    assert f"STOPPED at iteration {run['iterations']}" in log.read_text()
    # (Newton looks for the stop after every Newton step; SIMPLE has written
    # its first time, 20, before the signal)
    first = 20 if algorithm == "simple" else 0
    assert max(_written_times(case)) == max(_written_times(written)) == run["iterations"] > first
    if algorithm == "newton":
        # the continuation steps converged before the stop are kept below it
        assert len(_written_times(case)) >= 2
    if algorithm == "newton" and np_ == 1:
        # a second run goes on from the stopped iterate (a new continuation
        # from it) to the answer: P at 9 m within 0.5 % of the slab law
        import numpy as np

        from foamgran.post.janssen import janssen_pressure

        stopped_at = run["iterations"]
        assert cli("run", case, "--quiet", capsys=capsys)[0] == 0
        assert cli("post", case, capsys=capsys)[0] == 0
        s = json.loads((case / "post" / "summary.json").read_text())
        assert s["converged"] is True and s["iterations"] > stopped_at
        cl = s["centerline"]
        p9 = float(np.interp(9.0, cl["depth_m"], cl["P_Pa"]))
        assert p9 == pytest.approx(float(janssen_pressure(np.array([9.0]), 2.0, 30.0, 1132.4)[0]), rel=5e-3)


def test_a_stop_file_left_behind_does_not_stop_the_next_run(build, tmp_path, capsys):
    # `foamgran run` stops the solver by creating CASE/foamgran.stop (the
    # abort function object of controlDict); one left by a run that was
    # killed before its solver saw it must not stop the next run at once
    case = tmp_path / "c"
    assert cli("setup", "channel", case, "--cells", "8x24", capsys=capsys)[0] == 0
    _edit(case / "system" / "controlDict", r"^endTime\s+\d+;", "endTime         40;")
    (case / "foamgran.stop").write_text("writeNow\n")
    rc, out, _ = cli("run", case, "--quiet", capsys=capsys)
    assert rc == 1 and "not converged after 40 iterations" in out
    assert "USER REQUESTED ABORT" not in (case / "log.granularSimpleFoam").read_text()
    assert not (case / "foamgran.stop").exists() and _written_times(case) == [40]


def test_stopped_sweep_stops_its_cases_and_starts_no_more(build, tmp_path):
    # SIGTERM to `foamgran sweep` (or `study`): the running case's run stops
    # its solver and keeps its log (run.json "interrupted"), the queued cases
    # never start, and the exit code says "interrupted"
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "sw"
    proc = subprocess.Popen([sys.executable, "-m", "foamgran", "sweep", "channel", str(out), "--vary", "phi=10,20,30",
                             "--set", "cells=96x288", "--jobs", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = out / "cases" / "channel_phi10"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not (first / "log.granularSimpleFoam").is_file():
        time.sleep(0.2)
    assert (first / "log.granularSimpleFoam").is_file()
    time.sleep(2)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=90)
    assert proc.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    assert _solvers_in(first.resolve()) == []
    assert json.loads((first / "run.json").read_text())["status"] == "interrupted"
    assert "Time = " in (first / "log.granularSimpleFoam").read_text()
    assert not (out / "cases" / "channel_phi20").exists() and not (out / "cases" / "channel_phi30").exists()


def test_parallel_run_stopped_in_decompose_or_failing_reconstruct_records_run_json(
        build, tmp_path, capsys, monkeypatch):
    # A stop while decomposePar runs, and a reconstructPar that fails after
    # the solver ended: either way run.json says what happened
    from foamgran import runner
    from foamgran.errors import UserError

    case = tmp_path / "c"
    assert cli("setup", "channel", case, "--cells", "8x24", capsys=capsys)[0] == 0
    _edit(case / "system" / "controlDict", r"^endTime\s+\d+;", "endTime         40;")
    real = runner.run_utility

    def stop_in_decompose(cmd, *args):
        if cmd[0] == "decomposePar":
            raise KeyboardInterrupt
        return real(cmd, *args)

    monkeypatch.setattr(runner, "run_utility", stop_in_decompose)
    with pytest.raises(KeyboardInterrupt):
        runner.run_case(case, np=2, show_progress=False)
    run = json.loads((case / "run.json").read_text())
    assert run["status"] == "interrupted" and run["iterations"] == 0
    assert "decomposePar" in run["message"]

    def fail_reconstruct(cmd, *args):
        if cmd[0] == "reconstructPar":
            raise UserError("reconstructPar failed: test")
        return real(cmd, *args)

    monkeypatch.setattr(runner, "run_utility", fail_reconstruct)
    res = runner.run_case(case, np=2, show_progress=False)
    run = json.loads((case / "run.json").read_text())
    assert res.status == run["status"] == "failed" and run["iterations"] == 40
    assert "not converged" in run["message"] and "processor*/" in run["message"]
    assert not (case / "40").exists() and (case / "processor0" / "40").is_dir()

    # the next parallel run first brings that newer time into the case
    # (decomposePar -force would delete it) and goes on from it
    monkeypatch.setattr(runner, "run_utility", real)
    res = runner.run_case(case, np=2, show_progress=False)
    assert (case / "40").is_dir() and res.restart_from == 40 and res.iterations == 40


def test_a_run_that_goes_on_keeps_the_earlier_stages_and_drift(tmp_path):
    # run.json of a continued run holds the case's history: the earlier
    # run's stages and drift reports before the restart iteration, then its
    # own; the resumed stage is not counted twice. No readable earlier
    # run.json: the run's own only.
    from foamgran.runner import Seen, with_history

    earlier = {"stages": [[0.1, 0], [0.001, 3733], [1e-05, 9000]],
               "drift": [[1000, 1000, 0.5], [4000, 1000, 0.02], [9500, 1000, 0.01]]}
    (tmp_path / "run.json").write_text(json.dumps(earlier))
    seen = Seen(4000, stages=[[0.001, 4000], [1e-05, 7000]], drift=[[5000, 1000, 0.03]])
    stages, drift = with_history(tmp_path, 4000, seen)
    assert stages == [[0.1, 0], [0.001, 3733], [1e-05, 7000]]
    assert drift == [[1000, 1000, 0.5], [4000, 1000, 0.02], [5000, 1000, 0.03]]
    assert with_history(tmp_path, 0, seen) == (seen.stages, seen.drift)
    (tmp_path / "run.json").write_text("{not json")
    assert with_history(tmp_path, 4000, seen) == (seen.stages, seen.drift)
    (tmp_path / "run.json").unlink()
    assert with_history(tmp_path, 4000, seen) == (seen.stages, seen.drift)
