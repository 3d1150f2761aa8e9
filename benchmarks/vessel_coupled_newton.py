"""The coupled Newton prototype (foamgran.coupled) on the vessel: speed and answers.

    .venv/bin/python benchmarks/vessel_coupled_newton.py [--repeat 3] [--grids 18x41,36x82,72x164]

Case 2 (viscous chips, inlet P from the EOS) on each grid, median wall time of
the repeats (one core; Python, SciPy's SuperLU), Newton iterations, the scaled
residual reached, per-phase imbalance and P along mid-radius beside the
OpenFOAM solver's (README, vessel_case2_grids.txt). Then case 3 (Mohr-Coulomb,
phi = phi_w = 45 deg, inlet P 5000 Pa) on each grid, the paper's max and the
smooth regularisation: how far the continuation in d0 gets, and P there.
"""

from __future__ import annotations

import argparse
import statistics
import time
import warnings

from foamgran.coupled.newton import solve_continuation
from foamgran.coupled.report import mass_balance, mid_radius_P
from foamgran.vessel.config import load_vessel_config, with_inlet_solid_pressure

DEPTHS = (0.5, 3.0, 6.0, 9.0, 11.5)
# granularTwoPhaseFoam, paper-case2, this version (README table; vessel_case2_grids.txt)
OPENFOAM_CASE2 = {
    "18x41": (1379, 4222, 8492, 13049, 15135),
    "36x82": (1467, 4307, 8695, 13287, 15377),
    "72x164": (1512, 4351, 8790, 13403, 15491),
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--grids", default="18x41,36x82,72x164")
    ap.add_argument("--case3-grids", default="18x41,36x82,72x164")
    args = ap.parse_args()
    warnings.filterwarnings("ignore", category=RuntimeWarning)
    base = load_vessel_config(None, warn=lambda m: None)
    cfg2 = with_inlet_solid_pressure(base, None)
    print("case 2 (viscous), coupled Newton, serial")
    print("| grid | unknowns | Newton iterations | wall time (s), median [min-max] | |R| | solid / liquid imbalance | "
          "P(0.5/3/6/9/11.5 m) Pa | OpenFOAM P | largest difference |")
    print("|---|---|---|---|---|---|---|---|---|")
    for grid in args.grids.split(","):
        nr, nz = (int(v) for v in grid.split("x"))
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            g, eq, x, stages = solve_continuation(cfg2, nr, nz, viscous_nu=1e-3)
            times.append(time.perf_counter() - t0)
        st = stages[-1]
        mb = mass_balance(eq, x)
        P = mid_radius_P(eq, x, DEPTHS, cfg2.height)
        ref = OPENFOAM_CASE2.get(grid)
        diff = max(abs(p / r - 1) for p, r in zip(P, ref, strict=False)) if ref else float("nan")
        print(
            f"| {grid} | {eq.lay.n} | {st.iterations} ({'converged' if st.converged else 'NOT converged'}) | "
            f"{statistics.median(times):.1f} [{min(times):.1f}-{max(times):.1f}] | {st.residual:.1e} | "
            f"{mb['solid_imbalance']:.1e} / {mb['liquid_imbalance']:.1e} | {' / '.join(f'{p:.0f}' for p in P)} | "
            f"{' / '.join(str(r) for r in ref) if ref else '-'} | {100 * diff:.1f} % |",
            flush=True,
        )
    print()
    print("case 3 (Mohr-Coulomb, phi = phi_w = 45 deg, inlet P 5000 Pa), one run each: d0 from 0.1 down by")
    print("factors of 1.1 (Picard steps, r_s >= 0.357 in the first stage, >= 0.2 after; a stage the steps")
    print("do not converge is retried by the implicit-Euler march); P on mid-radius of the last converged stage")
    for grid in args.case3_grids.split(","):
        nr, nz = (int(v) for v in grid.split("x"))
        for smooth in (False, True):
            t0 = time.perf_counter()
            g, eq, x, stages = solve_continuation(base, nr, nz, smooth=smooth, max_iter=80 if nr > 36 else 60)
            done = [s for s in stages if s.converged]
            last = stages[-1]
            its = " / ".join(str(s.iterations) for s in done)
            reached = " / ".join(f"{s.d0:.3g}" for s in done) or "none"
            print(f"  {grid} {'smooth' if smooth else 'max'}: converged d0 = {reached} in {its or '-'} iterations; "
                  + (f"stopped at d0 = {last.d0:.3g} ({last.method}, {last.iterations} iterations, "
                     f"|R| {last.residual:.2e}); " if not last.converged else "reached the final d0; ")
                  + f"{time.perf_counter() - t0:.1f} s", flush=True)
            if done:
                P = mid_radius_P(eq, x, DEPTHS, base.height)
                print(f"    P at d0 = {done[-1].d0:.3g}: {' / '.join(f'{p:.0f}' for p in P)} Pa", flush=True)

if __name__ == "__main__":
    main()
