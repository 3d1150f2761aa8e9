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

# of the orderings Debian's sequential MUMPS has, AMF leaves the least fill in the
# 72x164 Jacobian: 18.9 M nonzeros in the factors against AMD's 21.1 M; the
# single-precision LU takes 0.40 s with its analysis against 0.42 s, a solve 17.9 ms
# against 19.4 ms (SCOTCH: 20.1 M, but 0.87 s of analysis). The 72x164 run: 131 s
# against 142 s with AMD
ORDERING = "amf"
PIVOT_TOL = 0.01  # MUMPS's relative threshold for partial pivoting (its default)


def backend() -> str:
    """"mumps" or "superlu": the backend a new LU uses."""
    want = os.environ.get("FOAMGRAN_LU", "").strip().lower()
    if want == "superlu" or _mumps is None:
        return "superlu"
    return "mumps"


class LU:
    """The LU of a square sparse matrix; solve(b) for one right-hand side. A
    singular matrix raises RuntimeError, as splu does. single: MUMPS factors in
    single precision (SuperLU ignores it), for a caller that corrects the solves'
    error itself (a chord iteration). On a 72x164 Jacobian (AMD ordering) the
    factorisation took 0.34 s instead of 0.53 s and a solve 19 ms instead of 27 ms;
    solving for its residual left a relative residual of 8e-5 instead of 2e-13 (for
    a random right-hand side 0.2: some directions are lost, which the caller's
    refinement or iteration must take up)."""

    def __init__(self, A: sp.spmatrix, single: bool = False) -> None:
        self.backend = backend()
        if self.backend == "mumps":
            self._dtype = np.float32 if single else np.float64
            A = sp.coo_matrix(A)
            self._ctx = _mumps.Context()
            self._ctx.factor(sp.coo_matrix((A.data.astype(self._dtype), (A.row, A.col)), shape=A.shape),
                             ordering=ORDERING, pivot_tol=PIVOT_TOL)
        else:
            self._lu = spla.splu(sp.csc_matrix(A))

    def solve(self, b: np.ndarray) -> np.ndarray:
        if self.backend == "mumps":
            x = self._ctx.solve(np.asarray(b, dtype=self._dtype))
            return np.asarray(x, dtype=float).reshape(np.shape(b))
        return self._lu.solve(b)


def solve(A: sp.spmatrix, b: np.ndarray) -> np.ndarray:
    """A^-1 b by one factorisation; NaN where A is singular (as scipy's spsolve)."""
    try:
        return LU(A).solve(b)
    except RuntimeError:  # a singular matrix: both backends raise it
        return np.full(np.shape(b), np.nan)
