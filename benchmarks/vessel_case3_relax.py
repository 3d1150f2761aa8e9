"""paper-case3: how the relaxation factors set the iterations of the d0 continuation.

    .venv/bin/python benchmarks/vessel_case3_relax.py [--grid 18x41] [--json FILE]

Part 1 runs only the first continuation stage (d0 = 0.1 1/s, where the bed
is a pressure-dependent viscous fluid) with momentum relaxation U and r_s
(bed-stress) relaxation alpha and N start-up iterations; the preset's own
start-up and trust region otherwise. Part 2 runs the whole continuation
(0.1, 1e-3, 1e-5) with the intermediate stages relaxed as the last (0.7,
0.3; the shipped numerics before) and unrelaxed (1, 1; as shipped now).
One run each: iteration counts are exact, the times are indicative.

It also shows that the converged d0 = 0.1 state depends on the momentum
relaxation factor (P near the inlet and the outlet), and that the final
state depends on the path of the continuation.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from vessel_case3_attempts import DEPTHS, case3_arguments, edit_file, mid_radius_columns, run_and_read

from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

# (U, alpha, start-up iterations) of part 1
STAGE1 = ((0.7, 0.3, 5000), (0.9, 0.6, 5000), (0.95, 1.0, 5000), (1.0, 1.0, 5000), (1.0, 1.0, 1000))
# part 2: relaxation of the intermediate stages (U, alpha); the last keeps 0.7, 0.3
STAGES = ((0.7, 0.3), (1.0, 1.0))


def relax(case: Path, u: float, alpha: float, startup: int | None = None, stage: bool = False) -> None:
    f = case / "system" / "fvSolution"
    if stage:  # the intermediate stages only (thresholdContinuation)
        edit_file(f, r"^(\s*relaxU\s+)\S+;", rf"\g<1>{u};")
        edit_file(f, r"^(\s*relaxAlpha\s+)\S+;", rf"\g<1>{alpha};")
    else:
        edit_file(f, r'^(\s*"U\.\(solid\|liquid\)"\s+)\S+;', rf"\g<1>{u};")
        edit_file(f, r"^(\s*alpha\.solid\s+)[0-9.eE+-]+;", rf"\g<1>{alpha};")
    if startup is not None:
        edit_file(f, r"^(\s*startup\s*\{\s*iterations\s+)\d+;", rf"\g<1>{startup};")


def row(label: str, case: Path) -> dict:
    run, ax = run_and_read(case)
    out = {"variant": label} | run | mid_radius_columns(ax)
    print(f"  done: {label}: {out['status']} {out['iterations']}", file=sys.stderr, flush=True)
    return out


def table(title: str, rows: list[dict]) -> None:
    print(f"\n{title}")
    print("| variant | end | iterations | time s | P drift, last 1000 iterations | mean P below 0.5 m Pa | "
          + " | ".join(f"P({z:g} m) Pa" for z in DEPTHS) + " |")
    print("|---" * (6 + len(DEPTHS)) + "|")
    for r in rows:
        P = r.get("P_mid_Pa")
        cells = [f"{p:.0f}" for p in P] if P else ["-"] * len(DEPTHS)
        mean = f"{r['mean_P_below_0_5_m_Pa']:.0f}" if P else "-"
        drift = f"{r['drift_P']:.1e}" if r.get("drift_P") is not None else "-"
        print(f"| {r['variant']} | {r['status']} | {r['iterations']} | {r['wall_time_s']:.0f} | {drift} | {mean} | "
              + " | ".join(cells) + " |")


def main() -> int:
    ap = case3_arguments(__doc__)
    ap.set_defaults(cap=200000)
    a = ap.parse_args()
    first, whole = [], []
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-relax-") as t:
        for u, alpha, startup in STAGE1:
            case = Path(t) / f"s_{u}_{alpha}_{startup}"
            setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid=a.grid, d0="0.1",
                                                     max_iterations=str(a.cap)), force=True)
            relax(case, u, alpha, startup)
            first.append(row(f"U {u:g}, alpha {alpha:g}, start-up {startup}", case))
        for u, alpha in STAGES:
            case = Path(t) / f"c_{u}_{alpha}"
            setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid=a.grid, max_iterations=str(a.cap)),
                         force=True)
            relax(case, u, alpha, stage=True)
            whole.append(row(f"stages before the last: U {u:g}, alpha {alpha:g}", case))
    table(f"paper-case3, first stage only (d0 = 0.1 1/s), grid {a.grid}, one run each", first)
    table(f"paper-case3, whole continuation 0.1 -> 1e-3 -> 1e-5 (last stage U 0.7, alpha 0.3, start-up 1000), "
          f"grid {a.grid}, one run each", whole)
    if a.json:
        a.json.write_text(json.dumps({"first_stage": first, "continuation": whole}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
