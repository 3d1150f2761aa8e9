"""The coupled solver's sparse LU (foamgran.coupled.sparse_lu): MUMPS and SuperLU agree."""

from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np
import pytest
import scipy.sparse as sp

from foamgran.coupled import sparse_lu
from foamgran.coupled.equations import Equations
from foamgran.coupled.grid import vessel_grid
from foamgran.coupled.jacobian import ColouredJacobian
from foamgran.coupled.start import initial_state, physics_for
from foamgran.vessel.config import load_vessel_config


@pytest.fixture(scope="module")
def jacobian() -> sp.csc_matrix:
    """The exact 18x41 paper-case3 Jacobian at the slice balance's start."""
    cfg = load_vessel_config(None, warn=lambda m: None)
    eq = Equations(vessel_grid(cfg, 18, 41), replace(physics_for(cfg, 45, 45, 0.1), smooth=True))
    x = initial_state(eq, cfg, 45.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return ColouredJacobian(eq)(x, eq.residual(x), picard=False).tocsc()


try:
    import mumps  # noqa: F401  (python-mumps)

    HAVE_MUMPS = True
except ImportError:
    HAVE_MUMPS = False
# scripts/bootstrap.sh builds python-mumps against Debian's libmumps-seq-dev;
# without it every coupled LU falls back to SuperLU, ~7x slower on 72x164
needs_mumps = pytest.mark.skipif(not HAVE_MUMPS, reason="python-mumps not installed: run ./scripts/bootstrap.sh")


@needs_mumps
def test_mumps_is_the_backend_where_installed():
    assert sparse_lu.backend() == "mumps"


@needs_mumps
def test_backends_solve_the_same_system(jacobian, monkeypatch):
    b = np.random.default_rng(1).standard_normal(jacobian.shape[0])
    monkeypatch.setenv("FOAMGRAN_LU", "superlu")
    lu = sparse_lu.LU(jacobian)
    assert lu.backend == "superlu"
    x_superlu = lu.solve(b)
    monkeypatch.delenv("FOAMGRAN_LU")
    lu = sparse_lu.LU(jacobian)
    assert lu.backend == "mumps"
    x_mumps = lu.solve(b)
    # both are backward stable to far below Newton's needs on this matrix
    for x in (x_superlu, x_mumps):
        assert np.linalg.norm(jacobian @ x - b) <= 1e-9 * np.linalg.norm(b)
    assert np.linalg.norm(x_mumps - x_superlu) <= 1e-7 * np.linalg.norm(x_superlu)


def test_singular_matrix(monkeypatch):
    # a zero row: the factorisation raises as splu does, and solve() gives NaN as spsolve
    A = sp.csc_matrix(np.array([[1.0, 2.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 3.0]]))
    for backend in ("mumps", "superlu") if HAVE_MUMPS else ("superlu",):
        monkeypatch.setenv("FOAMGRAN_LU", backend)
        with pytest.raises(RuntimeError):
            sparse_lu.LU(A)
        assert np.isnan(sparse_lu.solve(A, np.ones(3))).all()


def test_single_precision_factors_solve_to_single_precision(jacobian):
    # the arclength corrector's LUs are single precision (arclength.SINGLE): a chord
    # step is approximate anyway. Solving this Jacobian for a random right-hand side
    # leaves ~5e-3 of it (double: 1e-11), a measure of what the corrector's
    # refinement or iteration has to take up
    b = np.random.default_rng(1).standard_normal(jacobian.shape[0])
    res = {}
    for single in (False, True):
        x = sparse_lu.LU(jacobian, single).solve(b)
        assert x.dtype == np.float64
        res[single] = np.linalg.norm(jacobian @ x - b) / np.linalg.norm(b)
    assert res[False] <= 1e-9
    assert 1e-7 < res[True] <= 2e-2  # single precision: not the double's 1e-11, and still a usable step
