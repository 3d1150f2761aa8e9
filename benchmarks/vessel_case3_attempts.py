"""What paper-case3 (Mohr-Coulomb vessel) does under each solver setting we tried.

    .venv/bin/python benchmarks/vessel_case3_attempts.py [--grid 18x41] [--cap 8000]

Case 3 does not converge with phi = phi_w = 45 deg and d0 = 1e-5 1/s. This
script is the evidence: it runs the preset on a coarse grid with each variant
(solver switches edited into the case files after `setup`), to the iteration
cap, and prints one row per variant: how the run ended, after how many
iterations, the share of cells sitting at the r_s bound (alphaMax), the
largest solid-continuity error of the last iteration, and P on mid-radius.

A row whose r_s sits at the bound with the solid at rest is a jammed state:
the clip at alphaMax removes the solid that keeps coming in, so it is not a
solution of the model even when the iteration stalls in it.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from foamgran.post.dispatch import post_case
from foamgran.runner import run_case
from foamgran.vessel.setup import setup_vessel

ALPHA_MAX = 0.8
DEPTHS = (0.5, 3.0, 6.0, 9.0, 11.5)

# name -> (setup flags, solver switches)
VARIANTS: list[tuple[str, dict, dict]] = [
    ("default", {}, {}),
    ("no transpose stress", {}, {"transposeStress": "no"}),
    ("no transpose, trust region 1e-3", {}, {"transposeStress": "no", "maxDeltaAlpha": "1e-3"}),
    ("phi_w = 0, no transpose, trust region", {"phi_wall": "0"}, {"transposeStress": "no", "maxDeltaAlpha": "1e-3"}),
    ("d0 = 10, no transpose", {"d0": "10"}, {"transposeStress": "no"}),
    ("d0 = 1e2, no transpose", {"d0": "1e2"}, {"transposeStress": "no"}),
    ("d0 = 1e3, no transpose", {"d0": "1e3"}, {"transposeStress": "no"}),
]


def _edit(path: Path, pattern: str, repl: str) -> None:
    text = path.read_text()
    new, n = re.subn(pattern, repl, text, count=1, flags=re.M)
    if n != 1:
        raise SystemExit(f"benchmark: could not edit {path} ({pattern!r})")
    path.write_text(new)


def apply_switches(case: Path, switches: dict, cap: int) -> None:
    _edit(case / "system/controlDict", r"^endTime\s+\S+;", f"endTime         {cap};")
    if "transposeStress" in switches:
        _edit(case / "constant/twoPhaseProperties", r"^(\s*)etaMin(\s+\S+;)",
              rf"\g<1>etaMin\g<2>\n\g<1>transposeStress {switches['transposeStress']};")
    if "maxDeltaAlpha" in switches:
        _edit(case / "system/fvSolution", r"^(\s*)maxDeltaAlpha\s+\S+;", rf"\g<1>maxDeltaAlpha {switches['maxDeltaAlpha']};")


def last_continuity_error(case: Path) -> float:
    lines = [ln for ln in (case / "log.granularTwoPhaseFoam").read_text().splitlines() if ln.startswith("Convergence:")]
    if not lines:
        return float("nan")
    m = re.search(r"continuity solid = (\S+)", lines[-1])
    return float(m.group(1)) if m else float("nan")


def one(tmp: Path, name: str, flags: dict, switches: dict, grid: str, cap: int) -> dict:
    case = tmp / re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")
    setup_vessel(case, preset="paper-case3", grid=grid, force=True, **flags)
    apply_switches(case, switches, cap)
    t0 = time.perf_counter()
    res = run_case(case, show_progress=False)
    row = {"variant": name, "status": res.status, "iterations": res.iterations,
           "wall_time_s": time.perf_counter() - t0, "continuity_error": last_continuity_error(case)}
    if res.status in ("converged", "not_converged"):
        s = post_case(case)
        ax = s["axial"]
        r_s = np.array(ax["r_s"])
        row["at_bound"] = float(np.mean(r_s >= ALPHA_MAX - 1e-6))
        row["P_mid_Pa"] = [float(np.interp(d, ax["depth_m"], ax["P_Pa"])) for d in DEPTHS]
    return row


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grid", default="18x41")
    ap.add_argument("--cap", type=int, default=8000, help="iteration cap per run")
    ap.add_argument("--json", type=Path, help="also write the rows here")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-") as t:
        for name, flags, switches in VARIANTS:
            rows.append(one(Path(t), name, flags, switches, a.grid, a.cap))
            print(f"  done: {name}: {rows[-1]['status']}", file=sys.stderr, flush=True)
    print(f"paper-case3 (phi = phi_w = 45 deg unless stated, d0 = 1e-5 1/s unless stated), grid {a.grid}, cap {a.cap} iterations")
    print("| variant | end | iterations | time s | mid-radius r_s at bound | solid continuity error | "
          + " | ".join(f"P({d:g} m) Pa" for d in DEPTHS) + " |")
    print("|---" * (6 + len(DEPTHS)) + "|")
    for r in rows:
        P = r.get("P_mid_Pa")
        cells = [f"{p:.0f}" for p in P] if P else ["-"] * len(DEPTHS)
        bound = f"{100 * r['at_bound']:.0f} %" if "at_bound" in r else "-"
        print(f"| {r['variant']} | {r['status']} | {r['iterations']} | {r['wall_time_s']:.0f} | {bound} | "
              f"{r['continuity_error']:.2g} | " + " | ".join(cells) + " |")
    if a.json:
        a.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
