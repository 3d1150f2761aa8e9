"""How paper-case3 (Mohr-Coulomb vessel) depends on the threshold rate d0.

    .venv/bin/python validation/vessel_case3_d0.py [--grid 18x41] [--cap 200000] [--d0 10,1,...]
        [--no-continuation] [--json FILE]

Produces docs/results.md#case-3-d0 ("Case 3 d0"): per threshold rate d0,
how the run ended, the plastically deforming share of the bed, the smallest
P and P on mid-radius. The stored output (validation/vessel_case3_d0.txt
and .json) is --cap 40000.

How do the results depend on the threshold rate d0 (the Mohr-Coulomb
regularisation, which the paper does not give)? For each d0 this runs the
paper-case3 preset as `foamgran setup` writes it (phi = phi_w = 45 deg),
to convergence or to the iteration cap, and prints:
how the run ended and after how many iterations; the volume share of the
bed that deforms plastically (Delta = sqrt(2)|dev(d_s)| above d0, from
OpenFOAM's grad(U.solid) of the last iteration); the solid continuity error
of the last iteration; the smallest P in the vessel (a bed near P = 0 has no
Mohr-Coulomb strength); and P on mid-radius. Below d0 = 0.1 the preset
reaches d0 by continuation from 0.1 (thresholdContinuation);
--no-continuation starts at the case's d0 instead (the runs that showed why
the continuation is needed).

The "time s" column is one run each: it says how long the run took, it is
not a speed measurement.
"""

from __future__ import annotations

import re
import sys
import tempfile
from pathlib import Path

import numpy as np

from foamgran import toolchain
from foamgran.bench import (
    DEPTHS,
    case3_arguments,
    mid_radius_columns,
    run_and_read,
    write_json,
)
from foamgran.casefiles import run_utility
from foamgran.post.foamdata import read_latest
from foamgran.provenance import header_line, provenance
from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

D0_VALUES = (10.0, 1.0, 0.1, 1e-2, 1e-3, 1e-5)


def plastic_share(case: Path, d0: float) -> tuple[float, float]:
    """(volume share with Delta > d0, minimum P) at the last written iteration."""
    env = toolchain.run_env(toolchain.require_build())
    run_utility(["postProcess", "-func", "grad(U.solid)", "-latestTime"], case, env, "log.gradUs")
    data = read_latest(case)
    g = data.fields["grad(U.solid)"].reshape(-1, 3, 3)
    d = 0.5 * (g + g.transpose(0, 2, 1))
    dev = d - np.trace(d, axis1=1, axis2=2)[:, None, None] / 3 * np.eye(3)
    delta = np.sqrt(2 * np.sum(dev * dev, axis=(1, 2)))
    vol = data.volumes
    return float(vol[delta > d0].sum() / vol.sum()), float(data.fields["P"].min())


def without_continuation(case: Path) -> None:
    """Start the run at the case's d0 (SIMPLE.thresholdContinuation.from 0)."""
    f = case / "system" / "fvSolution"
    text, n = re.subn(r"(thresholdContinuation\s*\{[^}]*?from\s+)\S+;", r"\g<1>0;", f.read_text())
    if n != 1:
        raise SystemExit(f"could not edit {f}: no thresholdContinuation.from")
    f.write_text(text)


def one(tmp: Path, d0: float, grid: str, cap: int, continuation: bool) -> dict:
    case = tmp / f"d0_{d0:g}"
    setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid=grid, d0=str(d0), max_iterations=str(cap)),
                 force=True)
    if not continuation:
        without_continuation(case)
    run, ax = run_and_read(case)
    row = {"d0_per_s": d0} | run | mid_radius_columns(ax)
    if ax is not None:
        row["plastic_share"], row["P_min_Pa"] = plastic_share(case, d0)
    return row


def main() -> int:
    ap = case3_arguments(__doc__)
    ap.add_argument("--d0", default=",".join(f"{d:g}" for d in D0_VALUES), help="comma-separated d0 values [1/s]")
    ap.add_argument("--no-continuation", action="store_true", help="start every run at its own d0")
    ap.set_defaults(cap=200000)
    a = ap.parse_args()
    prov = provenance()
    print(header_line(prov), flush=True)
    d0_values = [float(v) for v in a.d0.split(",")]
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-d0-") as t:
        for d0 in d0_values:
            rows.append(one(Path(t), d0, a.grid, a.cap, not a.no_continuation))
            print(f"  done: d0 = {d0:g}: {rows[-1]['status']}", file=sys.stderr, flush=True)
    how = "each run started at its d0" if a.no_continuation else "below 0.1 by continuation from d0 = 0.1"
    print(f"paper-case3 (phi = phi_w = 45 deg) by threshold rate d0 ({how}), grid {a.grid}, cap {a.cap} iterations")
    print("| d0 1/s | end | iterations | time s | plastic volume share | solid continuity error | min P Pa | "
          "mean P below 0.5 m Pa | " + " | ".join(f"P({z:g} m) Pa" for z in DEPTHS) + " |")
    print("|---" * (8 + len(DEPTHS)) + "|")
    for r in rows:
        P = r.get("P_mid_Pa")
        cells = [f"{p:.0f}" for p in P] if P else ["-"] * len(DEPTHS)
        share = f"{100 * r['plastic_share']:.0f} %" if "plastic_share" in r else "-"
        pmin = f"{r['P_min_Pa']:.0f}" if "P_min_Pa" in r else "-"
        mean = f"{r['mean_P_below_0_5_m_Pa']:.0f}" if "mean_P_below_0_5_m_Pa" in r else "-"
        print(f"| {r['d0_per_s']:g} | {r['status']} | {r['iterations']} | {r['wall_time_s']:.0f} | {share} | "
              f"{r['continuity_error']:.2g} | {pmin} | {mean} | " + " | ".join(cells) + " |")
    if a.json:
        write_json(a.json, prov, rows=rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
