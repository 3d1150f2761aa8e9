"""What a run leaves in its case: run.json (RunResult), the log, the written times.

Shared by every solver's runner (the OpenFOAM solvers' in runner.py and the
in-process ones it dispatches to), so none of them imports another's internals.
"""

from __future__ import annotations

import json
import re
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TextIO

from .errors import UserError

RUN_META = "run.json"
_TIME_FOLDER = re.compile(r"\d+(\.\d+)?")


@dataclass
class RunResult:
    status: str  # converged | not_converged | diverged | failed | interrupted
    converged: bool
    iterations: int
    wall_time_s: float
    solver: str
    np: int
    log: str
    message: str
    # d0 continuation (Mohr-Coulomb): [d0 1/s, iteration it started after];
    # this and drift hold the case's history when a run goes on from another
    stages: list[list[float]] = field(default_factory=list)
    # [iteration, window, max|P - P(window iterations before)|/max|P|]
    # (granularTwoPhaseFoam): a converged run can still drift slowly
    drift: list[list[float]] = field(default_factory=list)
    # iteration this run went on from (0: from the start; run.json of a
    # second run on the same case)
    restart_from: int = 0

    def to_dict(self) -> dict:
        return asdict(self)


class Progress:
    """One status line, redrawn in place on a terminal, every few seconds otherwise."""

    def __init__(self, label: str, cap: int, start: int = 0, stream: TextIO = sys.stderr) -> None:
        self.label, self.cap, self.start, self.stream = label, cap, start, stream
        self.tty = stream.isatty()
        self.t0 = time.monotonic()
        self.last = 0.0

    def update(self, it: int, conv: str, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self.last < (0.5 if self.tty else 10.0):
            return
        self.last = now
        el = now - self.t0
        per = 1e3 * el / (it - self.start) if it > self.start else 0.0
        line = f"[{self.label}] iteration {it}/{self.cap}  {conv}  {per:.1f} ms/iter  {el:.1f} s"
        if self.tty:
            self.stream.write("\r" + line[:150].ljust(150))
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def done(self) -> None:
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()


def written_times(folder: Path) -> list[str]:
    """The time folders a run wrote in `folder` (not the initial 0)."""
    if not folder.is_dir():
        return []
    return [p.name for p in folder.iterdir() if p.is_dir() and _TIME_FOLDER.fullmatch(p.name) and p.name != "0"]


def latest_time(case: Path) -> str:
    """The newest written time's name, or a phrase saying there is none."""
    times = written_times(case)
    return max(times, key=float) if times else "0 (no iteration was written)"


def keep_previous(logf: Path) -> None:
    """Move an earlier run's log aside (log.<solver>.1, .2, ...)."""
    if logf.is_file():
        n = 1
        while logf.with_name(f"{logf.name}.{n}").exists():
            n += 1
        logf.rename(logf.with_name(f"{logf.name}.{n}"))


def write_run(case: Path, res: RunResult) -> None:
    (case / RUN_META).write_text(json.dumps(res.to_dict(), indent=2) + "\n")


def read_run(case: Path) -> dict:
    f = case / RUN_META
    if not f.is_file():
        raise UserError(f"CASE: {case} has not been run ({RUN_META} missing); run `foamgran run {case}` first")
    return json.loads(f.read_text())
