"""The coupled Jacobian's sparse LU: MUMPS against SciPy's SuperLU, per grid.

    OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/lu_backends.py
        [--grids 18x41,36x82,72x164] [--repeat 3] > benchmarks/lu_backends.txt

Produces docs/results.md#lu-backends ("LU backends"): the factorisation and
solve times of MUMPS (double and single precision) and SuperLU per grid;
README.md and foamgran/coupled/sparse_lu.py quote the 72x164 factorisation
times for the coupled solver's choice of MUMPS.

The matrix is the exact (not Picard) Jacobian of paper-case3 (d0 = 0.1, smooth
regularisation, fixed source zones of 0.05 m x 0.3 m for inlets 1 and 2
(foamgran.bench.WIDE_ZONES), the wall cells' shear
without the slip: the set-up whose first stage converges on all three grids)
at its converged d0 = 0.1 state, which the first-stage solve of `foamgran run`
(case_run.solve_first_stage; untimed) finds first: the matrix the branch's
corrector starts from. (At the slice balance's start the Jacobian has half the
nonzeros, and LUs are ~3x cheaper than along the branch.) For each backend of
foamgran.coupled.sparse_lu (MUMPS also in single precision, as the branch's
corrector factors): the factorisation and one solve, median [min-max] of the
repeats, and the relative residual |A x - b| / |b| of the solve (b random).
Run it on one core (OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1).
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

from foamgran.bench import wide_zones_config
from foamgran.coupled import sparse_lu
from foamgran.coupled.case_run import solve_first_stage
from foamgran.coupled.equations import Equations
from foamgran.coupled.grid import vessel_grid
from foamgran.coupled.jacobian import ColouredJacobian
from foamgran.coupled.start import physics_for
from foamgran.provenance import header_line, provenance
from foamgran.vessel.config import load_vessel_config


def jacobian(grid: str, zones: Path):
    cfg = load_vessel_config(zones, warn=lambda m: None)
    nr, nz = (int(v) for v in grid.split("x"))
    ph = replace(physics_for(cfg, 45, 45, 0.1), smooth=True, wall_slip_in_delta=False)
    eq = Equations(vessel_grid(cfg, nr, nz), ph)
    x, res = solve_first_stage(eq, cfg, 45.0, 1000)
    if not res.converged:
        raise SystemExit(f"lu_backends: the {grid} first stage did not converge (|R| {res.residual:.2e})")
    return ColouredJacobian(eq)(x, eq.residual(x), picard=False).tocsc()


def timed(backend: str, A, b: np.ndarray, repeat: int, single: bool = False) -> dict:
    os.environ["FOAMGRAN_LU"] = backend
    fac, sol = [], []
    for _ in range(repeat):
        t = time.perf_counter()
        lu = sparse_lu.LU(A, single)
        fac.append(time.perf_counter() - t)
        t = time.perf_counter()
        x = lu.solve(b)
        sol.append(time.perf_counter() - t)
        del lu
    return {"factor": fac, "solve": sol, "residual": float(np.linalg.norm(A @ x - b) / np.linalg.norm(b))}


def spread(v: list[float]) -> str:
    return f"{statistics.median(v):.3f} [{min(v):.3f}-{max(v):.3f}]"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grids", default="18x41,36x82,72x164")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print(header_line(provenance()), flush=True)
    warnings.simplefilter("ignore", RuntimeWarning)
    if sparse_lu.backend() != "mumps":
        raise SystemExit("lu_backends: python-mumps is not installed (scripts/bootstrap.sh installs it)")
    print(f"coupled Jacobian (paper-case3, zones, without the slip, at the converged d0 = 0.1 state), sparse LU "
          f"(MUMPS ordering {sparse_lu.ORDERING}); median [min-max] of {a.repeat}, "
          f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}, load average {os.getloadavg()[0]:.1f} at the "
          "start")
    print("| grid | unknowns | nonzeros of A | backend | factorisation (s) | solve (s) | relative residual |")
    print("|---|---|---|---|---|---|---|")
    tmp = tempfile.TemporaryDirectory(prefix="foamgran-lu-")
    zones = wide_zones_config(Path(tmp.name) / "zones.toml")
    for grid in a.grids.split(","):
        A = jacobian(grid, zones)
        b = np.random.default_rng(0).standard_normal(A.shape[0])
        for backend, single in (("mumps", False), ("mumps", True), ("superlu", False)):
            t = timed(backend, A, b, a.repeat, single)
            name = f"{backend}, single" if single else backend
            print(f"| {grid} | {A.shape[0]} | {A.nnz} | {name} | {spread(t['factor'])} | {spread(t['solve'])} | "
                  f"{t['residual']:.1e} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
