"""`foamgran study paper` and `foamgran sweep`: plan, run, tabulate, report."""

from __future__ import annotations

import csv
import json
from collections.abc import Callable
from pathlib import Path

import numpy as np

from ..errors import UserError
from .execute import run_cases
from .plan import grid_study_cases, paper_plan, sweep_plan
from .report import write_report


def study_paper(outdir: Path, jobs: int = 2, quick: bool = False) -> dict:
    if jobs < 1:
        raise UserError(f"--jobs: {jobs} must be >= 1; give the number of cases to run at once")
    outdir.mkdir(parents=True, exist_ok=True)
    cases = paper_plan(quick=quick)
    outcomes = run_cases(cases, outdir / "cases", jobs=jobs)
    # Figures and claims use converged results only: an unconverged case is
    # listed with its status, never read as if it were an answer
    runs = {o.case.name: o.summary for o in outcomes if o.summary and o.summary.get("converged")}
    return write_report(outdir, runs, outcomes, grid_study_cases(quick), quick)


def mean_P_below(axial: dict, depth_m: float) -> float:
    """Mean of a vessel's mid-radius P (summary.json `axial`) deeper than depth_m."""
    return float(np.asarray(axial["P_Pa"])[np.asarray(axial["depth_m"]) > depth_m].mean())


# Outputs a sweep can tabulate: name -> function(summary) -> value
def _p_at(depth: float):
    def f(s: dict):
        if s["kind"] == "channel":
            return float(np.interp(depth, s["centerline"]["depth_m"], s["centerline"]["P_Pa"]))
        return float(np.interp(depth, s["axial"]["depth_m"], s["axial"]["P_Pa"]))
    return f


OUTPUTS = {
    "converged": lambda s: s["converged"],
    "iterations": lambda s: s["iterations"],
    "wall_time_s": lambda s: s["wall_time_s"],
    "P_max_Pa": lambda s: max(s["centerline"]["P_Pa"] if s["kind"] == "channel" else s["axial"]["P_Pa"]),
    "P_mean_mid_radius_Pa": lambda s: float(np.mean(s["axial"]["P_Pa"])),
    "dp_inlet_outlet_Pa": lambda s: s["axial"]["p_Pa"][0] - s["axial"]["p_Pa"][-1],
    "wall_P_max_Pa": lambda s: max(s["wall"]["P_Pa"]),
    "outflow_bulk_velocity_m_s": lambda s: s["derived"]["outflow_bulk_velocity_m_s"],
    # below the inlet load's decay into the column (vessel)
    "P_mean_below_0.5m_Pa": lambda s: mean_P_below(s["axial"], 0.5),
    # the solver's last report of how far P moved over its drift window (vessel)
    "P_drift_last": lambda s: s["drift"]["value"],
}


def output_fn(name: str):
    if name in OUTPUTS:
        return OUTPUTS[name]
    if name.startswith("P_at_") and name.endswith("m"):
        try:
            return _p_at(float(name[5:-1]))
        except ValueError:
            pass
    raise UserError(f"--output: unknown output '{name}'; use one of {', '.join(OUTPUTS)} or P_at_<depth>m")


def parse_assignments(flag: str, items: list[str]) -> dict[str, str]:
    out = {}
    for it in items:
        if "=" not in it or not it.split("=", 1)[0]:
            raise UserError(f"{flag}: '{it}' is not NAME=VALUE; e.g. {flag} phi=30")
        k, v = it.split("=", 1)
        out[k.strip().replace("_", "-")] = v.strip()
    return out


def sweep(kind: str, outdir: Path, vary: list[str], fixed: list[str], outputs: list[str], jobs: int = 2,
          check_setup: Callable[[list[str]], None] | None = None) -> list[dict]:
    """One case per combination of the --vary values; `check_setup` (the
    CLI's parser) sees every case's setup arguments before anything runs, so
    a flag `setup` does not know fails at once, not once per case."""
    if kind not in ("channel", "vessel"):
        raise UserError(f"KIND: '{kind}' must be channel or vessel")
    v = {k: [x for x in val.split(",") if x] for k, val in parse_assignments("--vary", vary).items()}
    if not v:
        raise UserError("--vary: give at least one NAME=V1,V2,... e.g. --vary phi=10,20,30")
    fns = {o: output_fn(o) for o in (outputs or ["converged", "iterations", "P_max_Pa"])}
    cases = sweep_plan(kind, v, parse_assignments("--set", fixed))
    if check_setup:
        for c in cases:
            check_setup(c.setup_args())
    outdir.mkdir(parents=True, exist_ok=True)
    outcomes = run_cases(cases, outdir / "cases", jobs=jobs)
    rows = []
    for o in outcomes:
        row = {"case": o.case.name, **o.case.flags, "status": o.status}
        for name, fn in fns.items():
            try:
                row[name] = fn(o.summary) if o.summary else None
            except (KeyError, TypeError, ValueError):
                row[name] = None
        rows.append(row)
    (outdir / "sweep.json").write_text(json.dumps(rows, indent=1, default=float) + "\n")
    with open(outdir / "sweep.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    return rows
