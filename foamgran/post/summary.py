"""summary.json: the part every case kind shares (docs/design.md section 4), written whole, and read back."""

from __future__ import annotations

import json
import os
from pathlib import Path

from ..errors import UserError

SUMMARY = Path("post") / "summary.json"


def status_label(status: str, iterations: int, time: float | None) -> str:
    """The result in a few words, for figure titles and `foamgran post`'s
    line: a result that is not a converged solution says what it is instead
    (a diverged run's fields are its last good time, not its last iteration)."""
    if status == "converged":
        return "converged"
    word = status.replace("_", " ").upper()
    if time is None:
        return f"{word} at iteration {iterations}, no iteration written"
    if status == "diverged":
        return f"DIVERGED at iteration {iterations}, fields of the last good time {time:g}"
    return f"{word}, iteration {iterations}" + ("" if round(time) == iterations else f", fields of time {time:g}")


def summary_header(meta: dict, run: dict, time: float | None) -> dict:
    """kind, converged, status, iterations, wall_time_s, parameters, time,
    drift (the solver's last drift report, or None); and message, for a run
    that did not converge: what its fields are and the run's message."""
    drift = (run.get("drift") or [None])[-1]
    s = {
        "kind": meta["kind"],
        "converged": bool(run["converged"]),
        "status": run["status"],
        "iterations": int(run["iterations"]),
        "wall_time_s": float(run["wall_time_s"]),
        "parameters": meta["parameters"],
        "time": time,
        # max|P - P `window` iterations before| / max P at `iteration`: a
        # run can meet its criterion while P still creeps (docs/design.md 3.5, "Drift")
        "drift": None if drift is None else
        {"iteration": int(drift[0]), "window": int(drift[1]), "value": float(drift[2])},
    }
    if not s["converged"]:
        s["message"] = (f"{status_label(s['status'], s['iterations'], time)}: not a converged solution "
                        f"(run: {run['message']})")
    return s


def write_summary(case: Path, s: dict) -> None:
    """CASE/post/summary.json, whole or not at all: a study reuses a case
    by that file, so a post cut short must not leave half of one."""
    out = case / SUMMARY
    out.parent.mkdir(exist_ok=True)
    tmp = out.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(s, indent=1) + "\n")
    os.replace(tmp, out)


def read_summary(case: Path) -> dict:
    """CASE/post/summary.json (docs/cli.md lists its keys); UserError if the case has not been posted."""
    f = case / SUMMARY
    if not f.is_file():
        raise UserError(f"CASE: {case} has no {SUMMARY}; run `foamgran post {case}` first")
    return json.loads(f.read_text())
