"""paper-case3 (Mohr-Coulomb vessel) against its slice balance, by wall friction angle.

    .venv/bin/python validation/vessel_case3_phi_wall.py [--grid 18x41] [--cap 20000] [--d0 1e-5,0.1] [--json FILE]
        [--solver granularTwoPhaseFoam|coupled]

Produces docs/results.md#case-3-wall-friction ("Case 3 wall friction"): per
wall friction angle phi_w, the 2-D model's mean P on mid-radius below 0.5 m
against the slice balance's, and their ratio (README.md, table "Paper
against foamgran", case-3 row: the wall friction the paper's level needs).
Stored outputs (validation/): vessel_case3_phi_wall.txt/.json
(granularTwoPhaseFoam, --d0 0.1 --cap 60000) and vessel_case3_phi_wall_coupled.txt/.json
(--solver coupled --cap 5000 --d0 1e-5).

What wall friction does the paper's ~5.3e3 Pa need? The slice balance
(validation/vessel_slice_balance.py) answers for the cross-section
average; this runs the 2-D model for the same wall friction angles
(phi = 45 deg) at two threshold rates: the preset's d0 = 1e-5 1/s (which
did not converge with granularTwoPhaseFoam when this was measured: the row
is its last iterate) and d0 = 0.1 1/s, the smallest of
validation/vessel_case3_d0.py that converged. Each row gives
the mean P on mid-radius below 0.5 m depth and the slice balance's mean
over the same depths (from the inlet's 5000 Pa), and the 2-D P in the
first cell below the inlet. `--solver coupled`: the cases set up with
`setup vessel --solver coupled` (it converges at d0 = 1e-5; its cap is on
Newton iterations, and it logs no local continuity error: "-").
"""

from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path

import numpy as np

from foamgran.bench import case3_arguments, run_and_read, write_json
from foamgran.provenance import header_line, provenance
from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.setup import SOLVER, SOLVERS, setup_vessel, vessel_spec_from_args
from foamgran.vessel.slice_balance import slice_profile

PHI_WALL = (1.5, 5.0, 20.0, 45.0)
D0 = (1e-5, 0.1)
INLET_P = 5000.0
BELOW = 0.5  # m: below the inlet layer


def one(tmp: Path, phi_wall: float, d0: float, grid: str, cap: int, solver: str) -> dict:
    case = tmp / f"phiw_{phi_wall:g}_d0_{d0:g}"
    setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid=grid, phi_wall=str(phi_wall), d0=str(d0),
                                             max_iterations=str(cap), solver=solver), force=True)
    run, ax = run_and_read(case)
    row = {"phi_wall_deg": phi_wall, "d0_per_s": d0} | run
    if ax is not None:
        depth, P = np.array(ax["depth_m"]), np.array(ax["P_Pa"])
        below = depth > BELOW
        s = slice_profile(load_vessel_config(None, warn=lambda m: None), phi_wall, INLET_P)
        row["mean_P_2d_Pa"] = float(P[below].mean())
        row["mean_P_slice_Pa"] = float(np.interp(depth[below], s.depth_m, s.P_Pa).mean())
        row["P_first_cell_Pa"] = float(P[np.argmin(depth)])
    return row


def main() -> int:
    ap = case3_arguments(__doc__)
    ap.add_argument("--d0", default=",".join(f"{d:g}" for d in D0), help="comma-separated d0 values [1/s]")
    ap.add_argument("--solver", default=SOLVER, choices=SOLVERS)
    a = ap.parse_args()
    prov = provenance()
    print(header_line(prov), flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-phiw-") as t:
        for d0 in (float(v) for v in a.d0.split(",")):
            for pw in PHI_WALL:
                rows.append(one(Path(t), pw, d0, a.grid, a.cap, a.solver))
                print(f"  done: phi_w = {pw:g}, d0 = {d0:g}: {rows[-1]['status']}", file=sys.stderr, flush=True)
    print(f"paper-case3 (phi = 45 deg) by wall friction angle, {a.solver}, grid {a.grid}, cap {a.cap} iterations; "
          f"means over mid-radius below {BELOW:g} m depth")
    print("| phi_w (deg) | d0 1/s | end | iterations | solid continuity error | 2-D P first cell Pa | "
          "2-D mean P Pa | slice balance mean P Pa | 2-D / slice |")
    print("|---" * 9 + "|")
    for r in rows:
        if "mean_P_2d_Pa" in r:
            vals = (f"{r['P_first_cell_Pa']:.0f} | {r['mean_P_2d_Pa']:.0f} | {r['mean_P_slice_Pa']:.0f} | "
                    f"{r['mean_P_2d_Pa'] / r['mean_P_slice_Pa']:.2f}")
        else:
            vals = "- | - | - | -"
        print(f"| {r['phi_wall_deg']:g} | {r['d0_per_s']:g} | {r['status']} | {r['iterations']} | "
              f"{'-' if math.isnan(r['continuity_error']) else format(r['continuity_error'], '.2g')} | {vals} |")
    if a.json:
        write_json(a.json, prov, rows=rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
