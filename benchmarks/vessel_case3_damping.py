"""paper-case3: the cell-to-cell sawtooth of P in the plug, and the odd-even damping.

    .venv/bin/python benchmarks/vessel_case3_damping.py [--grid 18x41] [--cap N] [--json FILE] [--figure PNG]

Runs the whole d0 continuation with SIMPLE.bedStressDamping c = 0 (as
shipped) and c = 1, and prints for each: the end, iterations (per stage),
the sawtooth of P on mid-radius between 1 and 11 m (mean |P_i - (P_i-1 +
P_i+1)/2| over mean P, cell rows), P in the first rows below the inlet,
and the last drift report. --figure draws both columns with the slice
balance (fully mobilised wall friction). One run each: iterations exact,
times indicative.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

import numpy as np
from vessel_case3_attempts import case3_arguments, edit_file, run_and_read
from vessel_case3_speed import stage_iterations

from foamgran.post.vessel import column_sawtooth
from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args
from foamgran.vessel.slice_balance import slice_profile

COEFFS = (0.0, 1.0)
TOP_ROWS = 6  # cell rows below the inlet row whose P is printed


def one(tmp: Path, c: float, grid: str, cap: int) -> dict:
    case = tmp / f"c{c:g}"
    setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid=grid, max_iterations=str(cap)), force=True)
    edit_file(case / "system" / "fvSolution", r"^(\s*bedStressDamping\s+)\S+;", rf"\g<1>{c:g};")
    run, ax = run_and_read(case)
    row = {"c": c} | run
    if ax is not None:
        depth, P = np.array(ax["depth_m"]), np.array(ax["P_Pa"])
        row |= {"depth_m": depth.tolist(), "P_Pa": P.tolist(), "sawtooth": column_sawtooth(ax),
                "mean_P_1_11_m_Pa": float(P[(depth > 1) & (depth < 11)].mean())}
    print(f"  done: c = {c:g}: {row['status']} {row['iterations']}", file=sys.stderr, flush=True)
    return row


def figure(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sb = slice_profile(load_vessel_config(None, warn=lambda m: None), 45.0, 5000.0)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for r in rows:
        if "P_Pa" in r:
            ax.plot(r["depth_m"], r["P_Pa"], "o-", ms=3,
                    label=f"bedStressDamping {r['c']:g}: {r['status']}, {r['iterations']} iterations")
    ax.plot(sb.depth_m, sb.P_Pa, "k--", lw=1, label="slice balance, wall friction fully mobilised")
    ax.set_yscale("log")
    ax.set_ylim(10, 1e4)
    ax.set_xlabel("depth below the top [m]")
    ax.set_ylabel("solid pressure P on mid-radius [Pa]")
    ax.set_title("paper-case3 (d0 = 1e-5 1/s), one value per cell row", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> int:
    ap = case3_arguments(__doc__)
    ap.set_defaults(cap=100000)
    ap.add_argument("--figure", type=Path)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-damping-") as t:
        rows = [one(Path(t), c, a.grid, a.cap) for c in COEFFS]
    print(f"paper-case3, grid {a.grid}, whole continuation, one run each")
    print(f"| bedStressDamping | end | iterations (per stage) | time s | sawtooth 1-11 m | mean P 1-11 m Pa | "
          f"P in rows 2-{TOP_ROWS + 1} below the top Pa | P drift, last 1000 iterations |")
    print("|---" * 8 + "|")
    for r in rows:
        top = " / ".join(f"{p:.0f}" for p in r["P_Pa"][1:TOP_ROWS + 1]) if "P_Pa" in r else "-"
        saw = f"{r['sawtooth']:.0%}" if "sawtooth" in r else "-"
        mean = f"{r['mean_P_1_11_m_Pa']:.0f}" if "P_Pa" in r else "-"
        per = " / ".join(str(n) for _, n in stage_iterations(r["stages"], r["iterations"]))
        drift = f"{r['drift_P']:.1e}" if r.get("drift_P") is not None else "-"
        print(f"| {r['c']:g} | {r['status']} | {r['iterations']} ({per}) | {r['wall_time_s']:.0f} | {saw} | {mean} | "
              f"{top} | {drift} |")
    if a.json:
        a.json.write_text(json.dumps(rows, indent=1))
    if a.figure:
        figure(rows, a.figure)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
