"""Where the steady case-3 solution goes as d0 falls: pseudo-arclength continuation.

    .venv/bin/python benchmarks/vessel_case3_branch.py [--grids 18x41,36x82]
        [--eta-mean arithmetic|harmonic] [--start natural|first-stage] [--max-steps 400] [--ds-max 5]

paper-case3 (phi = phi_w = 45 deg, inlet P 5000 Pa), coupled equations
(foamgran.coupled), smooth regularisation, with the bulk r_s eta at the corner
nodes as the arithmetic or the harmonic mean of the cells around them. On each
grid: the start (natural: the d0 continuation, factor 1.1 from d0 = 0.1, down to
its last converged stage; first-stage: the d0 = 0.1 stage only), then the branch
through that state followed by its arclength (foamgran.coupled.arclength) towards
d0 = 1e-5. Printed: every turning point of d0, the first cell to go loose and the
d0 there, how far r_s falls in it while d0 barely moves, the smallest d0 the
branch reaches, the wall time, and a table of branch points. Writes the figure
docs/figures/vessel_case3_branch_<mean>.png (d0 along the branch, and the number
of loose cells).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

from foamgran.coupled.arclength import DEPTHS, Branch, follow_branch
from foamgran.coupled.newton import solve_continuation
from foamgran.coupled.report import mass_balance
from foamgran.vessel.config import load_vessel_config

FIGURES = Path(__file__).resolve().parents[1] / "docs" / "figures"


def _progress(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)  # progress on stderr; the table on stdout


def _summary(grid: str, d0_natural: float, br: Branch) -> None:
    pts = br.points
    first = next((j for j, p in enumerate(pts) if p.loose), None)
    print(f"{grid}: d0 continuation's last converged stage {d0_natural:.4g}; branch: {len(pts) - 1} steps, "
          f"{br.seconds:.0f} s, ended: {br.ended}")
    if first is not None:
        p = pts[first]
        cell = p.loose[0]
        # how far that cell's r_s falls before d0 moves by 1 %
        d_end = next((q for q in pts[first:] if abs(q.d0 / p.d0 - 1) > 0.01), pts[-1])
        print(f"  first loose cell {cell} (row from the top, column from the axis) at d0 {p.d0:.5g}; r_s min "
              f"{p.r_s_min:.4f} there, {d_end.r_s_min:.4f} when d0 has moved 1 % (at {d_end.d0:.5g})")
    print(f"  turning points of d0: {', '.join(f'{f:.5g}' for f in br.folds) or 'none'}")
    low = min(pts, key=lambda p: p.d0)
    print(f"  smallest d0 on the branch: {low.d0:.5g}; there {len(low.loose)} loose cells, r_s min {low.r_s_min:.4f}: "
          f"{_cells(low.loose)}")


def _cells(cells: tuple[tuple[int, int], ...]) -> str:
    """Loose cells by row (k from the top): the columns (i from the axis) in each."""
    rows: dict[int, list[int]] = {}
    for k, i in cells:
        rows.setdefault(k, []).append(i)
    return "; ".join(f"row {k}: columns {', '.join(map(str, sorted(c)))}" for k, c in sorted(rows.items())) or "none"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--grids", default="18x41,36x82")
    ap.add_argument("--max-steps", type=int, default=400)
    ap.add_argument("--max-folds", type=int, default=6)
    ap.add_argument("--eta-mean", default="harmonic", choices=("arithmetic", "harmonic"))
    ap.add_argument("--start", default="first-stage", choices=("natural", "first-stage"))
    ap.add_argument("--ds-max", type=float, default=5.0, help="largest arclength step (scaled unknowns)")
    args = ap.parse_args()
    print(f"paper-case3, coupled equations, smooth regularisation, corner eta: {args.eta_mean} mean; start: "
          f"{args.start}; ds_max {args.ds_max:g}")
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    cfg = load_vessel_config(None, warn=lambda m: None)
    branches: dict[str, Branch] = {}
    for grid in args.grids.split(","):
        nr, nz = (int(v) for v in grid.split("x"))
        t0 = time.perf_counter()
        d0_final = 1e-5 if args.start == "natural" else 0.1
        _, eq, x, stages = solve_continuation(cfg, nr, nz, smooth=True, eta_mean=args.eta_mean, d0_final=d0_final,
                                              march_fallback=False, log=_progress)
        t_start = time.perf_counter() - t0
        done = [s for s in stages if s.converged]
        if not done:
            print(f"{grid}: the first stage did not converge; no branch to follow")
            continue
        eq = eq.with_physics(replace(eq.ph, smooth=True))
        br = follow_branch(eq, x, cfg.height, max_steps=args.max_steps, ds_max=args.ds_max, max_folds=args.max_folds,
                           log=_progress)
        branches[grid] = br
        _summary(grid, done[-1].d0, br)
        its = sum(s.iterations for s in done)
        print(f"  wall time: start {t_start:.0f} s ({len(done)} stage(s), {its} Newton iterations) + branch "
              f"{br.seconds:.0f} s"
              f" ({sum(p.iterations for p in br.points)} corrector iterations)")
        if br.ended == "d0 reached":
            e = eq.with_physics(replace(eq.ph, d0=br.points[-1].d0))
            mb = mass_balance(e, br.x)
            print(f"  at d0 = {br.points[-1].d0:g}: |R| {math.sqrt(float(np.mean(e.residual(br.x) ** 2))):.1e}, "
                  f"imbalance solid {mb['solid_imbalance']:.1e} / liquid {mb['liquid_imbalance']:.1e}")
        print(f"| step | d0 (1/s) | r_s min | loose cells | P({' / '.join(f'{d:g}' for d in DEPTHS)} m) Pa |")
        print("|---|---|---|---|---|")
        every = max(1, len(br.points) // 40)
        for j, p in enumerate(br.points):
            prev = br.points[j - 1]
            turned = j and (p.dsdsigma * prev.dsdsigma < 0 or len(p.loose) != len(prev.loose))
            if j % every == 0 or j == len(br.points) - 1 or turned:
                P_mid = " / ".join(f"{q:.0f}" for q in p.P_mid)
                print(f"| {j} | {p.d0:.5g} | {p.r_s_min:.4f} | {len(p.loose)} | {P_mid} |")
    _figure(branches, args.eta_mean)


def _figure(branches: dict[str, Branch], mean: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for grid, br in branches.items():
        steps = range(len(br.points))
        ax1.plot(steps, [p.d0 for p in br.points], label=grid)
        ax2.plot(steps, [len(p.loose) for p in br.points], label=grid)
    ax1.set_ylabel("d0 (1/s)")
    ax1.set_yscale("log")
    ax1.set_title(f"case 3, steady branch by arclength (coupled, smooth; {mean} corner eta)")
    ax1.legend()
    ax2.set_ylabel("loose cells (r_s < 0.356)")
    ax2.set_xlabel("arclength step")
    fig.tight_layout()
    out = FIGURES / f"vessel_case3_branch_{mean}.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"figure: {out.relative_to(FIGURES.parents[1])}")


if __name__ == "__main__":
    main()
