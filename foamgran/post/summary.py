"""The part of summary.json every case kind shares (DESIGN section 4)."""

from __future__ import annotations


def summary_header(meta: dict, run: dict, time: float | None) -> dict:
    """kind, converged, status, iterations, wall_time_s, parameters, time."""
    return {
        "kind": meta["kind"],
        "converged": bool(run["converged"]),
        "status": run["status"],
        "iterations": int(run["iterations"]),
        "wall_time_s": float(run["wall_time_s"]),
        "parameters": meta["parameters"],
        "time": time,
    }
