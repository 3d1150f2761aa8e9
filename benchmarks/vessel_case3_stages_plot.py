"""Mean P of the case-3 column against d0, per grid and regularisation, from
the kept continuation stages in vessel_case3_stages.json (written by
vessel_case3_stages.py --json).

    .venv/bin/python benchmarks/vessel_case3_stages_plot.py [--out docs/figures/vessel_case3_d0_stages.png]

A filled marker is a stage that converged; an open one on the axis's lower
edge is where a run stalled (the stage it ended in, not converged).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
# run name in the JSON -> legend (one line per grid and regularisation)
RUNS = {
    "r18f2": "18x41, max, c = 0.1",
    "r36x82": "36x82, max, c = 0.1",
    "r36c0": "36x82, max, c = 0",
    "r18s_last": "18x41, smooth, c = 0, last stage relaxed as the stages",
    "r36s_c0": "36x82, smooth, c = 0.1 to d0 = 0.0125, then 0 (resumed: looser criterion below 0.0125)",
    "r36avg": "36x82, smooth, c = 0.1, window averaging (one run)",
}
SLICE_BALANCE_PA = 180.0  # fully mobilised wall friction (README, slice balance)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path, default=HERE / "vessel_case3_stages.json")
    ap.add_argument("--out", type=Path, default=HERE.parent / "docs" / "figures" / "vessel_case3_d0_stages.png")
    a = ap.parse_args()
    data = {Path(k).name: v for k, v in json.loads(a.json.read_text()).items()}
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for name, label in RUNS.items():
        rows = data[name]
        done = [r for r in rows if "mean_P_below_0_5_m_Pa" in r]
        line, = ax.plot([r["d0_1_s"] for r in done], [r["mean_P_below_0_5_m_Pa"] for r in done],
                        "o-", ms=4, label=label)
        stalled = [r["d0_1_s"] for r in rows if r.get("status") and r.get("status") != "converged"]
        ax.plot(stalled, [100.0] * len(stalled), "o", mfc="none", color=line.get_color(), ms=7)
    ax.axhline(SLICE_BALANCE_PA, color="grey", ls=":", lw=1, label="slice balance, friction fully mobilised")
    ax.set_xscale("log")
    ax.invert_xaxis()
    ax.set_ylim(100, 400)
    ax.set_xlabel("d0 of the continuation stage (1/s)")
    ax.set_ylabel("mean P on mid-radius below 0.5 m (Pa)")
    ax.set_title("paper-case3: converged d0 stages (open: where the run stalled)")
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    a.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
