"""`foamgran run`: run a case's solver with live progress and honest status.

The solver prints `Time = N` per iteration, `Convergence: ...` lines, and
ends with one of the markers CONVERGED / NOT CONVERGED / DIVERGED. The log
is kept in the case (log.<solver>) whatever happens, and so is the last
written time directory; run.json records the outcome.
"""

from __future__ import annotations

import importlib
import json
import os
import re
import shutil
import signal
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from . import toolchain
from .casefiles import read_meta, run_utility
from .errors import UserError
from .foamfiles import read_entry, write_dictionary
from .run_record import RUN_META, Progress, RunResult, keep_previous, latest_time, write_run, written_times
from .signals import signals_deferred, signals_held, unblock_stop_signals

# Solvers that run in this process, not as an OpenFOAM binary: name ->
# "module:function", imported only when a case needs it (so the runner imports
# none of them); the function takes (case, foamgran.json meta, show_progress),
# writes run.json (run_record.write_run) and returns its RunResult
IN_PROCESS_SOLVERS = {"coupled": "foamgran.coupled.case_run:run_coupled"}
_TIME = re.compile(r"^Time = (\S+)")
_CONV = re.compile(r"^Convergence: (.*)")
_CONVERGED = re.compile(r"^CONVERGED in (\d+) iterations")
_DIVERGED = re.compile(r"^DIVERGED: (.*)")
_STOPPED = re.compile(r"^STOPPED at iteration (\d+)")
_FATAL = re.compile(r"FOAM FATAL")
_STAGE = re.compile(r"^Threshold continuation: d0 = (\S+)")
_DRIFT = re.compile(r"^Drift over (\d+) iterations: P (\S+)")
# controlDict's abort function object that `foamgran run` stops the solver
# with (by creating its file), templates/*/system/controlDict
STOP_FUNCTION = "foamgranStop"


def _max_iterations(case: Path) -> int:
    """The iteration cap: controlDict's endTime (one time step is one iteration)."""
    end = read_entry(case / "system" / "controlDict", "endTime", default=0)
    return int(end) if isinstance(end, int | float) else 0


@dataclass
class Seen:
    """What the solver's log has shown so far; the stop path reads it too."""
    it: int  # last iteration (the restart iteration before the first)
    conv: str = ""
    marker: str = ""
    detail: str = ""
    stage: str = ""
    stages: list[list[float]] = field(default_factory=list)
    drift: list[list[float]] = field(default_factory=list)
    offset: int = 0  # where in the log to go on reading


def _watch(proc: subprocess.Popen, logf: Path, progress: Progress | None, seen: Seen) -> None:
    """Follow the log from seen.offset until the solver has ended, updating `seen`."""
    with open(logf, errors="replace") as fh:
        fh.seek(seen.offset)
        while True:
            line = fh.readline()
            if not line:
                if proc.poll() is not None:
                    rest = fh.read()
                    if not rest:
                        break
                    lines = rest.splitlines()
                else:
                    time.sleep(0.05)
                    continue
            else:
                lines = [line]
            seen.offset = fh.tell()
            for ln in lines:
                if m := _TIME.match(ln):
                    try:
                        seen.it = int(float(m.group(1)))
                    except ValueError:
                        pass
                elif m := _STAGE.match(ln):
                    seen.stage = f"d0 {m.group(1)}  "  # the continuation stage
                    seen.stages.append([float(m.group(1)), seen.it])
                elif m := _DRIFT.match(ln):
                    seen.drift.append([seen.it, int(m.group(1)), float(m.group(2))])
                elif m := _CONV.match(ln):
                    seen.conv = seen.stage + m.group(1).split(" (")[0]
                    if progress:
                        progress.update(seen.it, seen.conv)
                elif m := _CONVERGED.match(ln):
                    seen.marker, seen.it = "converged", int(m.group(1))
                elif m := _STOPPED.match(ln):
                    seen.marker, seen.it = "stopped", int(m.group(1))
                elif m := _DIVERGED.match(ln):
                    seen.marker, seen.detail = "diverged", m.group(1).strip()
                elif ln.startswith("NOT CONVERGED"):
                    seen.marker, seen.detail = "not_converged", ln.strip()
                elif _FATAL.search(ln) and not seen.marker:
                    seen.marker = "failed"
                elif seen.marker == "failed" and not seen.detail and ln.strip():
                    seen.detail = ln.strip()
    if progress:
        progress.update(seen.it, seen.conv, force=True)
        progress.done()


def _stop_file(case: Path) -> Path | None:
    """The file whose creation stops the solver (controlDict's abort function
    object foamgranStop, templates/*/system/controlDict), or None for a case
    set up without it."""
    entry = read_entry(case / "system" / "controlDict", "functions", STOP_FUNCTION, default=None)
    if not hasattr(entry, "get") or entry.get("type") != "abort":
        return None
    return case / str(entry.get("file", STOP_FUNCTION)).strip('"')


def _stop(proc: subprocess.Popen | None, stop_file: Path | None = None) -> None:
    """End the solver: first ask it to write its iterate at the end of the
    next iteration and end (stop_file: the abort function object; without
    one SIGUSR2, controlDict's stopAtWriteNowSignal), then SIGTERM, then
    SIGKILL. SIGUSR2 is not safe with mpirun: it reaches the ranks one by
    one, and OpenFOAM v1912's handler (sigStopAtWriteNow.C -> Time::stopAt)
    sets endTime to GREAT whenever it runs, so a rank that takes it after
    the reduce in Time::operator++ that decides the stop, or between its own
    share of that reduce and its check of endTime, stops an iteration later
    than the others and then waits in a reduce for ranks that have ended:
    the run hangs until SIGTERM. The abort function object decides on the
    master and scatters the decision, so every rank acts on it together."""
    if proc is None or proc.poll() is not None:
        return
    for sig, grace in ((signal.SIGUSR2, 60), (signal.SIGTERM, 10)):
        if sig == signal.SIGUSR2 and stop_file is not None:
            stop_file.write_text("writeNow\n")
        else:
            proc.send_signal(sig)
        try:
            proc.wait(timeout=grace)
            return
        except subprocess.TimeoutExpired:
            pass
    proc.kill()
    proc.wait()


def in_process_solver(name: str) -> Callable[[Path, dict, bool], RunResult]:
    """The run function of an in-process solver (IN_PROCESS_SOLVERS)."""
    module, function = IN_PROCESS_SOLVERS[name].split(":")
    return getattr(importlib.import_module(module), function)


def run_case(case: Path, np: int = 1, show_progress: bool = True) -> RunResult:
    """Run the case's solver (serial or MPI) and record run.json."""
    case = case.resolve()
    if not case.is_dir():
        raise UserError(f"CASE: {case} does not exist; create it with `foamgran setup`")
    meta = read_meta(case)
    if np < 1:
        raise UserError(f"--np: {np} must be >= 1; give the number of MPI ranks")
    if meta["solver"] in IN_PROCESS_SOLVERS:
        if np > 1:
            raise UserError(f"--np: the {meta['solver']} solver runs in one process; drop --np, or set the case up "
                            "with --solver granularTwoPhaseFoam to run it with MPI")
        return in_process_solver(meta["solver"])(case, meta, show_progress)
    toolchain.require_runtime()
    build = toolchain.require_build()
    env = toolchain.run_env(build)
    solver = meta["solver"]
    if not build.solver(solver).is_file():
        raise UserError(f"solver {solver} is missing from {build.appbin}; run `foamgran build`")
    cmd = [str(build.solver(solver))]
    if np > 1:
        if shutil.which("mpirun") is None:
            raise UserError("--np: mpirun not found; apt-get install openmpi-bin, or run with --np 1")
        cmd = ["mpirun", *(["--allow-run-as-root"] if os.geteuid() == 0 else []), "--oversubscribe", "-np", str(np),
               *cmd, "-parallel"]
        _reconstruct_newer(case, env)
    logf = case / f"log.{solver}"
    # startFrom latestTime: a second run goes on from the last written time
    # (and the continuation stage it had reached)
    start = max((int(float(t)) for t in written_times(case)), default=0)
    progress = Progress(f"{case.name} {solver}", _max_iterations(case), start) if show_progress else None
    t0 = time.monotonic()
    proc: subprocess.Popen | None = None
    seen = Seen(start)
    step = "decomposePar" if np > 1 else solver  # what a stop interrupts
    stop_file = _stop_file(case)
    if stop_file is not None:
        # left by a run that was killed before its solver saw it: it would
        # stop this one at its first iteration
        stop_file.unlink(missing_ok=True)
    try:
        if np > 1:
            _write_decompose_dict(case, np)
            # -copyUniform: each processor its own <time>/uniform (the
            # continuation state), not a link through which all ranks would
            # write the case's at once
            run_utility(["decomposePar", "-force", "-copyUniform"], case, env, "log.decomposePar")
            step = solver
        keep_previous(logf)
        with open(logf, "w") as out, signals_deferred():
            # its own session: only this runner stops it, and always does (a
            # stop while it starts is delivered once proc is known)
            proc = subprocess.Popen(cmd, cwd=case, env=env, stdout=out, stderr=subprocess.STDOUT,
                                    start_new_session=True, preexec_fn=unblock_stop_signals)
        _watch(proc, logf, progress, seen)
        rc = proc.wait()
        wall = time.monotonic() - t0
        step = "reconstructPar"
        unreconstructed = _reconstruct(case, env) if np > 1 else ""
    except KeyboardInterrupt:
        with signals_held():  # a second Ctrl-C or SIGTERM must not cut this short
            _stop(proc, stop_file)
            if stop_file is not None:  # (the solver removes it when it saw it)
                stop_file.unlink(missing_ok=True)
            if progress:
                progress.done()
            _record_interrupted(case, env, np, step, seen, solver, logf.name, time.monotonic() - t0, start, proc)
        raise
    except BaseException:
        _stop(proc, stop_file)  # never leave a solver running
        raise
    it, marker, detail = seen.it, seen.marker, seen.detail
    if rc == 2 and marker == "failed":
        # the solvers exit 2 on bad input in the case's dictionaries (e.g. an
        # unknown algorithm or PETSc option): the user's to fix, one line
        raise UserError(f"{case.name}: {detail or 'bad input in the case'} (solver log {logf.name})")
    since = f", from iteration {start}" if start else ""
    if unreconstructed and marker in ("converged", "not_converged", "stopped"):
        # the solver's answer is only in processor*/: post cannot read it
        status, msg = "failed", f"solver ended {marker.replace('_', ' ')} after {it} iterations{unreconstructed}"
    elif marker == "converged" and rc == 0:
        status, msg = "converged", f"converged in {it} iterations ({wall:.1f} s{since})"
    elif marker == "not_converged":
        status, msg = "not_converged", f"not converged after {it} iterations{since}; last iteration written"
    elif marker == "stopped":
        status, msg = "interrupted", f"stopped on request at iteration {it}; last iterate written"
    elif marker == "diverged" or rc == 3:
        status, msg = "diverged", (f"diverged ({detail}); log {logf.name} and last good time "
                                   f"{latest_time(case)} kept{unreconstructed}")
    else:
        status, msg = "failed", (f"solver failed (exit {rc}: {detail or 'see log'}); log {logf.name} "
                                 f"kept{unreconstructed}")
    if status == "converged" and seen.drift:
        msg += f"; P moved {seen.drift[-1][2]:.1e} of max P over the last {seen.drift[-1][1]} iterations"
    stages, drift = with_history(case, start, seen)
    res = RunResult(status, status == "converged", it, wall, solver, np, logf.name, msg, stages, drift, start)
    write_run(case, res)
    return res


def with_history(case: Path, start: int, seen: Seen) -> tuple[list[list[float]], list[list[float]]]:
    """Stages and drift reports of the case so far: a run that goes on from
    iteration `start` adds its own to the earlier run.json's before `start`.
    (The resumed stage is the earlier run's last one, not a new stage.)"""
    if start <= 0:
        return seen.stages, seen.drift
    try:
        prev = json.loads((case / RUN_META).read_text())
        stages = [[float(s[0]), int(s[1])] for s in prev.get("stages", []) if s[1] < start]
        drift = [[int(d[0]), int(d[1]), float(d[2])] for d in prev.get("drift", []) if d[0] <= start]
    except (OSError, ValueError, TypeError, IndexError):
        return seen.stages, seen.drift  # no readable history: this run's own
    own = seen.stages
    if stages and own and own[0][0] == stages[-1][0]:
        own = own[1:]
    return stages + own, drift + seen.drift


def _record_interrupted(case: Path, env: dict[str, str], np: int, step: str, seen: Seen, solver: str,
                        log: str, wall: float, start: int, proc: subprocess.Popen | None) -> None:
    """run.json of a stopped run; a parallel run's last written time is then
    brought into the case (run.json first: a batch system may not wait)."""
    def message(note: str = "") -> str:
        if step == "decomposePar":
            return "interrupted in decomposePar, before the solver started"
        ended = f" after the solver ended {seen.marker.replace('_', ' ')}" if step == "reconstructPar" else ""
        return (f"interrupted at iteration {seen.it}{ended}; log {log} and last written time "
                f"{latest_time(case)} kept{note}")

    if proc is not None and step == solver:
        _watch(proc, case / log, None, seen)  # the rest of the log
    stages, drift = with_history(case, start, seen)
    res = RunResult("interrupted", False, seen.it, wall, solver, np, log, message(), stages, drift, start)
    write_run(case, res)
    if np > 1 and step == solver:  # (not again after a stop in reconstructPar)
        res.message = message(_reconstruct(case, env))
        write_run(case, res)


def _reconstruct(case: Path, env: dict[str, str]) -> str:
    """Bring a parallel run's written times that the case lacks (the last
    one, and the continuation stages the solver keeps) into the case; ""
    when done (or nothing was written), else a note for the run's message."""
    if not written_times(case / "processor0"):
        return ""
    try:
        run_utility(["reconstructPar", "-newTimes"], case, env, "log.reconstructPar")
    except UserError as e:
        return f"; reconstructPar failed, the results are in processor*/ ({e})"
    return ""


def _reconstruct_newer(case: Path, env: dict[str, str]) -> None:
    """Before decomposing again: a newer time in processor*/ (a reconstruct
    that failed or was stopped) is brought into the case first, so that
    decomposePar -force does not delete the newest results."""
    newest = max(map(float, written_times(case / "processor0")), default=0.0)
    if newest <= max(map(float, written_times(case)), default=0.0):
        return
    note = _reconstruct(case, env)
    if note:
        raise UserError(f"CASE: processor*/ hold a newer time ({newest:g}) than {case.name}/{note}; reconstruct "
                        f"it by hand, or remove processor*/ to go on from the case's own last time")


def _write_decompose_dict(case: Path, np: int) -> None:
    # Debian's v1912 ships only a dummy scotch; both our geometries are tall
    # (y up), so slabs along y keep the subdomain interfaces short.
    write_dictionary(case / "system" / "decomposeParDict",
                     {"numberOfSubdomains": np, "method": "simple", "coeffs": {"n": [1, np, 1], "delta": 0.001}})
