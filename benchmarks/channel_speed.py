"""Channel speed benchmark: wall time and iterations to convergence, one core.

    .venv/bin/python benchmarks/channel_speed.py [--repeat 3] [--grids 24x72,48x144,96x288]
        [--json FILE] > benchmarks/channel_speed.txt

Produces docs/results.md#channel-speed ("Channel speed"): per grid the
iterations to convergence, the median [min-max] solver wall time, ms per
iteration and the growth of the iterations per grid doubling (README.md's
speed of the channel). Stored output: channel_speed.txt and .json.

Each run is a fresh case (setup --force) of the paper's channel, phi = 30,
D = 2 m, H = 12 m; the time is the solver's wall time measured by
`foamgran run` (mesh generation excluded). Prints the median of the
repeats and the spread, and the growth of iterations per grid doubling.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from foamgran.bench import time_cell, timed_runs, write_json
from foamgran.channel.setup import setup_channel
from foamgran.channel.spec import channel_spec_from_args
from foamgran.provenance import header_line, load_now, provenance


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--grids", default="24x72,48x144,96x288")
    ap.add_argument("--phi", default="30")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="numerics override, e.g. relax_eta=0.2")
    ap.add_argument("--json", type=Path, help="also write the table here")
    a = ap.parse_args()
    prov = provenance()
    print(header_line(prov), flush=True)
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
    print(f"\nChannel phi = {a.phi}, D = 2 m, H = 12 m, serial; median of {a.repeat} runs (at the end: {load_now()})")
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
        write_json(a.json, prov, rows=rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
