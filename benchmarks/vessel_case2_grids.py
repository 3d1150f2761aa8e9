"""paper-case2 (viscous vessel) on the grid study's grids: speed, and the grid convergence.

    .venv/bin/python benchmarks/vessel_case2_grids.py [--repeat 3] [--grids 18x41,36x82,54x123,72x164]
        [--algorithms simple,newton] [--json benchmarks/vessel_case2_grids.json] > benchmarks/vessel_case2_grids.txt

Produces docs/results.md#vessel-case-2-grids ("Vessel case 2 grids"): the
iterations and median wall time per grid (README.md, table "The paper
against foamgran", row "both cases on 72x164": case 2's iterations and wall
time on 72x164) and the change of the inlet-outlet pore-pressure difference
per refinement, with and without the liquor's hydrostatic head (the table's
row "grid study"), with Roache's GCI. Its JSON gives
validation/vessel_source_loosening.py the case-2 column on 72x164.

With `--algorithms simple,newton` both of granularTwoPhaseFoam's algorithms
run side by side on each grid (Newton: iterations are Newton steps), and the
Newton rows give the mid-radius P (1-11 m mean) against SIMPLE's.

Each run is a fresh case (`setup --force`) of the preset; the wall time is
the solver's, measured by `foamgran run` (mesh generation excluded), serial.
Prints, per grid, the median of the repeats and the spread, then, from the
last run of each grid, what the paper's grid study (Fig. 10) looks at: the
inlet-outlet pore-pressure difference on mid-radius (with and without the
liquid's hydrostatic head), its change per refinement, and Roache's GCI
with the observed order for it and for P along mid-radius (the same
numbers `foamgran study paper` reports).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from foamgran.bench import DEPTHS, mid_radius_P, time_cell, timed_runs, write_json
from foamgran.post.dispatch import post_case
from foamgran.post.vessel import mid_radius_mean
from foamgran.provenance import header_line, load_now, provenance
from foamgran.study.report import grid_study
from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--grids", default="18x41,36x82,54x123,72x164")
    ap.add_argument("--algorithms", default="simple", help="granularTwoPhaseFoam's algorithms, e.g. simple,newton")
    ap.add_argument("--json", type=Path, help="also write the rows and the grid study here")
    a = ap.parse_args()
    algorithms = a.algorithms.split(",")
    prov = provenance()
    print(header_line(prov), flush=True)
    rows, summaries, grid_cases = [], {}, []
    with tempfile.TemporaryDirectory(prefix="foamgran-case2-") as tmp:
        for grid in a.grids.split(","):
            nr, nz = (int(v) for v in grid.split("x"))
            grid_cases.append((grid, (nr, nz)))
            for alg in algorithms:
                case = Path(tmp) / f"c{grid}_{alg}"
                spec = vessel_spec_from_args(preset="paper-case2", grid=grid, algorithm=alg)
                stats, results = timed_runs(lambda case=case, spec=spec: setup_vessel(case, spec, force=True),
                                            a.repeat, f"{grid} {alg}")
                s = post_case(case)
                summaries.setdefault(alg, {})[grid] = s
                ax = s["axial"]
                rows.append({
                    "grid": grid, "algorithm": alg, "cells": nr * nz,
                    "status": sorted({r.status for r in results})} | stats | {
                    "imbalance": {ph: s["mass_balance"][ph]["imbalance"] for ph in ("solid", "liquid")},
                    "continuity": {ph: s["mass_balance"][ph]["continuity"] for ph in ("solid", "liquid")},
                    "dp_Pa": ax["p_Pa"][0] - ax["p_Pa"][-1],
                    "P_mid_Pa": mid_radius_P(ax),
                    "P_mid_mean_1_11_Pa": mid_radius_mean(ax),
                })
    grid = grid_study(summaries[algorithms[0]], grid_cases)
    print(f"\npaper-case2 (viscous), serial; median of {a.repeat} runs (at the end: {load_now()})")
    print("| grid | algorithm | cells | end | iterations | wall time (s) median [min-max] | ms/iteration | "
          "imbalance solid / liquid | continuity solid / liquid | p inlet - outlet (Pa) | "
          + " | ".join(f"P({d:g} m) Pa" for d in DEPTHS) + " | mid-radius P 1-11 m (Pa) |")
    print("|---" * (11 + len(DEPTHS)) + "|")
    ref = {r["grid"]: r["P_mid_mean_1_11_Pa"] for r in rows if r["algorithm"] == algorithms[0]}
    for r in rows:
        vs = (f" ({r['P_mid_mean_1_11_Pa'] / ref[r['grid']] - 1:+.2%} vs {algorithms[0]})"
              if r["algorithm"] != algorithms[0] else "")
        print(f"| {r['grid']} | {r['algorithm']} | {r['cells']} | {'/'.join(r['status'])} | {r['iterations']} | "
              f"{time_cell(r)} | "
              f"{r['ms_per_iteration']:.1f} | {r['imbalance']['solid']:.1e} / {r['imbalance']['liquid']:.1e} | "
              f"{r['continuity']['solid']:.1e} / {r['continuity']['liquid']:.1e} | "
              f"{r['dp_Pa']:.0f} | " + " | ".join(f"{p:.0f}" for p in r["P_mid_Pa"])
              + f" | {r['P_mid_mean_1_11_Pa']:.0f}{vs} |")
    if len(algorithms) > 1:
        print(f"\nThe grid study below is {algorithms[0]}'s.")
    if grid:
        g = grid["grids"]

        def steps(v: list[float]) -> str:
            return ", ".join(f"{g0} -> {g1}: {b / a_ - 1:+.2%}"
                             for g0, g1, a_, b in zip(g, g[1:], v, v[1:], strict=False))

        print("\nChange of the inlet-outlet p difference per refinement: " + steps(grid["dp"]))
        print("The same without the liquid's hydrostatic head: " + steps(grid["dp_excess"])
              + " (values " + ", ".join(f"{v:.0f}" for v in grid["dp_excess"]) + " Pa)")
        if "gci_dp" in grid:
            g = grid["gci_dp"]
            print(f"GCI of the p difference on the finest grid (last three grids): {g['gci_fine']}, "
                  f"observed order {g['order']}, extrapolated {g['extrapolated']}")
            g = grid["gci_dp_excess"]
            print(f"GCI of it without the hydrostatic head: {g['gci_fine']}, observed order {g['order']}, "
                  f"extrapolated {g['extrapolated']}")
            gp = grid["gci_P_mid_radius"]
            print(f"GCI of P along mid-radius (0.5-11.5 m, 23 points): median {gp['gci_fine_median']}, "
                  f"max {gp['gci_fine_max']}, median observed order {gp['order_median']}, "
                  f"points without an order (oscillatory or flat) {gp['points_without_order']}")
    if a.json:
        write_json(a.json, prov, rows=rows, grid_study=grid)
    return 0


if __name__ == "__main__":
    sys.exit(main())
