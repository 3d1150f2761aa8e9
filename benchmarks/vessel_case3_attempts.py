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

The row "r_s frozen" starts from the slice balance (benchmarks/vessel_slice_balance.py,
the flowing column at P ~ 0.2 kPa) and freezes r_s there (trust region
1e-7): velocities, pore pressure and eta then settle for that packing, and
the row shows the solid speed on mid-radius over the speed solid continuity
needs at that r_s. Above 1 the column slides faster than the chips arrive
and would loosen; below 1 it would pack: the flowing state is an
equilibrium of the model only where the ratio is 1.

The last row is the paper-case3 preset as `foamgran setup` writes it: solid
continuity as a correction of the bed stress (bedStressEqn.H).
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

from foamgran import toolchain
from foamgran.casefiles import run_utility
from foamgran.post.dispatch import post_case
from foamgran.runner import run_case
from foamgran.study.study import mean_P_below
from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args
from foamgran.vessel.slice_balance import liquid_flow_down, slice_profile

ALPHA_MAX = 0.8
DEPTHS = (0.5, 3.0, 6.0, 9.0, 11.5)

# name -> (setup flags, solver switches); the switches replace the preset's
# values (paper-case3: bed-stress correction, r_s relaxation 0.1 and trust
# region 0.01 for 5000 iterations, then 0.3 and 0.05). "transport" is the r_s transport of alphaEqn.H with the numerics
# of case 2 (the solver's defaults).
TRANSPORT = {"bedStressCorrection": "no", "transposeStress": "yes", "alphaRelax": "0.3", "maxDeltaAlpha": "1"}
VARIANTS: list[tuple[str, dict, dict]] = [
    ("transport", {}, TRANSPORT),
    ("transport, no transpose stress", {}, TRANSPORT | {"transposeStress": "no"}),
    ("transport, no transpose, trust region 1e-3", {}, TRANSPORT | {"transposeStress": "no", "maxDeltaAlpha": "1e-3"}),
    ("transport, no transpose, phi_w = 0, trust region 1e-3", {"phi_wall": "0"},
     TRANSPORT | {"transposeStress": "no", "maxDeltaAlpha": "1e-3"}),
    ("transport, no transpose, d0 = 1e2", {"d0": "1e2"}, TRANSPORT | {"transposeStress": "no"}),
    ("transport, no transpose, d0 = 1e3", {"d0": "1e3"}, TRANSPORT | {"transposeStress": "no"}),
    ("r_s frozen at the slice balance", {}, TRANSPORT | {"transposeStress": "no", "maxDeltaAlpha": "1e-7",
                                                         "slice": "45"}),
    ("bed-stress correction, no transpose stress", {}, {"transposeStress": "no"}),
    ("bed-stress correction (the preset)", {}, {}),
]


def edit_file(path: Path, pattern: str, repl: str) -> None:
    text = path.read_text()
    new, n = re.subn(pattern, repl, text, count=1, flags=re.M)
    if n != 1:
        raise SystemExit(f"benchmark: could not edit {path} ({pattern!r})")
    path.write_text(new)


def apply_switches(case: Path, switches: dict, cap: int) -> None:
    edit_file(case / "system/controlDict", r"^endTime\s+\S+;", f"endTime         {cap};")
    where = {
        "transposeStress": ("constant/twoPhaseProperties", r"^(\s*transposeStress\s+)\S+;"),
        "maxDeltaAlpha": ("system/fvSolution", r"^(\s*maxDeltaAlpha\s+)\S+;"),
        "bedStressCorrection": ("system/fvSolution", r"^(\s*bedStressCorrection\s+)\S+;"),
        "alphaRelax": ("system/fvSolution", r"^(\s*alpha\.solid\s+)[0-9.eE+-]+;"),
    }
    for key, value in switches.items():
        if key in where:
            rel, pattern = where[key]
            edit_file(case / rel, pattern, rf"\g<1>{value};")


def _cell_heights(case: Path) -> np.ndarray:
    """y of every cell centre, from writeCellCentres' 0/Cy."""
    text = (case / "0/Cy").read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if not m:
        raise SystemExit("benchmark: unexpected format of 0/Cy")
    return np.array([float(v) for v in text[m.end():].split()[: int(m.group(1))]])


def _set_internal(path: Path, values: list[str], kind: str) -> None:
    body = "\n".join(values)
    text = re.sub(r"internalField\s+uniform[^;]*;",
                  f"internalField   nonuniform List<{kind}> {len(values)}\n(\n{body}\n);", path.read_text(), count=1)
    path.write_text(text)


def start_from_slice_balance(case: Path, phi_wall: float) -> dict:
    """r_s, U.solid and U.liquid of the slice balance in every cell (zone-wise plug)."""
    cfg = load_vessel_config(None, warn=lambda m: None)
    run_utility(["postProcess", "-func", "writeCellCentres", "-time", "0"], case,
                toolchain.run_env(toolchain.require_build()), "log.writeCellCentres")
    depth = cfg.height - _cell_heights(case)
    s = slice_profile(cfg, phi_wall, 5000.0)
    r_s = np.interp(depth, s.depth_m, s.r_s)
    radius = np.array([cfg.zone_at(min(max(d, 1e-9), cfg.height - 1e-9)).radius for d in depth])
    area = np.pi * radius**2
    inl = cfg.ports.inlet
    w_s = float(s.r_s[0]) * inl.velocity * inl.area / (r_s * area)  # solid continuity
    w_f = np.array([liquid_flow_down(cfg, d) for d in depth]) / ((1 - r_s) * area)
    _set_internal(case / "0/alpha.solid", [f"{v:.8g}" for v in r_s], "scalar")
    _set_internal(case / "0/U.solid", [f"(0 {-v:.8g} 0)" for v in w_s], "vector")
    _set_internal(case / "0/U.liquid", [f"(0 {-v:.8g} 0)" for v in w_f], "vector")
    return {"depth": depth, "w_s": w_s}


def last_continuity_error(case: Path) -> float:
    """The OpenFOAM solver's last local solid continuity error (NaN for a coupled
    case, which solves continuity exactly and logs no such line)."""
    log = case / "log.granularTwoPhaseFoam"
    if not log.is_file():
        return float("nan")
    lines = [ln for ln in log.read_text().splitlines() if ln.startswith("Convergence:")]
    if not lines:
        return float("nan")
    m = re.search(r"continuity solid = (\S+)", lines[-1])
    return float(m.group(1)) if m else float("nan")


def run_and_read(case: Path) -> tuple[dict, dict | None]:
    """Run a set-up case: the columns every case-3 benchmark reports (end,
    iterations, wall time, last continuity error, last drift) and the mid-radius
    profiles of its last iterate (None when it diverged or failed)."""
    t0 = time.perf_counter()
    res = run_case(case, show_progress=False)
    row = {"status": res.status, "iterations": res.iterations,
           "wall_time_s": time.perf_counter() - t0, "continuity_error": last_continuity_error(case),
           # max|P - P 1000 iterations before|/max P at the end (solver's drift report)
           "drift_P": res.drift[-1][2] if res.drift else None,
           "stages": res.stages}  # [d0, started after iteration] per continuation stage
    ax = post_case(case)["axial"] if res.status in ("converged", "not_converged") else None
    return row, ax


def one(tmp: Path, name: str, flags: dict, switches: dict, grid: str, cap: int) -> dict:
    case = tmp / re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")
    setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid=grid, **flags), force=True)
    apply_switches(case, switches, cap)
    start = start_from_slice_balance(case, float(switches["slice"])) if "slice" in switches else None
    run, ax = run_and_read(case)
    row = {"variant": name} | run
    if ax is not None:
        r_s = np.array(ax["r_s"])
        row["at_bound"] = float(np.mean(r_s >= ALPHA_MAX - 1e-6))
        row["P_mid_Pa"] = [float(np.interp(d, ax["depth_m"], ax["P_Pa"])) for d in DEPTHS]
        if start is not None:
            order = np.argsort(start["depth"])
            need = np.interp(ax["depth_m"], start["depth"][order], start["w_s"][order])
            ratio = np.array(ax["v_s_m_s"]) / need if "v_s_m_s" in ax else None
            if ratio is not None:
                row["speed_over_continuity"] = [float(np.interp(d, ax["depth_m"], ratio)) for d in DEPTHS]
    return row


def mid_radius_columns(ax: dict | None) -> dict:
    """P on mid-radius at DEPTHS and its mean below 0.5 m; {} without a profile."""
    if ax is None:
        return {}
    depth, P = np.array(ax["depth_m"]), np.array(ax["P_Pa"])
    return {"P_mid_Pa": [float(np.interp(z, depth, P)) for z in DEPTHS],
            "mean_P_below_0_5_m_Pa": mean_P_below(ax, 0.5)}


def case3_arguments(doc: str) -> argparse.ArgumentParser:
    """The options every case-3 benchmark takes: grid, iteration cap, JSON output."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--grid", default="18x41")
    ap.add_argument("--cap", type=int, default=20000, help="iteration cap per run (the preset default)")
    ap.add_argument("--json", type=Path, help="also write the rows here")
    return ap


def main() -> int:
    a = case3_arguments(__doc__).parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-") as t:
        for name, flags, switches in VARIANTS:
            rows.append(one(Path(t), name, flags, switches, a.grid, a.cap))
            print(f"  done: {name}: {rows[-1]['status']}", file=sys.stderr, flush=True)
    print(f"paper-case3 (phi = phi_w = 45 deg unless stated, d0 = 1e-5 1/s unless stated), grid {a.grid}, cap {a.cap} "
          "iterations")
    print("| variant | end | iterations | time s | mid-radius r_s at bound | solid continuity error | "
          + " | ".join(f"P({d:g} m) Pa" for d in DEPTHS) + " |")
    print("|---" * (6 + len(DEPTHS)) + "|")
    ratio_rows = [r for r in rows if "speed_over_continuity" in r]
    for r in rows:
        P = r.get("P_mid_Pa")
        cells = [f"{p:.0f}" for p in P] if P else ["-"] * len(DEPTHS)
        bound = f"{100 * r['at_bound']:.0f} %" if "at_bound" in r else "-"
        print(f"| {r['variant']} | {r['status']} | {r['iterations']} | {r['wall_time_s']:.0f} | {bound} | "
              f"{r['continuity_error']:.2g} | " + " | ".join(cells) + " |")
    for r in ratio_rows:
        print(f"\n{r['variant']}: solid speed on mid-radius / speed solid continuity needs, at "
              + ", ".join(f"{d:g} m: {v:.2f}" for d, v in zip(DEPTHS, r["speed_over_continuity"], strict=False)))
    if a.json:
        a.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
