"""Where a measurement came from: date, commit and machine load.

Every script in benchmarks/ and validation/ starts its text output with
`header_line(provenance())` and puts `provenance()` under the key
"provenance" of its JSON, so a number can be traced to the code that made it
and to how busy the machine was. No host name or user name is recorded.
"""

from __future__ import annotations

import datetime
import os
import subprocess
from pathlib import Path
from typing import TypedDict

REPO = Path(__file__).resolve().parents[1]
# Files the scripts themselves write: changing them does not change the code
# that measures, so they do not make the tree "dirty".
OUTPUT_DIRS = ("benchmarks", "validation")


def _git(root: Path, *args: str) -> str | None:
    try:
        out = subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, timeout=30, check=False)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return out.stdout if out.returncode == 0 else None


def is_output(path: str) -> bool:
    """True for a file a benchmark or validation script writes (anything but
    a .py under benchmarks/ or validation/)."""
    p = Path(path)
    return len(p.parts) > 1 and p.parts[0] in OUTPUT_DIRS and p.suffix != ".py"


def commit(root: Path = REPO) -> str:
    """`git rev-parse --short HEAD` of the checkout at `root`, with "+dirty"
    when a tracked file other than a script's output differs from it;
    "unknown" when `root` is not the top of a git checkout (an installed
    package) or git is missing."""
    top = _git(root, "rev-parse", "--show-toplevel")
    if top is None or Path(top.strip()).resolve() != root.resolve():
        return "unknown"
    head = _git(root, "rev-parse", "--short", "HEAD")
    status = _git(root, "status", "--porcelain", "--untracked-files=no")
    if head is None or status is None:
        return "unknown"
    changed = [line[3:].split(" -> ")[-1] for line in status.splitlines() if line.strip()]
    dirty = any(not is_output(p) for p in changed)
    return head.strip() + ("+dirty" if dirty else "")


def cores() -> int:
    """Cores this process may run on (what `nproc` prints)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


class Provenance(TypedDict):
    date: str  # ISO 8601, UTC, to the second
    commit: str  # see `commit`
    load_average: list[float]  # 1, 5 and 15 minutes
    nproc: int  # see `cores`


def provenance(root: Path = REPO) -> Provenance:
    """Date, commit, load and cores now, JSON-ready."""
    now = datetime.datetime.now(datetime.UTC).replace(microsecond=0)
    return {"date": now.isoformat(), "commit": commit(root),
            "load_average": [round(v, 2) for v in os.getloadavg()], "nproc": cores()}


def load_text(load: list[float], nproc: int) -> str:
    """'load average 1.2 / 1.0 / 0.9 on 2 cores'."""
    one, five, fifteen = load
    return f"load average {one:.1f} / {five:.1f} / {fifteen:.1f} on {nproc} cores"


def load_now() -> str:
    """`load_text` of the load now (a speed table's title: the load at its end)."""
    return load_text(list(os.getloadavg()), cores())


def header_line(prov: Provenance) -> str:
    """The first line of a script's text output, e.g.
    '# 2026-12-23T22:40:00+00:00, commit ee3a019, load average 1.2 / 1.0 / 0.9 on 2 cores'."""
    return f"# {prov['date']}, commit {prov['commit']}, {load_text(prov['load_average'], prov['nproc'])}"
