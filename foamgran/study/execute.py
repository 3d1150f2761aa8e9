"""Run a list of cases concurrently, each a normal case folder; reuse finished ones.

Each case is set up, run and post-processed by the CLI in a subprocess
(`python -m foamgran ...`), so a study is exactly what a user would type and
a crash of one case cannot take down the others. A case whose folder holds a
post/summary.json written for the same parameters (study.key) is reused, so an
interrupted study resumes where it stopped.
"""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .plan import StudyCase

KEY_FILE = "study.key"


@dataclass
class CaseOutcome:
    case: StudyCase
    folder: Path
    status: str  # converged | not_converged | diverged | failed | setup_failed | reused
    summary: dict | None
    message: str


# the `foamgran` subprocesses running now, so that a stopped study stops them
_children: set[subprocess.Popen] = set()
_children_lock = threading.Lock()
_stopping = threading.Event()


class StudyStopped(Exception):
    """The study was stopped: no case may start."""


def _cli(args: list[str], log) -> subprocess.CompletedProcess:
    with _children_lock:
        if _stopping.is_set():
            raise StudyStopped
        # its own session: a Ctrl-C at the terminal reaches the study alone,
        # which stops the cases one by one (_stop_children)
        proc = subprocess.Popen([sys.executable, "-m", "foamgran", *args], stdout=log, stderr=subprocess.STDOUT,
                                text=True, start_new_session=True)
        _children.add(proc)
    try:
        proc.wait()
    finally:
        with _children_lock:
            _children.discard(proc)
    return subprocess.CompletedProcess(proc.args, proc.returncode)


def _stop_children() -> None:
    """SIGTERM every running case: its `foamgran run` stops the solver and
    keeps the log and last written time (as on Ctrl-C), then wait for them."""
    with _children_lock:
        _stopping.set()
        procs = list(_children)
    for p in procs:
        p.terminate()
    for p in procs:
        try:
            p.wait(timeout=30)
        except subprocess.TimeoutExpired:
            p.kill()


def solver_digest() -> str:
    """Digest of the solver sources the cases will run with ("" without a toolchain)."""
    from .. import toolchain

    try:
        return toolchain.solver_digest(toolchain.find_toolchain(fetch=False).version)
    except Exception:  # no toolchain: setup will say so, case by case
        return ""


def finished(folder: Path, key: str) -> dict | None:
    s = folder / "post" / "summary.json"
    k = folder / KEY_FILE
    if s.is_file() and k.is_file() and k.read_text().strip() == key:
        try:
            return json.loads(s.read_text())
        except json.JSONDecodeError:  # cut short while written: run it again
            return None
    return None


def run_one(case: StudyCase, root: Path, solver: str = "") -> CaseOutcome:
    folder = root / case.name
    key = case.key(solver)
    done = finished(folder, key)
    if done is not None:
        return CaseOutcome(case, folder, done["status"], done, "reused: same parameters and solver")
    root.mkdir(parents=True, exist_ok=True)
    logf = root / f"{case.name}.study.log"
    with open(logf, "w") as log:
        r = _cli([*case.setup_args()[:2], str(folder), *case.setup_args()[2:], "--force"], log)
        if r.returncode != 0:
            return CaseOutcome(case, folder, "setup_failed", None, f"setup failed, see {logf}")
        (folder / KEY_FILE).write_text(key + "\n")
        r = _cli(["run", str(folder), "--quiet"], log)
        if r.returncode not in (0, 1, 3):  # 3: diverged/failed, still summarised by post
            return CaseOutcome(case, folder, "failed", None, f"run exit {r.returncode}, see {logf}")
        r = _cli(["post", str(folder)], log)
        if r.returncode != 0:
            return CaseOutcome(case, folder, "failed", None, f"post failed, see {logf}")
    s = json.loads((folder / "post" / "summary.json").read_text())
    return CaseOutcome(case, folder, s["status"], s, s["status"])


def run_cases(cases: list[StudyCase], root: Path, jobs: int = 1, stream=sys.stderr) -> list[CaseOutcome]:
    """Run up to `jobs` cases at once with a progress display; results in input order."""
    solver = solver_digest()
    running: set[str] = set()
    done: list[str] = []
    lock = threading.Lock()
    t0 = time.monotonic()

    def show() -> None:
        with lock:
            line = (f"[study] {len(done)}/{len(cases)} done, {time.monotonic() - t0:.0f} s; "
                    f"running: {', '.join(sorted(running)) or '-'}")
        if stream.isatty():
            stream.write("\r" + line[:160].ljust(160))
        else:
            stream.write(line + "\n")
        stream.flush()

    def job(c: StudyCase) -> CaseOutcome:
        with lock:
            running.add(c.name)
        show()
        out = run_one(c, root, solver)
        with lock:
            running.discard(c.name)
            done.append(c.name)
        show()
        return out

    _stopping.clear()
    pool = ThreadPoolExecutor(max_workers=max(1, jobs))
    try:
        results = list(pool.map(job, cases))
    except KeyboardInterrupt:
        pool.shutdown(wait=False, cancel_futures=True)
        _stop_children()
        raise
    finally:
        pool.shutdown(wait=True)
    if stream.isatty():
        stream.write("\n")
    return results
