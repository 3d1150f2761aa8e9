"""paper-case3: the d0 continuation stages that converge, per grid, with their column.

    .venv/bin/python benchmarks/vessel_case3_stages.py [--grid 36x82] [--factor 2] [--cap N]
        [--viscous C] [--viscous-stages N] [--regularisation max|smooth] [--last-stage-relaxed]
        [--averaging WINDOW,AFTER] [--newton-krylov KRYLOV,EVERY,AFTER] [--volume-stress]
        [--keep DIR] [--json FILE]
    .venv/bin/python benchmarks/vessel_case3_stages.py --case DIR [--case DIR ...]

Set-up (the one that converges the d0 = 0.1 stage on 36x82 and 72x164,
README case 3): liquid inlets 1 and 2 in source zones of a fixed size
(`zone_radius` 0.05 m, `zone_height` 0.3 m), the stages before the last
relaxed (thresholdContinuation relaxU 0.9, relaxAlpha 0.6) with the
Uzawa step viscous 0.1 (`--viscous`; `--viscous-stages N`: in the first N
stages only), and d0 divided by `--factor` at each
convergence; `--regularisation smooth` sets the kink-free Mohr-Coulomb
threshold (setup's `--regularisation`), `--last-stage-relaxed` gives the
last stage the stages' relaxation too (the preset's last stage takes
U 0.7 / r_s 0.3), `--averaging 1500,5000` the solver's window averaging
(SIMPLE.stateAveraging: once a stage has run 5000 iterations, every 1500
it goes on from the window's mean), `--newton-krylov 60,100,4000` the
solver's Newton-Krylov steps (SIMPLE.newtonKrylov: 60 GMRES vectors every
100 iterations once a stage has run 4000), `--volume-stress` the paper's
2 eta d (solid.volumeStress yes). `--keep DIR` runs in DIR (kept) instead
of a temporary folder.
The solver keeps every converged stage in its iteration's folder; this
prints, per stage, where it converged (or "not converged" for the stage a
run ended in), P on mid-radius at DEPTHS and the mean below 0.5 m (for the
last stage of a converged run, from `foamgran post`). A stall
runs to the cap, so on 36x82 and finer give one (the runs behind README's
table were stopped by hand and tabulated with --case). One run each.
"""

from __future__ import annotations

import json
import re
import sys
import tempfile
from pathlib import Path

import numpy as np
from vessel_case3_attempts import DEPTHS, case3_arguments, edit_file, mid_radius_columns

from foamgran.post.logs import VESSEL_CONVERGENCE, convergence_history
from foamgran.post.vessel import kept_stages
from foamgran.vessel.config import DEFAULT_CONFIG, source_zone_text
from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

ZONES = (0.05, 0.3)  # zone_radius, zone_height (m) of this benchmark's source zones


def zones_config(out: Path) -> Path:
    """The default case file with source zones of 0.05 m x 0.3 m for inlets 1 and
    2 (wider than the default's 8.9 mm pipe radius; as this benchmark measured)."""
    out.write_text(source_zone_text(DEFAULT_CONFIG.read_text(), ZONES))
    return out


def set_up(case: Path, grid: str, factor: float, cap: int, viscous: float = 0.1,
           regularisation: str = "max", last_stage_relaxed: bool = False,
           averaging: tuple[int, int] = (0, 0), newton_krylov: tuple[int, int, int] = (0, 100, 0),
           volume_stress: bool = False, viscous_stages: int = -1) -> None:
    spec = vessel_spec_from_args(preset="paper-case3", grid=grid, config=zones_config(case.with_suffix(".toml")),
                                 max_iterations=str(cap), regularisation=regularisation)
    setup_vessel(case, spec, force=True)
    fv = case / "system" / "fvSolution"
    for key, value in (("relaxU", 0.9), ("relaxAlpha", 0.6), ("viscous", viscous), ("viscousStages", viscous_stages),
                       ("factor", factor)):
        edit_file(fv, rf"^(\s*{key}\s+)\S+;", rf"\g<1>{value:g};")
    if last_stage_relaxed:
        edit_file(fv, r'^(\s*alpha\.solid\s+)\S+;', r"\g<1>0.6;")
        edit_file(fv, r'^(\s*"U\.\(solid\|liquid\)"\s+)\S+;', r"\g<1>0.9;")
    window, after = averaging
    edit_file(fv, r"^(\s*window\s+)\S+;", rf"\g<1>{window};")
    edit_file(fv, r"^(\s*after\s+)\S+;", rf"\g<1>{after};")
    krylov, every, nk_after = newton_krylov
    edit_file(fv, r"^(\s*krylov\s+)\S+;", rf"\g<1>{krylov};")
    edit_file(fv, r"^(\s*every\s+)\S+;", rf"\g<1>{every};")
    edit_file(fv, r"(newtonKrylov\s*\{[^}]*?after\s+)\S+;", rf"\g<1>{nk_after};")
    if volume_stress:
        edit_file(case / "constant" / "twoPhaseProperties", r"^(\s*volumeStress\s+)no;", r"\g<1>yes;")


def last_medians(case: Path, window: int = 5000) -> tuple[float, float] | None:
    """Median dU_s/U_ref and dP over the last `window` iterations of the log:
    how fast a stage that does not converge still moves."""
    h = convergence_history(case / "log.granularTwoPhaseFoam", VESSEL_CONVERGENCE)
    dus, dp = h.get("dUs"), h.get("dP")
    if dus is None or not len(dus):
        return None
    return float(np.median(dus[-window:])), float(np.median(dp[-window:]))


def step_work(case: Path) -> list[tuple[int, int]]:
    """(iteration, outer iterations spent in the Newton-Krylov steps so far)
    at every step of the log: work the run's iteration count leaves out."""
    out, time = [], 0
    for line in (case / "log.granularTwoPhaseFoam").read_text().splitlines():
        if line.startswith("Time = "):
            time = int(float(line.split()[2]))
        elif m := re.search(r"(\d+) outer iterations in the steps so far", line):
            out.append((time, int(m.group(1))))
    return out


def in_steps_by(work: list[tuple[int, int]], iteration: int) -> int:
    """Outer iterations the steps had spent by `iteration`."""
    return max((n for t, n in work if t <= iteration), default=0)


def stage_rows(case: Path) -> list[dict]:
    """Per continuation stage of a run case: d0, the iteration it converged at
    (None: the run ended in it) and its mid-radius P."""
    run = json.loads((case / "run.json").read_text())
    cfg = json.loads((case / "foamgran.json").read_text())["parameters"]["config"]
    stages = run.get("stages") or []
    kept = {k["converged_at"]: k for k in kept_stages(case, run, cfg["height"], cfg["zones"])}
    work = step_work(case)
    rows = []
    for k, (d0, start) in enumerate(stages):
        end = stages[k + 1][1] if k + 1 < len(stages) else None
        row = {"d0_1_s": d0, "started_after": int(start), "converged_at": None if end is None else int(end)}
        if end is None:
            row["status"], row["iterations"] = run["status"], int(run["iterations"])
            if run["status"] == "converged":
                from foamgran.post.dispatch import post_case

                row |= mid_radius_columns(post_case(case).get("axial"))
            # (only this stage's iterations of this run's log)
            row["window"] = min(5000, row["iterations"] - max(int(start), int(run.get("restart_from") or 0)))
            row["last_median_dUs_dP"] = last_medians(case, row["window"]) if row["window"] > 0 else None
        elif int(end) in kept:
            row |= mid_radius_columns(kept[int(end)]["axial"])
        if work:
            row["in_steps"] = in_steps_by(work, row["converged_at"] or row["iterations"])
        rows.append(row)
    return rows


def print_table(case: Path, rows: list[dict]) -> None:
    par = json.loads((case / "foamgran.json").read_text())["parameters"]
    print(f"\n{case.name}: grid {par['nr']}x{par['nz']}")
    if any("in_steps" in r for r in rows):
        print("(converged at: iteration + the outer iterations the Newton-Krylov steps had spent by then)")
    print("| d0 (1/s) | converged at iteration | " + " | ".join(f"P({d:g} m) Pa" for d in DEPTHS)
          + " | mean P below 0.5 m |")
    print("|---" * (3 + len(DEPTHS)) + "|")
    for r in rows:
        # the Newton-Krylov steps' outer iterations by then, if any
        plus = f" + {r['in_steps']}" if "in_steps" in r else ""
        if r["converged_at"] is None and "P_mid_Pa" in r:
            P = " | ".join(f"{p:.0f}" for p in r["P_mid_Pa"])
            print(f"| {r['d0_1_s']:g} | {r['iterations']}{plus} (the run converged) | {P} | "
                  f"{r['mean_P_below_0_5_m_Pa']:.0f} |")
        elif r["converged_at"] is None:
            ran = r["iterations"] - r["started_after"]
            m = r["last_median_dUs_dP"]
            moving = f" (last {r['window']}: median dU_s {m[0]:.1e} U_ref, dP {m[1]:.1e})" if m else ""
            work = f" (+ {r['in_steps']} outer iterations in the steps)" if plus else ""
            print(f"| {r['d0_1_s']:g} | {r['status'].replace('_', ' ')} after {ran} iterations of it{moving}{work} |"
                  + " - |" * (len(DEPTHS) + 1))
        elif "P_mid_Pa" in r:
            P = " | ".join(f"{p:.0f}" for p in r["P_mid_Pa"])
            print(f"| {r['d0_1_s']:g} | {r['converged_at']}{plus} | {P} | {r['mean_P_below_0_5_m_Pa']:.0f} |")
        else:
            print(f"| {r['d0_1_s']:g} | {r['converged_at']}{plus} (not kept: an older solver) |"
                  + " - |" * (len(DEPTHS) + 1))


def main() -> int:
    from foamgran.runner import run_case

    ap = case3_arguments(__doc__)
    ap.set_defaults(grid="36x82", cap=200000)
    ap.add_argument("--factor", type=float, default=2.0)
    ap.add_argument("--viscous", type=float, default=0.1, help="Uzawa step c of the stages before the last")
    ap.add_argument("--viscous-stages", type=int, default=-1,
                    help="how many of the first stages take --viscous (-1: all before the last; the later ones 0)")
    ap.add_argument("--regularisation", choices=("max", "smooth"), default="max")
    ap.add_argument("--last-stage-relaxed", action="store_true",
                    help="the last stage with the stages' relaxation (U 0.9, r_s 0.6)")
    ap.add_argument("--averaging", default="0,0", metavar="WINDOW,AFTER",
                    help="SIMPLE.stateAveraging: window and after (0,0 = off)")
    ap.add_argument("--newton-krylov", default="0,100,0", metavar="KRYLOV,EVERY,AFTER",
                    help="SIMPLE.newtonKrylov: GMRES vectors, every, after (0,... = off)")
    ap.add_argument("--volume-stress", action="store_true", help="solid.volumeStress yes (2 eta d)")
    ap.add_argument("--keep", type=Path, help="run in this folder (kept) instead of a temporary one")
    ap.add_argument("--case", type=Path, action="append", help="tabulate a case already run (repeatable)")
    a = ap.parse_args()
    window, _, after = a.averaging.partition(",")
    out = {}
    if a.case:
        for case in a.case:
            out[str(case)] = stage_rows(case)
            print_table(case, out[str(case)])
    else:
        nk = tuple(int(v) for v in a.newton_krylov.split(","))
        if len(nk) != 3:
            raise SystemExit("benchmark: --newton-krylov: give KRYLOV,EVERY,AFTER, e.g. 60,100,4000")
        with tempfile.TemporaryDirectory(prefix="foamgran-case3-stages-") as t:
            case = (a.keep or Path(t)) / f"stages_{a.grid}"
            case.parent.mkdir(parents=True, exist_ok=True)
            set_up(case, a.grid, a.factor, a.cap, a.viscous, a.regularisation, a.last_stage_relaxed,
                   (int(window), int(after or 0)), nk, a.volume_stress, a.viscous_stages)
            run_case(case, show_progress=sys.stderr.isatty())
            out[a.grid] = stage_rows(case)
            print_table(case, out[a.grid])
    if a.json:
        a.json.write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
