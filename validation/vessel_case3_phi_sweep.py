"""The paper's phi sweep (Fig. 9) of paper-case3 on 18x41.

    .venv/bin/python validation/vessel_case3_phi_sweep.py [--phi 10,20,40] [--jobs 2]

Produces docs/results.md#case-3-phi-sweep ("Case 3 phi sweep"): per angle
of internal friction phi (phi_w = phi) whether the run converged, its
iterations, and P on mid-radius at 0.5, 3, 9 and 11.5 m and its mean below
0.5 m, against the paper's Fig. 9. Stored output: vessel_case3_phi_sweep.csv
(the sweep's table as is) and .json (the same rows with the provenance).

The same as `foamgran sweep vessel OUT --vary phi=10,20,40 --set
preset=paper-case3 --set grid=18x41 --set max-iterations=60000` with the
outputs below (phi_w = phi, the preset's d0 continuation), in a temporary
folder; writes the sweep's table to vessel_case3_phi_sweep.csv and .json
beside this file and prints it.
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
from pathlib import Path

from foamgran.bench import write_json
from foamgran.provenance import header_line, provenance
from foamgran.study.study import sweep

HERE = Path(__file__).resolve().parent
OUTPUTS = ["converged", "iterations", "wall_time_s", "P_mean_mid_radius_Pa", "P_mean_below_0.5m_Pa",
           "P_at_0.5m", "P_at_3m", "P_at_9m", "P_at_11.5m", "wall_P_max_Pa", "P_drift_last"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--phi", default="10,20,40")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    prov = provenance()
    print(header_line(prov), flush=True)
    with tempfile.TemporaryDirectory(prefix="foamgran-phi-sweep-") as tmp:
        out = Path(tmp)
        rows = sweep("vessel", out, [f"phi={a.phi}"], ["preset=paper-case3", "grid=18x41", "max-iterations=60000"],
                     OUTPUTS, jobs=a.jobs)
        shutil.copy(out / "sweep.csv", HERE / "vessel_case3_phi_sweep.csv")
    write_json(HERE / "vessel_case3_phi_sweep.json", prov, rows=rows)
    for r in rows:
        print(f"phi {r['phi']:>3}: {r['status']:<13} {r['iterations']} iterations {r['wall_time_s']:.0f} s  "
              f"P(0.5/3/9/11.5 m) {r['P_at_0.5m']:.0f} / {r['P_at_3m']:.0f} / {r['P_at_9m']:.0f} / "
              f"{r['P_at_11.5m']:.0f} Pa  mean below 0.5 m {r['P_mean_below_0.5m_Pa']:.0f} Pa  drift "
              f"{r['P_drift_last']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
