"""Ritz values of the outer iteration and where their modes live, from the
Newton-Krylov dumps of a vessel case.

    .venv/bin/python benchmarks/vessel_case3_ritz.py CASE [--time T ...] [--modes N]
        [--figure FILE] [--height 12]

The solver (SIMPLE.newtonKrylov { dump yes; dumpBasis yes; }, serial) writes,
at each Newton-Krylov step, the Arnoldi matrix H of J - I (J the Jacobian
of one outer iteration on the Krylov space) to newtonKrylov_H_<time>.txt
and the Krylov basis per cell to newtonKrylov_V_<time>.txt. The
eigenvalues of H plus 1 are Ritz values of J: |lambda| > 1 is a mode the
plain iteration amplifies, |lambda| just below 1 one it hardly damps. Each
Ritz vector is the basis times an eigenvector of H; its r_s part shows
where the mode lives. This prints, per step, the N largest |lambda| with
the mode's effective number of cells (participation ratio), the share of
its norm in its 10 largest cells and those cells (r, depth); --figure
draws |r_s part| of the N modes of the first step given.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def read_step(case: Path, time: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Arnoldi matrix (k+1) x k, cell centres n x 2, basis n x k x 4 with
    r_s, Us x, Us y, p_rgh per vector) of the step at `time`."""
    H = np.atleast_2d(np.loadtxt(case / f"newtonKrylov_H_{time}.txt"))
    with (case / f"newtonKrylov_V_{time}.txt").open() as f:
        n, k = map(int, f.readline().split())
        data = np.loadtxt(f).reshape(n, 2 + 4 * k)
    return H, data[:, :2], data[:, 2:].reshape(n, k, 4)


def ritz_modes(H: np.ndarray, basis: np.ndarray, count: int) -> list[tuple[complex, np.ndarray]]:
    """The `count` Ritz values of largest modulus (one of each complex pair)
    with the r_s part of their Ritz vectors."""
    k = H.shape[1]
    mu, W = np.linalg.eig(H[:k, :k])
    lam = mu + 1
    out = []
    for i in np.argsort(-np.abs(lam)):
        if lam[i].imag < -1e-12:
            continue
        out.append((complex(lam[i]), basis[:, :, 0] @ W[:, i]))
        if len(out) == count:
            break
    return out


def localisation(mode: np.ndarray) -> tuple[float, float, np.ndarray]:
    """(effective number of cells, share of the norm in the 10 largest cells,
    indices of the cells by decreasing size)."""
    a2 = np.abs(mode) ** 2
    order = np.argsort(-a2)
    return float(a2.sum() ** 2 / (a2**2).sum()), float(np.sqrt(a2[order[:10]].sum() / a2.sum())), order


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", type=Path)
    ap.add_argument("--time", nargs="*", help="steps (default: every step with a basis dump)")
    ap.add_argument("--modes", type=int, default=4)
    ap.add_argument("--figure", type=Path)
    ap.add_argument("--height", type=float, default=12.0, help="vessel height (m): depth = height - y")
    a = ap.parse_args()
    times = a.time or sorted(
        (p.name[len("newtonKrylov_V_"):-4] for p in a.case.glob("newtonKrylov_V_*.txt")), key=float
    )
    if not times:
        print(f"benchmark: no newtonKrylov_V_*.txt in {a.case}: run it with "
              "SIMPLE.newtonKrylov {{ dump yes; dumpBasis yes; }}", file=sys.stderr)
        return 2
    first = None
    for t in times:
        H, xy, basis = read_step(a.case, t)
        modes = ritz_modes(H, basis, a.modes)
        first = first or (t, xy, modes)
        print(f"step at {t}: {H.shape[1]} Krylov vectors, {xy.shape[0]} cells")
        for lam, m in modes:
            cells, share, order = localisation(m)
            where = " ".join(f"({xy[j, 0]:.3f}, {a.height - xy[j, 1]:.2f})" for j in order[:6])
            print(f"  lambda {lam.real:+.5f}{lam.imag:+.5f}i |{abs(lam):.5f}|: {cells:.0f} cells,"
                  f" top 10 {share:.2f}; at (r m, depth m) {where}")
    if a.figure:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        t, xy, modes = first
        fig, axes = plt.subplots(1, len(modes), figsize=(2.6 * len(modes), 4.2), sharey=True)
        for ax, (lam, m) in zip(np.atleast_1d(axes), modes, strict=False):
            v = np.abs(m) / np.abs(m).max()
            sc = ax.tripcolor(xy[:, 0], a.height - xy[:, 1], v, shading="gouraud", cmap="magma_r", vmin=0, vmax=1)
            ax.set_ylim(a.height, a.height - 2.0)
            ax.set_xlabel("r (m)")
            ax.set_title(f"lambda = {lam.real:.4f}{lam.imag:+.4f}i", fontsize=8)
        np.atleast_1d(axes)[0].set_ylabel("depth (m), bottom 2 m")
        fig.colorbar(sc, ax=axes, label="|r_s part of the Ritz vector| (max 1)", shrink=0.8)
        fig.suptitle(f"{a.case.name}: modes of the outer iteration at iteration {t}", fontsize=9)
        fig.savefig(a.figure, dpi=130, bbox_inches="tight")
        print(f"figure: {a.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
