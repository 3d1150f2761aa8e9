"""The paper's phi sweep (Fig. 9) of paper-case3 on 18x41: the table README quotes.

    .venv/bin/python benchmarks/vessel_case3_phi_sweep.py [--from SWEEPDIR] [--phi 10,20,40] [--jobs 2]

Runs `foamgran sweep vessel` (phi_w = phi, the preset's d0 continuation,
60000-iteration cap) unless --from names a finished sweep's folder, then
adds to the sweep's table what `sweep --output` does not give: the mean P
on mid-radius below 0.5 m (below the inlet load's decay) and the solver's
last drift report. Writes vessel_case3_phi_sweep.csv and .json beside
this file and prints the table.
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
OUTPUTS = ("converged", "iterations", "wall_time_s", "P_mean_mid_radius_Pa", "P_at_0.5m", "P_at_3m", "P_at_9m", "P_at_11.5m", "wall_P_max_Pa")


def run_sweep(out: Path, phis: str, jobs: int) -> None:
    cli = Path(sys.executable).with_name("foamgran")
    cmd = [str(cli), "sweep", "vessel", str(out), "--vary", f"phi={phis}", "--set", "preset=paper-case3",
           "--set", "grid=18x41", "--set", "max-iterations=60000", "--jobs", str(jobs)]
    for o in OUTPUTS:
        cmd += ["--output", o]
    subprocess.run(cmd, check=False)  # exit 1 when a case does not converge: the table says so


def row_with_extras(row: dict, case_dir: Path) -> dict:
    """The sweep's row plus mean P below 0.5 m on mid-radius and the last drift report."""
    s = json.loads((case_dir / "post" / "summary.json").read_text())
    depth, P = np.array(s["axial"]["depth_m"]), np.array(s["axial"]["P_Pa"])
    drift = s.get("drift") or {}
    return row | {"P_mean_below_0.5m_Pa": float(P[depth > 0.5].mean()), "drift_P_last_1000": drift.get("value")}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--from", dest="src", type=Path, help="a finished sweep's OUTDIR (else run one)")
    ap.add_argument("--phi", default="10,20,40")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="foamgran-phi-sweep-") as tmp:
        src = a.src or Path(tmp) / "sweep"
        if a.src is None:
            run_sweep(src, a.phi, a.jobs)
        rows = [row_with_extras(r, src / "cases" / r["case"]) for r in json.loads((src / "sweep.json").read_text())]
    (HERE / "vessel_case3_phi_sweep.json").write_text(json.dumps(rows, indent=1) + "\n")
    with open(HERE / "vessel_case3_phi_sweep.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(f"phi {r['phi']:>3}: {r['status']:<13} {r['iterations']:>6} iterations {r['wall_time_s']:6.0f} s  "
              f"P(0.5/3/9/11.5 m) {r['P_at_0.5m']:.0f} / {r['P_at_3m']:.0f} / {r['P_at_9m']:.0f} / "
              f"{r['P_at_11.5m']:.0f} Pa  mean below 0.5 m {r['P_mean_below_0.5m_Pa']:.0f} Pa  "
              f"drift {r['drift_P_last_1000']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
