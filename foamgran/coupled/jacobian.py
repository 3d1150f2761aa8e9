"""Sparse Jacobian of the discrete equations by coloured finite differences.

Every local residual row depends only on unknowns within two cells of it (the
Mohr-Coulomb eta of a cell takes its shear rate from the corner nodes, whose
gradients reach one cell further). Unknowns of one kind whose cell indices agree
modulo 5 in both directions therefore never meet in one row: they are perturbed
together, and each row's change is credited to the one unknown of that colour in
its window. The two global unknowns (discharge speed, load multiplier) get a
column each; the two global rows are differentiated by hand.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .equations import Equations, fields
from .grid import INLET, OUTLET

W = 5  # window width: offsets -2 .. +2


class ColouredJacobian:
    def __init__(self, eq: Equations) -> None:
        self.eq = eq
        lay = eq.lay
        self.n = lay.n
        self.n_local = lay.n - 2
        loc = lay.loc[: self.n_local]
        kind = lay.kind[: self.n_local]
        self.kinds = int(kind.max()) + 1
        self.colour = kind * W * W + (loc[:, 0] % W) * W + (loc[:, 1] % W)
        # index of the unknown of kind t at (k, i), -1 if none
        kmax, imax = loc[:, 0].max() + 3, loc[:, 1].max() + 3
        self.at = np.full((self.kinds, kmax + 4, imax + 4), -1, dtype=np.int64)
        self.at[kind, loc[:, 0] + 2, loc[:, 1] + 2] = np.arange(self.n_local)
        self.row_loc = loc  # rows share the unknowns' locations

    def _candidates(self, t: int, ck: int, ci: int) -> np.ndarray:
        """For every local row, the unknown of kind t and colour (ck, ci) in its window."""
        k, i = self.row_loc[:, 0], self.row_loc[:, 1]
        kk = k - 2 + ((ck - (k - 2)) % W)
        ii = i - 2 + ((ci - (i - 2)) % W)
        ok = (kk >= -2) & (ii >= -2) & (kk < self.at.shape[1] - 2) & (ii < self.at.shape[2] - 2)
        out = np.full(len(k), -1, dtype=np.int64)
        out[ok] = self.at[t, kk[ok] + 2, ii[ok] + 2]
        return out

    def __call__(self, x: np.ndarray, r0: np.ndarray | None = None, picard: bool = False) -> sp.csc_matrix:
        """The Jacobian at x; picard: with the rheology's rates frozen at x (eta and the
        wall's eta vary with P but not with the strain rate)."""
        eq, n, nl = self.eq, self.n, self.n_local
        frozen = eq.rates(x) if picard else None
        if r0 is None or frozen is not None:  # the caller's r0 is the unfrozen residual
            r0 = eq.residual(x, frozen)
        h = 1e-7 * np.maximum(np.abs(x), self.typical(x))
        rows, cols, vals = [], [], []
        for t in range(self.kinds):
            for ck in range(W):
                for ci in range(W):
                    c = t * W * W + ck * W + ci
                    sel = np.nonzero(self.colour == c)[0]
                    if sel.size == 0:
                        continue
                    xp = x.copy()
                    xp[sel] += h[sel]
                    dr = eq.residual(xp, frozen) - r0
                    cand = self._candidates(t, ck, ci)
                    m = (cand >= 0) & (dr[:nl] != 0)
                    r_idx = np.nonzero(m)[0]
                    rows.append(r_idx)
                    cols.append(cand[m])
                    vals.append(dr[:nl][m] / h[cand[m]])
        for j in (n - 2, n - 1):  # global columns
            xp = x.copy()
            xp[j] += h[j]
            dr = eq.residual(xp, frozen) - r0
            r_idx = np.nonzero(dr)[0]
            rows.append(r_idx)
            cols.append(np.full(r_idx.size, j))
            vals.append(dr[r_idx] / h[j])
        gr, gc, gv = self._global_rows(x)
        rows.append(gr)
        cols.append(gc)
        vals.append(gv)
        J = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
        return J.tocsc()

    def typical(self, x: np.ndarray) -> np.ndarray:
        lay, ph = self.eq.lay, self.eq.ph
        t = np.empty(self.n)
        scale = {"p": 100.0, "a": 0.01, "usr": ph.u_in, "ufr": ph.u_in, "usy": ph.u_in, "ufy": ph.u_in, "ufo": ph.u_in, "uOut": ph.u_in, "lam": 1e-4}
        for j, name in enumerate(lay.names):
            t[lay.offsets[j] : lay.offsets[j + 1]] = scale[name]
        return t

    def _global_rows(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """d(discharge row)/d a and d(load row)/d a, by hand."""
        eq = self.eq
        g, ph, lay = eq.g, eq.ph, eq.lay
        f = fields(x, lay, ph)
        a = f["a"]
        a_off = lay.offsets[1]
        idx = -np.ones(g.cell.shape, dtype=np.int64)
        idx[lay.cells[:, 0], lay.cells[:, 1]] = np.arange(len(lay.cells)) + a_off
        out_cols = np.nonzero(g.ykind[g.nz] == OUTLET)[0]
        ay = g.area_y
        r1 = np.full(out_cols.size, self.n - 2)
        c1 = idx[g.nz - 1, out_cols]
        v1 = f["uOut"] * ay[out_cols] / eq.q_in
        top = np.nonzero(g.ykind[0] == INLET)[0]
        at = a[0, top]
        dP = ph.dP(at)
        w = ay[top]
        d = -(w * (ph.P(at) + at * dP)) / w.sum() / (ph.a_in * ph.P_in)
        r2 = np.full(top.size, self.n - 1)
        c2 = idx[0, top]
        return np.concatenate([r1, r2]), np.concatenate([c1, c2]), np.concatenate([v1, d])
