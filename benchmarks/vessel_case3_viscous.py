"""paper-case3: the viscous (Uzawa) part of the bed-stress correction, per continuation stage.

    .venv/bin/python benchmarks/vessel_case3_viscous.py [--grid 18x41] [--cap N] [--variants shipped,stages,all]
                                                         [--json FILE]

SIMPLE.bedStressViscous c adds -c eta div(r_s U_s) to the bed-stress
correction (bedStressEqn.H); thresholdContinuation.viscous sets it for the
stages before the last. Variants: "shipped" (c = 0), "stages" (0.1 in the
stages before the last, 0 in the last), "all" (0.1 in every stage). Prints,
per variant, the end, the iterations each d0 stage took (the stage a run
ended in without converging, at the cap or by divergence, is marked "+"),
the last drift report and P on mid-radius. One run each: iterations exact, times indicative.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from vessel_case3_attempts import DEPTHS, case3_arguments, edit_file, mid_radius_columns, run_and_read
from vessel_case3_speed import stage_iterations

from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

C = 0.1
VARIANTS = {"shipped": (0.0, -1.0), "stages": (0.0, C), "all": (C, -1.0)}  # (SIMPLE, stages; -1 = as SIMPLE)


def stage_cells(stages: list[list[float]], total: int, status: str) -> list[str]:
    """'d0: iterations' per stage; the stage the run ended in is marked '+'
    unless it converged."""
    cells = [f"{d0:g}: {n}" for d0, n in stage_iterations(stages, total)]
    if cells and status != "converged":
        cells[-1] += "+"
    return cells


def one(tmp: Path, name: str, grid: str, cap: int) -> dict:
    simple, stages = VARIANTS[name]
    case = tmp / name
    setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid=grid, max_iterations=str(cap)), force=True)
    fv = case / "system" / "fvSolution"
    edit_file(fv, r"^(\s*bedStressViscous\s+)\S+;", rf"\g<1>{simple:g};")
    edit_file(fv, r"^(\s*viscous\s+)\S+;", rf"\g<1>{stages:g};")
    run, ax = run_and_read(case)
    row = {"variant": name, "bedStressViscous": simple, "stage_viscous": stages} | run
    row |= mid_radius_columns(ax)
    print(f"  done: {name}: {row['status']} {row['iterations']}", file=sys.stderr, flush=True)
    return row


def main() -> int:
    ap = case3_arguments(__doc__)
    ap.set_defaults(cap=100000)
    ap.add_argument("--variants", default=",".join(VARIANTS))
    a = ap.parse_args()
    names = [v.strip() for v in a.variants.split(",") if v.strip()]
    unknown = [v for v in names if v not in VARIANTS]
    if unknown:
        raise SystemExit(f"--variants: unknown {', '.join(unknown)}; use some of {', '.join(VARIANTS)}")
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-viscous-") as t:
        rows = [one(Path(t), v, a.grid, a.cap) for v in names]
    print(f"paper-case3, grid {a.grid}, whole continuation (d0 0.1 -> 1e-3 -> 1e-5), cap {a.cap}, one run each")
    print("| variant | bedStressViscous (stages / last) | end | iterations | per stage d0: iterations | time s | "
          "P drift, last 1000 iterations | " + " | ".join(f"P({d:g} m) Pa" for d in DEPTHS) + " |")
    print("|---" * (7 + len(DEPTHS)) + "|")
    for r in rows:
        last = r["bedStressViscous"]
        first = last if r["stage_viscous"] < 0 else r["stage_viscous"]
        per = ", ".join(stage_cells(r["stages"], r["iterations"], r["status"]))
        drift = f"{r['drift_P']:.1e}" if r.get("drift_P") is not None else "-"
        P = " | ".join(f"{p:.0f}" for p in r["P_mid_Pa"]) if "P_mid_Pa" in r else " | ".join("-" for _ in DEPTHS)
        print(f"| {r['variant']} | {first:g} / {last:g} | {r['status']} | {r['iterations']} | {per} | "
              f"{r['wall_time_s']:.0f} | {drift} | {P} |")
    if a.json:
        a.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
