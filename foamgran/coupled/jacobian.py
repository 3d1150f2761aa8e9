"""Sparse Jacobian of the discrete equations by coloured finite differences.

Every local residual row depends only on unknowns in a window of index offsets
from it, per kind (WINDOW). The solid velocities reach two cells: the
Mohr-Coulomb eta of a cell takes its shear rate from the corner nodes, whose
gradients reach one cell further; but not two both ways: a radial solid
velocity sits from 2 below to 2 above the rows it enters and from 1 to their
left to 2 to their right (column offsets -2..2 in k, -1..2 in i; the axial one
the transpose). r_s reaches one cell both ways (P, the upwind fluxes, the
corner means), and so do the solid velocities with the rates frozen (Picard).
p and the liquid velocities enter only the faces and cells beside them:
windows two wide each way (p: -1..0 in k and i; the radial liquid velocity -1..0
in k, 0..1 in i; the axial and outlet ones 0..1 in k, -1..0 in i). Unknowns of
one kind whose indices agree modulo the window's widths never meet in one
row: they are perturbed together, and each row's change is credited to the one
unknown of that colour in its window. That is 5 x 4 = 20 colours for each
solid velocity, 9 for r_s and 4 for each of the others: 65 residuals for an
exact Jacobian and 43 for a Picard one (3 x 3 windows, 5 x 5 for the solid
velocities, took 95 and 63; 5 x 5 for every kind 175). The test compares with
column-by-column differences. The two global unknowns (discharge speed, load
multiplier) get a column each; the two global rows are differentiated by hand.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .equations import Equations, fields
from .grid import INLET, OUTLET, per_grid

Window = tuple[tuple[int, int], tuple[int, int]]  # (lowest, highest) column offset from a row in k, in i
_ONE: Window = ((-1, 1), (-1, 1))
# measured column by column on 12x24 states of both case files, with and without
# the slip in the wall cells' Delta (exact: d0 = 1e-5, smooth threshold; Picard:
# d0 = 0.1); the test checks them, and that each is as narrow as it can be
_LIQUID = {"p": ((-1, 0), (-1, 0)), "ufr": ((-1, 0), (0, 1)), "ufy": ((0, 1), (-1, 0)), "ufo": ((0, 1), (-1, 0))}
WINDOW: dict[str, Window] = {"a": _ONE, "usr": ((-2, 2), (-1, 2)), "usy": ((-1, 2), (-2, 2))} | _LIQUID
# the rates frozen: the solid velocities reach one cell
WINDOW_PICARD: dict[str, Window] = {"a": _ONE, "usr": _ONE, "usy": _ONE} | _LIQUID
PAD = 2  # the largest offset of any window


def _widths(win: Window) -> tuple[int, int]:
    (lk, hk), (li, hi) = win
    return hk - lk + 1, hi - li + 1
_COLOURS: dict[tuple, tuple] = {}  # grid.per_grid's store of ColouredJacobian._colours lists


class ColouredJacobian:
    def __init__(self, eq: Equations, reach: dict[str, int] | None = None) -> None:
        """reach: cells each kind reaches in both directions, for both the exact and
        the Picard Jacobian, instead of WINDOW (a test's wider or narrower window)."""
        self.eq = eq
        lay = eq.lay
        self.n = lay.n
        self.n_local = lay.n - 2
        loc = lay.loc[: self.n_local]
        self.kind = lay.kind[: self.n_local]
        self.kinds = int(self.kind.max()) + 1
        self.reach = reach
        # index of the unknown of kind t at (k, i), -1 if none
        kmax, imax = loc[:, 0].max() + 1, loc[:, 1].max() + 1
        self.at = np.full((self.kinds, kmax + 2 * PAD, imax + 2 * PAD), -1, dtype=np.int64)
        self.at[self.kind, loc[:, 0] + PAD, loc[:, 1] + PAD] = np.arange(self.n_local)
        self.row_loc = loc  # rows share the unknowns' locations
        self._stress_free = {lay.names.index(k) for k in ("p", "ufr", "ufy", "ufo")}

    def _windows(self, picard: bool) -> list[Window]:
        """Each kind's window of column offsets from a row."""
        names = self.eq.lay.names[: self.kinds]
        if self.reach:
            return [((-self.reach[k], self.reach[k]), (-self.reach[k], self.reach[k])) for k in names]
        table = WINDOW_PICARD if picard else WINDOW
        return [table[k] for k in names]

    def _candidates(self, t: int, win: Window, ck: int, ci: int) -> np.ndarray:
        """For every local row, the unknown of kind t and colour (ck, ci) in its window."""
        (lk, _), (li, _) = win
        wk, wi = _widths(win)
        k, i = self.row_loc[:, 0], self.row_loc[:, 1]
        kk = k + lk + ((ck - (k + lk)) % wk)
        ii = i + li + ((ci - (i + li)) % wi)
        ok = (kk >= -PAD) & (ii >= -PAD) & (kk < self.at.shape[1] - PAD) & (ii < self.at.shape[2] - PAD)
        out = np.full(len(k), -1, dtype=np.int64)
        out[ok] = self.at[t, kk[ok] + PAD, ii[ok] + PAD]
        return out

    def _colours(self, picard: bool) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Per colour: the unknowns perturbed together, the rows that have one of them
        in their window, and which one. Kept per grid (the branch builds a
        ColouredJacobian for every Jacobian; its grid stays)."""
        windows = self._windows(picard)
        return per_grid(_COLOURS, self.eq.g, tuple(windows), lambda: self._build_colours(windows))

    def _build_colours(self, windows: list[Window]) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        loc, out = self.row_loc, []
        for t, win in enumerate(windows):
            of_kind = self.kind == t
            wk, wi = _widths(win)
            for ck in range(wk):
                for ci in range(wi):
                    sel = np.nonzero(of_kind & (loc[:, 0] % wk == ck) & (loc[:, 1] % wi == ci))[0]
                    if sel.size == 0:
                        continue
                    cand = self._candidates(t, win, ck, ci)
                    r_cand = np.nonzero(cand >= 0)[0]
                    out.append((sel, r_cand, cand[r_cand]))
        return out

    def __call__(self, x: np.ndarray, r0: np.ndarray | None = None, picard: bool = False) -> sp.csc_matrix:
        """The Jacobian at x; picard: with the rheology's rates frozen at x (eta and the
        wall's eta vary with P but not with the strain rate)."""
        eq, n = self.eq, self.n
        frozen = eq.rates(x) if picard else None
        if r0 is None or frozen is not None:  # the caller's r0 is the unfrozen residual
            r0 = eq.residual(x, frozen)
        h = 1e-7 * np.maximum(np.abs(x), self.typical(x))
        # the stresses depend on r_s and the solid velocities alone: a colour of p
        # or of a liquid velocity reuses x's (16 of the 65 residuals, 16 of 43 Picard)
        base = eq.stresses(fields(x, eq.lay, eq.ph), frozen)
        rows, cols, vals = [], [], []
        for sel, r_cand, cand in self._colours(picard):
            xp = x.copy()
            xp[sel] += h[sel]
            st = base if self.kind[sel[0]] in self._stress_free else None
            dr = (eq.residual(xp, frozen, st) - r0)[r_cand]
            m = dr != 0
            rows.append(r_cand[m])
            cols.append(cand[m])
            vals.append(dr[m] / h[cand[m]])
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
        scale = {"p": 100.0, "a": 0.01, "usr": ph.u_in, "ufr": ph.u_in, "usy": ph.u_in, "ufy": ph.u_in, "ufo": ph.u_in,
                 "uOut": ph.u_in, "lam": 1e-4}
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
