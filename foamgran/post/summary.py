"""The part of summary.json every case kind shares (DESIGN section 4)."""

from __future__ import annotations


def summary_header(meta: dict, run: dict, time: float | None) -> dict:
    """kind, converged, status, iterations, wall_time_s, parameters, time,
    drift (the solver's last drift report, or None)."""
    drift = (run.get("drift") or [None])[-1]
    return {
        "kind": meta["kind"],
        "converged": bool(run["converged"]),
        "status": run["status"],
        "iterations": int(run["iterations"]),
        "wall_time_s": float(run["wall_time_s"]),
        "parameters": meta["parameters"],
        "time": time,
        # max|P - P `window` iterations before| / max P at `iteration`: a
        # run can meet its criterion while P still creeps (README, case 3)
        "drift": None if drift is None else
        {"iteration": int(drift[0]), "window": int(drift[1]), "value": float(drift[2])},
    }
