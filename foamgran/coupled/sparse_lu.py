"""Sparse LU factorisations for the coupled solver: MUMPS where installed, else SuperLU.

The coupled Jacobian is an unsymmetric saddle-point matrix (continuity rows with a
zero diagonal). SciPy's SuperLU (COLAMD ordering) factors the 72x164 one in ~4.5 s
with 42 M nonzeros in L and U; MUMPS (Debian's libmumps-seq with OpenBLAS, through
python-mumps; AMD ordering, threshold pivoting) in ~0.6 s with 22 M, and its
triangular solves take half the time (benchmarks/lu_backends.py). MUMPS is what
scripts/bootstrap.sh installs; SuperLU stays as the fallback, and
FOAMGRAN_LU=superlu selects it (to compare the two).
"""

from __future__ import annotations

import os

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

try:  # python-mumps, built against Debian's libmumps-seq-dev
    import mumps as _mumps
except ImportError:  # pragma: no cover - depends on the machine
    _mumps = None

ORDERING = "amd"  # of the ones Debian's sequential MUMPS has, the least fill here (AMF is within 5 %)
PIVOT_TOL = 0.01  # MUMPS's relative threshold for partial pivoting (its default)


def backend() -> str:
    """"mumps" or "superlu": the backend a new LU uses."""
    want = os.environ.get("FOAMGRAN_LU", "").strip().lower()
    if want == "superlu" or _mumps is None:
        return "superlu"
    return "mumps"


class LU:
    """The LU of a square sparse matrix; solve(b) for one right-hand side. A
    singular matrix raises RuntimeError, as splu does."""

    def __init__(self, A: sp.spmatrix) -> None:
        self.backend = backend()
        if self.backend == "mumps":
            self._ctx = _mumps.Context()
            self._ctx.factor(sp.coo_matrix(A), ordering=ORDERING, pivot_tol=PIVOT_TOL)
        else:
            self._lu = spla.splu(sp.csc_matrix(A))

    def solve(self, b: np.ndarray) -> np.ndarray:
        if self.backend == "mumps":
            return np.asarray(self._ctx.solve(np.asarray(b, dtype=float)), dtype=float).reshape(np.shape(b))
        return self._lu.solve(b)


def solve(A: sp.spmatrix, b: np.ndarray) -> np.ndarray:
    """A^-1 b by one factorisation; NaN where A is singular (as scipy's spsolve)."""
    try:
        return LU(A).solve(b)
    except RuntimeError:  # a singular matrix: both backends raise it
        return np.full(np.shape(b), np.nan)
