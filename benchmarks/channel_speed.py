"""Channel speed benchmark: wall time and iterations to convergence, one core.

    .venv/bin/python benchmarks/channel_speed.py [--repeat 3] [--grids 24x72,48x144,96x288]

Each run is a fresh case (setup --force) of the paper's channel, phi = 30,
D = 2 m, H = 12 m; the time is the solver's wall time measured by
`foamgran run` (mesh generation excluded). Prints the median of the
repeats and the spread, and the growth of iterations per grid doubling.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

from foamgran.channel.setup import setup_channel
from foamgran.channel.spec import channel_spec_from_args
from foamgran.runner import RunResult, run_case


def timed_runs(setup: Callable[[], Path], repeat: int, label: str) -> tuple[dict, list[RunResult]]:
    """Set up a fresh case and run it `repeat` times (one progress line per
    run on stderr): the median iterations, the median, min and max solver
    wall time and the time per iteration, and the runs' results."""
    results = []
    for i in range(repeat):
        r = run_case(setup(), show_progress=False)
        results.append(r)
        print(f"  {label} run {i + 1}: {r.status}, {r.iterations} iterations, {r.wall_time_s:.2f} s",
              file=sys.stderr, flush=True)
    times = [r.wall_time_s for r in results]
    iters = [r.iterations for r in results]
    return {
        "iterations": int(statistics.median(iters)),
        "wall_time_s_median": statistics.median(times),
        "wall_time_s_min": min(times), "wall_time_s_max": max(times),
        "ms_per_iteration": 1e3 * statistics.median(times) / max(1, statistics.median(iters)),
    }, results


def load_note() -> str:
    """The machine's load when a table is printed (the machine is shared)."""
    load = os.getloadavg()
    return f"load average at the end {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f} on {os.cpu_count()} cores"


def time_cell(row: dict, digits: int = 1) -> str:
    """'median [min-max]' of the wall time from timed_runs' statistics."""
    return (f"{row['wall_time_s_median']:.{digits}f} "
            f"[{row['wall_time_s_min']:.{digits}f}-{row['wall_time_s_max']:.{digits}f}]")


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--grids", default="24x72,48x144,96x288")
    ap.add_argument("--phi", default="30")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="numerics override, e.g. relax_eta=0.2")
    ap.add_argument("--json", type=Path, help="also write the table here")
    a = ap.parse_args()
    numerics = {k: float(v) for k, v in (s.split("=", 1) for s in a.set)}
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-bench-") as tmp:
        for grid in a.grids.split(","):
            case = Path(tmp) / f"c{grid}"
            spec = channel_spec_from_args(phi=a.phi, cells=grid, **numerics)
            stats, results = timed_runs(lambda case=case, spec=spec: setup_channel(case, spec, force=True), a.repeat,
                                        grid)
            rows.append({"grid": grid, "cells": spec.nx * spec.ny,
                         "converged": all(r.converged for r in results)} | stats)
    print(f"\nChannel phi = {a.phi}, D = 2 m, H = 12 m, serial; median of {a.repeat} runs ({load_note()})")
    print("| grid | cells | converged | iterations | wall time (s) median [min-max] | ms/iteration "
          "| iterations ratio |")
    print("|---|---|---|---|---|---|---|")
    prev = None
    for r in rows:
        ratio = f"{r['iterations'] / prev:.2f}" if prev else "-"
        print(f"| {r['grid']} | {r['cells']} | {r['converged']} | {r['iterations']} | "
              f"{time_cell(r, 2)} | "
              f"{r['ms_per_iteration']:.2f} | {ratio} |")
        prev = r["iterations"]
    if a.json:
        a.json.write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
