"""Discrete steady two-fluid equations of the vessel on the MAC grid, as one residual.

The same model as granularTwoPhaseFoam (docs/design.md sections 3.1, 3.3), written so that a Newton
method can solve all of it at once:
  solid momentum   0 = -r_s grad p_rgh - grad(r_s P) + r_s (rho_s - rho_f) g
                       + div(2 r_s eta dev(d_s)) + k' (u_f - u_s)
  liquid momentum  0 = -r_f grad p_rgh + k' (u_s - u_f) + rho_f s (U_in - u_f)
  continuity       div(r_s u_s) = 0,  div(r_f u_f) = s
with P = P(r_s) (Harkonen), eta = P sin(phi) / max(Delta, d0) (Mohr-Coulomb) and the
wall law tau_w = r_s P sin(phi_w) / max(|du_t/dn|, d0) du_t/dn on the chips' walls.
The shear stress lives on the corner nodes, with r_s eta there the harmonic mean
of the cells around the node (Physics.eta_mean), so a loose cell carries none.
Left out against the OpenFOAM solver: both phases' inertia (chips move at mm/s, the
liquor's jets are stopped by the drag within a cell) and the liquid's viscous term
(r_f mu / dr^2 at 72x164 is ~90 kg m^-3 s^-1 against k' of 1e3-5e3: a few % of the
drag where u_f changes from one radial cell to the next, 1e-4 along the axis).

Two global unknowns close the system as the OpenFOAM solver's rules do: the solid
discharge speed uOut (the solid leaving at the outlet is the solid fed at the top)
and a uniform solid-continuity source lam, whose equation is the inlet load (the
cells under the inlet carry, on average, the inflow's bed stress r_s P). lam is 0 at
any solution (the summed solid continuity with the discharge rule says so); it only
gives the level of the bed stress an equation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .grid import INLET, INLET3, INTERIOR, NONE, OUTLET, SCREEN, WALL, Grid, per_grid

G = 9.81


@dataclass(frozen=True)
class Physics:
    phi: float  # rad
    phi_wall: float  # rad
    d0: float  # 1/s
    rho_s: float
    rho_f: float
    eos_C: float
    eos_n: float
    r_loose: float
    darcy: float
    forchheimer: float
    u_in: float  # m/s downward at the top, both phases
    a_in: float  # inflow r_s
    P_in: float  # inflow solid pressure (Pa)
    viscous_nu: float | None = None  # a viscous solid (eta = rho_s nu) instead of Mohr-Coulomb
    wall_law: bool = True  # the friction law on the chips' walls (else no slip with the bulk eta)
    smooth: bool = False  # Delta = sqrt(rate^2 + d0^2) instead of the paper's max(rate, d0)
    # the bulk viscosity r_s eta at a corner node from the cells around it: their
    # harmonic mean (a loose cell, eta = 0, then carries no shear across its
    # corners) or the arithmetic one (it borrows its plastic neighbours' strength)
    eta_mean: str = "harmonic"
    # whether a wall cell's Delta counts the rate at its wall nodes, which there is
    # the slip over half a cell (as the OpenFOAM solver's gradient, with the wall's
    # zero velocity on the wall face, does). Counted, it grows as 1/dr on refinement
    # (at the inlet's corner 0.72 1/s on 36x82, 1.68 on 72x164), so the wall
    # column's eta falls with the cell width and from 45x103 on the first stage
    # stalls there; not counted, the wall cells' Delta is their bulk deformation
    # and the slip is left to the wall law alone
    wall_slip_in_delta: bool = True

    def threshold(self, rate: np.ndarray) -> np.ndarray:
        return np.sqrt(rate * rate + self.d0 * self.d0) if self.smooth else np.maximum(rate, self.d0)

    def P(self, a: np.ndarray) -> np.ndarray:
        return self.eos_C * np.maximum(a - self.r_loose, 0.0) ** self.eos_n

    def dP(self, a: np.ndarray) -> np.ndarray:
        return self.eos_C * self.eos_n * np.maximum(a - self.r_loose, 0.0) ** (self.eos_n - 1)


class Unknowns:
    """Where each unknown and each equation lives, and the vector <-> fields maps."""

    def __init__(self, g: Grid) -> None:
        self.g = g
        self.cells = np.argwhere(g.cell)  # (n, 2) k, i
        self.rfaces = np.argwhere(g.rkind == INTERIOR)
        self.yfaces = np.argwhere(g.ykind == INTERIOR)
        self.ofaces = np.argwhere(g.ykind == OUTLET)
        nc, nrf, nyf, nof = len(self.cells), len(self.rfaces), len(self.yfaces), len(self.ofaces)
        # blocks: p, a (cells); usr, ufr (r faces); usy, ufy (y faces); ufo (outlet); uOut, lam
        sizes = [nc, nc, nrf, nrf, nyf, nyf, nof, 1, 1]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)])
        self.n = int(self.offsets[-1])
        self.names = ["p", "a", "usr", "ufr", "usy", "ufy", "ufo", "uOut", "lam"]
        # location (k, i) of every unknown (globals at -100 so no window holds them)
        loc = np.concatenate(
            [self.cells, self.cells, self.rfaces, self.rfaces, self.yfaces, self.yfaces, self.ofaces,
             [[-100, -100]] * 2]
        )
        self.loc = loc.astype(int)
        self.kind = np.repeat(np.arange(len(sizes)), sizes)
        self.at_cells = Stencil(*self.cells.T)
        self.at_rfaces = Stencil(*self.rfaces.T)
        self.at_yfaces = Stencil(*self.yfaces.T)
        self.at_ofaces = Stencil(*self.ofaces.T)

    def block(self, x: np.ndarray, name: str) -> np.ndarray:
        j = self.names.index(name)
        return x[self.offsets[j] : self.offsets[j + 1]]

    def cell_field(self, v: np.ndarray, fill: float = 0.0) -> np.ndarray:
        out = np.full(self.g.cell.shape, fill)
        self.at_cells.put(out, v)
        return out


class Stencil:
    """Gathers from 2-D arrays at a fixed set of places (k, i) shifted by (dk, di):
    stencil.of(arr, dk, di) is arr[k + dk, i + di]. The flat indices are kept per
    (array width, shift): np.take with them is ~4x faster than indexing with the
    two index arrays, which was a third of a 72x164 residual's time."""

    def __init__(self, k: np.ndarray, i: np.ndarray) -> None:
        self.k, self.i = k, i
        self._flat: dict[tuple[int, int, int], np.ndarray] = {}

    def flat(self, width: int, dk: int = 0, di: int = 0) -> np.ndarray:
        key = (width, dk, di)
        f = self._flat.get(key)
        if f is None:
            f = self._flat[key] = (self.k + dk) * width + (self.i + di)
        return f

    def of(self, arr: np.ndarray, dk: int = 0, di: int = 0) -> np.ndarray:
        return np.take(arr, self.flat(arr.shape[1], dk, di))

    def put(self, arr: np.ndarray, values: np.ndarray) -> None:
        """arr[k, i] = values."""
        np.put(arr, self.flat(arr.shape[1]), values)


def _upwind(u: np.ndarray, a_minus: np.ndarray, a_plus: np.ndarray) -> np.ndarray:
    """Face value from the side the flow comes from (u > 0: from the minus side)."""
    return np.where(u >= 0, a_minus, a_plus)


def fields(x: np.ndarray, lay: Unknowns, ph: Physics) -> dict[str, np.ndarray]:
    """The unknowns spread onto full staggered arrays with the boundary values."""
    g = lay.g
    nz, nr = g.nz, g.nr
    p = lay.cell_field(lay.block(x, "p"))
    a = lay.cell_field(lay.block(x, "a"))
    usr = np.zeros((nz, nr + 1))
    ufr = g.uf_r_fixed.copy()
    lay.at_rfaces.put(usr, lay.block(x, "usr"))
    lay.at_rfaces.put(ufr, lay.block(x, "ufr"))
    usy = np.zeros((nz + 1, nr))
    ufy = g.uf_y_fixed.copy()
    lay.at_yfaces.put(usy, lay.block(x, "usy"))
    lay.at_yfaces.put(ufy, lay.block(x, "ufy"))
    inlet = g.ykind == INLET
    usy[inlet] = -ph.u_in
    ufy[inlet] = -ph.u_in
    u_out = lay.block(x, "uOut")[0]
    usy[g.ykind == OUTLET] = -u_out
    lay.at_ofaces.put(ufy, lay.block(x, "ufo"))
    return {"p": p, "a": a, "usr": usr, "ufr": ufr, "usy": usy, "ufy": ufy, "uOut": u_out,
            "lam": lay.block(x, "lam")[0]}


def volume_fluxes(g: Grid, ph: Physics, f: dict[str, np.ndarray]) -> tuple[np.ndarray, ...]:
    """Each phase's volume flux through every face (per radian, + towards +r and
    +y), with r_s and r_f upwinded; the liquid's through the screens and inlet 3
    is the imposed superficial one. Also returns the r_s above each axial face
    (the bottom row's at the outlet). Shared by the residual and the port flows."""
    nz, nr = g.nz, g.nr
    c = _constants(g)
    a, usr, ufr, usy, ufy = f["a"], f["usr"], f["ufr"], f["usy"], f["ufy"]
    area_r = c.area_r
    ay = g.area_y[None, :]
    a_r_face = np.zeros((nz, nr + 1))
    a_r_face[:, 1:-1] = _upwind(usr[:, 1:-1], a[:, :-1], a[:, 1:])
    rf_r_face = np.zeros((nz, nr + 1))
    rf_r_face[:, 1:-1] = _upwind(ufr[:, 1:-1], 1 - a[:, :-1], 1 - a[:, 1:])
    qs_r = a_r_face * usr * area_r
    qf_r = np.where(c.screen_r, ufr * area_r, rf_r_face * ufr * area_r)
    a_up = np.zeros((nz + 1, nr))
    a_lo = np.zeros((nz + 1, nr))
    a_up[1:] = a
    a_lo[:-1] = a
    a_y_face = _upwind(usy, a_lo, a_up)  # u > 0 (up): from the cell below
    a_y_face[c.inlet_y] = ph.a_in
    a_y_face[c.outlet_y] = a_up[c.outlet_y]
    rf_y_face = _upwind(ufy, 1 - a_lo, 1 - a_up)
    rf_y_face[c.inlet_y] = 1 - ph.a_in
    rf_y_face[c.outlet_y] = 1 - a_up[c.outlet_y]  # the bottom cell's, either way
    qs_y = a_y_face * usy * ay
    qf_y = np.where(c.inlet3_y, ufy * ay, rf_y_face * ufy * ay)
    qs_y = np.where(c.wall_y | c.inlet3_y, 0.0, qs_y)
    qf_y = np.where(c.wall_y, 0.0, qf_y)
    return qs_r, qf_r, qs_y, qf_y, a_up


def _corner_mean(v: np.ndarray, present: np.ndarray, count: np.ndarray, how: str) -> np.ndarray:
    """Mean of v over the (up to four) cells around each node; v and present are
    padded by one cell on every side, count is the number of cells present."""
    if how == "arithmetic":
        w = v
    elif how == "harmonic":
        w = np.where(present > 0, 1.0 / np.maximum(v, 1e-300), 0.0)
    else:
        raise ValueError(f"eta_mean: '{how}' is not a mean; use harmonic or arithmetic")
    s4 = w[:-1, :-1] + w[:-1, 1:] + w[1:, :-1] + w[1:, 1:]
    return s4 / count if how == "arithmetic" else count / np.maximum(s4, 1e-300)


def _cell_mean(v: np.ndarray, node_kind: np.ndarray, with_walls: bool) -> np.ndarray:
    """Mean over each cell's four corner nodes of a node field; with_walls False, over
    the corners that are not wall nodes (a cell with only wall corners gets 0)."""
    if with_walls:
        return 0.25 * (v[:-1, :-1] + v[:-1, 1:] + v[1:, :-1] + v[1:, 1:])
    w = ((node_kind != 2) & (node_kind != -1)).astype(float)
    vw = v * w
    n = w[:-1, :-1] + w[:-1, 1:] + w[1:, :-1] + w[1:, 1:]
    return (vw[:-1, :-1] + vw[:-1, 1:] + vw[1:, :-1] + vw[1:, 1:]) / np.maximum(n, 1.0)


def _node_kinds(g: Grid) -> np.ndarray:
    """0 interior, 1 axis, 2 wall (friction law), 3 inlet or outlet (bulk eta, no slip)."""
    nz, nr = g.nz, g.nr
    c = np.zeros((nz + 2, nr + 2), dtype=bool)
    c[1:-1, 1:-1] = g.cell
    # the four cells around node (kf, i): (kf-1, i-1), (kf-1, i), (kf, i-1), (kf, i)
    ul, ur, ll, lr = c[:-1, :-1], c[:-1, 1:], c[1:, :-1], c[1:, 1:]
    n_cells = ul.astype(int) + ur + ll + lr
    kind = np.where(n_cells == 4, 0, 2)
    kind[:, 0] = 1
    # nodes between two inlet faces (top) or two outlet faces (bottom): bulk eta
    top = np.zeros(nr + 1, dtype=bool)
    top[1:-1] = (g.ykind[0, :-1] == INLET) & (g.ykind[0, 1:] == INLET)
    kind[0][top] = 3
    bot = np.zeros(nr + 1, dtype=bool)
    bot[1:-1] = (g.ykind[nz, :-1] == OUTLET) & (g.ykind[nz, 1:] == OUTLET)
    kind[nz][bot] = 3
    kind[:, 0] = 1
    kind[n_cells == 0] = -1
    return kind


class _GridConstants:
    """What the residual takes from the grid alone, computed once per grid (the
    branch builds an Equations for every d0 it tries): the unknowns' layout, the
    node kinds, the faces' geometry, the masks of the stress gradients."""

    def __init__(self, g: Grid) -> None:
        nz, nr = g.nz, g.nr
        self.lay = lay = Unknowns(g)
        self.node_kind = nk = _node_kinds(g)
        S = lay.at_rfaces
        k, i = S.k, S.i
        self.r_drc = g.rc[i] - g.rc[i - 1]
        self.r_rc, self.r_rc_m, self.r_rf, self.r_dy = g.rc[i], g.rc[i - 1], g.rf[i], g.dy[k]
        Y = lay.at_yfaces
        k, i = Y.k, Y.i
        self.y_dyc = g.yc[k - 1] - g.yc[k]
        self.y_ar, self.y_rf1, self.y_rf = g.area_y[i], g.rf[i + 1], g.rf[i]
        # stresses: d u_r / d y at the nodes from the radial faces above and below,
        # d u_y / d r from the axial faces left and right (where they exist)
        exists_r = g.rkind != NONE
        self.up_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        self.lo_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        self.up_ok[1:] = exists_r
        self.lo_ok[:-1] = exists_r
        self.both = self.up_ok & self.lo_ok
        y_up = np.zeros(nz + 1)
        y_lo = np.zeros(nz + 1)
        y_up[1:] = g.yc
        y_up[0] = g.yf[0]
        y_lo[:-1] = g.yc
        y_lo[-1] = g.yf[-1]
        yf = g.yf[:, None]
        self.dy_both, self.dy_lo, self.dy_up = (y_up - y_lo)[:, None], yf - y_lo[:, None], y_up[:, None] - yf
        # zero only in the node rows whose masks never read them (the bottom's dy_lo,
        # the top's dy_up): 1 there, so that np.where's unused branch has no 0/0
        for d in (self.dy_lo, self.dy_up):
            d[d == 0] = 1.0
        exists_y = g.ykind != NONE
        self.le_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        self.ri_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        self.le_ok[:, 1:] = exists_y
        self.ri_ok[:, :-1] = exists_y
        self.two = self.le_ok & self.ri_ok
        r_le = np.zeros(nr + 1)
        r_ri = np.zeros(nr + 1)
        r_le[1:] = g.rc
        r_ri[:-1] = g.rc
        r_ri[-1] = g.rf[-1]
        rf = g.rf[None, :]
        self.dr_two, self.dr_le, self.dr_ri = (r_ri - r_le)[None, :], rf - r_le[None, :], r_ri[None, :] - rf
        for d in (self.dr_le, self.dr_ri):  # zero only on the axis / the outermost face: as above
            d[d == 0] = 1.0
        self.axis_or_none = (nk == 1) | (nk == -1)
        # the cells around each node (padded by one cell on every side)
        self.cnt = np.zeros((nz + 2, nr + 2))
        self.cnt[1:-1, 1:-1] = g.cell
        cnt = self.cnt
        self.c4 = np.maximum(cnt[:-1, :-1] + cnt[:-1, 1:] + cnt[1:, :-1] + cnt[1:, 1:], 1)
        # volume_fluxes
        self.area_r = g.rf[None, :] * g.dy[:, None]
        self.screen_r = g.rkind == SCREEN
        self.inlet_y, self.outlet_y, self.inlet3_y = g.ykind == INLET, g.ykind == OUTLET, g.ykind == INLET3
        self.wall_y = (g.ykind == WALL) | (g.ykind == NONE)


_CONSTANTS: dict[tuple, tuple[Grid, _GridConstants]] = {}


def _constants(g: Grid) -> _GridConstants:
    return per_grid(_CONSTANTS, g, (), lambda: _GridConstants(g))


class Equations:
    """Residual R(x) of the discrete equations, scaled so that every row is O(1)
    for an O(1) relative error: momentum by r_s (rho_s - rho_f) g at r_s = 0.5,
    continuity by u_in times the cell's axial face area."""

    def __init__(self, g: Grid, ph: Physics) -> None:
        self.g, self.ph = g, ph
        self.c = _constants(g)
        self.lay = self.c.lay
        self.node_kind = self.c.node_kind
        self.f_scale = 0.5 * (ph.rho_s - ph.rho_f) * G
        self.c_scale = ph.u_in * np.where(g.cell, g.area_y[None, :], 1.0)
        self.q_in = ph.a_in * ph.u_in * g.area_y[g.ykind[0] == INLET].sum()

    def with_physics(self, ph: Physics) -> Equations:
        return Equations(self.g, ph)

    # ------------------------------------------------------------------ stresses
    def _eta_cells(self, P: np.ndarray, shear: np.ndarray) -> np.ndarray:
        ph = self.ph
        if ph.viscous_nu is not None:
            return np.full_like(P, ph.rho_s * ph.viscous_nu)
        return P * math.sin(ph.phi) / ph.threshold(shear)

    def stresses(self, f: dict[str, np.ndarray], frozen: dict[str, np.ndarray] | None = None) -> dict[str, np.ndarray]:
        """Stresses of the state f; with `frozen` (shear and wall rate of another state)
        the viscosities take those rates: the Picard linearisation of the rheology."""
        g, ph = self.g, self.ph
        nz, nr = g.nz, g.nr
        a, usr, usy = f["a"], f["usr"], f["usy"]
        P = ph.P(a)
        dr, dy = g.dr, g.dy
        drr = (usr[:, 1:] - usr[:, :-1]) / dr[None, :]
        dtt = 0.5 * (usr[:, 1:] + usr[:, :-1]) / g.rc[None, :]
        dyy = (usy[:-1, :] - usy[1:, :]) / dy[:, None]
        c = self.c
        # d u_r / d y at the nodes (kf, i), from the radial faces above and below
        u_up = np.zeros((nz + 1, nr + 1))
        u_lo = np.zeros((nz + 1, nr + 1))
        u_up[1:] = usr
        u_lo[:-1] = usr
        dury = np.where(
            c.both,
            (u_up - u_lo) / c.dy_both,
            np.where(c.lo_ok, (0.0 - u_lo) / c.dy_lo, np.where(c.up_ok, u_up / c.dy_up, 0.0)),
        )
        # d u_y / d r at the nodes, from the axial faces left and right
        u_le = np.zeros((nz + 1, nr + 1))
        u_ri = np.zeros((nz + 1, nr + 1))
        u_le[:, 1:] = usy
        u_ri[:, :-1] = usy
        duyr = np.where(
            c.two,
            (u_ri - u_le) / c.dr_two,
            np.where(c.le_ok, (0.0 - u_le) / c.dr_le, np.where(c.ri_ok, u_ri / c.dr_ri, 0.0)),
        )
        nk = self.node_kind
        dry = 0.5 * (dury + duyr)
        dry[c.axis_or_none] = 0.0  # axis: symmetry
        dry_c = _cell_mean(dry, nk, ph.wall_slip_in_delta)
        m = (drr + dtt + dyy) / 3.0
        dev2 = (drr - m) ** 2 + (dtt - m) ** 2 + (dyy - m) ** 2 + 2 * dry_c**2
        shear = np.sqrt(2 * dev2 + 1e-30)
        eta = np.where(g.cell, self._eta_cells(P, shear if frozen is None else frozen["shear"]), 0.0)
        etae = a * eta
        # node eta: mean of the cells around (bulk), the wall law at walls
        pad = np.zeros((nz + 2, nr + 2))
        pad[1:-1, 1:-1] = etae
        cnt, c4 = c.cnt, c.c4
        eta_n = _corner_mean(pad, cnt, c4, ph.eta_mean)
        if ph.wall_law:
            pp = np.zeros((nz + 2, nr + 2))
            pp[1:-1, 1:-1] = a * P
            aP_w = (pp[:-1, :-1] + pp[:-1, 1:] + pp[1:, :-1] + pp[1:, 1:]) / c4
            rate = np.abs(2 * dry) if frozen is None else frozen["rate"]
            eta_w = aP_w * math.sin(ph.phi_wall) / ph.threshold(rate)
            eta_n = np.where(nk == 2, eta_w, eta_n)
        tau_ry = 2 * eta_n * dry
        return {
            "P": P,
            "eta": eta,
            "shear": shear,
            "trr": 2 * etae * (drr - m),
            "ttt": 2 * etae * (dtt - m),
            "tyy": 2 * etae * (dyy - m),
            "try": tau_ry,
            "rate": np.abs(2 * dry),
        }

    # ------------------------------------------------------------------ residual
    def rates(self, x: np.ndarray) -> dict[str, np.ndarray]:
        st = self.stresses(fields(x, self.lay, self.ph))
        return {"shear": st["shear"], "rate": st["rate"]}

    def residual(self, x: np.ndarray, frozen: dict[str, np.ndarray] | None = None,
                 stresses: dict[str, np.ndarray] | None = None) -> np.ndarray:
        """R(x); frozen: the rates of the Picard linearisation (stresses()).
        stresses: those of a state with the same r_s and solid velocities (they
        depend on nothing else), instead of computing them again (a Jacobian's
        columns of p and the liquid velocities)."""
        g, ph, lay = self.g, self.ph, self.lay
        f = fields(x, lay, ph)
        st = self.stresses(f, frozen) if stresses is None else stresses
        p, a, usr, ufr, usy, ufy = f["p"], f["a"], f["usr"], f["ufr"], f["usy"], f["ufy"]
        P = st["P"]
        Pi = a * P
        drel_y = ufy - usy
        drel_r = ufr - usr
        # --- radial faces (k, i), i = 1 .. NR-1 between (k, i-1) and (k, i)
        c = self.c
        S = lay.at_rfaces
        drc = c.r_drc
        af = 0.5 * (S.of(a, 0, -1) + S.of(a))
        dp = (S.of(p) - S.of(p, 0, -1)) / drc
        dPi = (S.of(Pi) - S.of(Pi, 0, -1)) / drc
        dvy = 0.25 * (S.of(drel_y, 0, -1) + S.of(drel_y, 1, -1) + S.of(drel_y) + S.of(drel_y, 1, 0))
        drel = S.of(drel_r)
        dv = np.sqrt(drel**2 + dvy**2 + 1e-30)
        K = ph.darcy * af**2 / (1 - af) + ph.forchheimer * af * dv
        trr, ttt, tyy, tr_ = st["trr"], st["ttt"], st["tyy"], st["try"]
        Fr = (
            (c.r_rc * S.of(trr) - c.r_rc_m * S.of(trr, 0, -1)) / (c.r_rf * drc)
            + (S.of(tr_) - S.of(tr_, 1, 0)) / c.r_dy
            - 0.5 * (S.of(ttt, 0, -1) + S.of(ttt)) / c.r_rf
        )
        src = g.source * ph.rho_f
        sf = 0.5 * (S.of(src, 0, -1) + S.of(src))
        r_usr = -af * dp - dPi + Fr + K * drel
        r_ufr = -(1 - af) * dp - K * drel - sf * S.of(ufr)
        # --- axial faces (kf, i) between (kf-1, i) above and (kf, i) below
        S = lay.at_yfaces
        dyc = c.y_dyc
        af = 0.5 * (S.of(a, -1, 0) + S.of(a))
        dp = (S.of(p, -1, 0) - S.of(p)) / dyc
        dPi = (S.of(Pi, -1, 0) - S.of(Pi)) / dyc
        dvr = 0.25 * (S.of(drel_r, -1, 0) + S.of(drel_r, -1, 1) + S.of(drel_r) + S.of(drel_r, 0, 1))
        drel = S.of(drel_y)
        dv = np.sqrt(drel**2 + dvr**2 + 1e-30)
        K = ph.darcy * af**2 / (1 - af) + ph.forchheimer * af * dv
        Fy = (c.y_rf1 * S.of(tr_, 0, 1) - c.y_rf * S.of(tr_)) / c.y_ar + (S.of(tyy, -1, 0) - S.of(tyy)) / dyc
        sv = src * g.source_v
        sf = 0.5 * (S.of(src, -1, 0) + S.of(src))
        svf = 0.5 * (S.of(sv, -1, 0) + S.of(sv))
        r_usy = -af * dp - dPi - af * (ph.rho_s - ph.rho_f) * G + Fy + K * drel
        r_ufy = -(1 - af) * dp - K * drel + (-svf - sf * S.of(ufy))
        # --- outlet faces: liquid momentum over the half cell, p_rgh = 0 on the face
        k, i = lay.ofaces[:, 0], lay.ofaces[:, 1]
        kc = k - 1
        ac = a[kc, i]
        dyh = g.yc[kc] - g.yf[k]
        dvr = 0.5 * (drel_r[kc, i] + drel_r[kc, i + 1])
        dv = np.sqrt(drel_y[k, i] ** 2 + dvr**2 + 1e-30)
        K = ph.darcy * ac**2 / (1 - ac) + ph.forchheimer * ac * dv
        r_ufo = -(1 - ac) * (p[kc, i] - 0.0) / dyh - K * drel_y[k, i]
        # --- continuity in every cell (fluxes out, per radian)
        qs_r, qf_r, qs_y, qf_y, a_up = volume_fluxes(g, ph, f)
        ay = g.area_y[None, :]
        vol = g.volume
        cont_s = (qs_r[:, 1:] - qs_r[:, :-1]) + (qs_y[:-1] - qs_y[1:]) + f["lam"] * vol
        cont_f = (qf_r[:, 1:] - qf_r[:, :-1]) + (qf_y[:-1] - qf_y[1:]) - g.source * vol
        C = lay.at_cells
        cs = C.of(self.c_scale)
        # --- globals
        out = g.ykind == OUTLET
        q_out = (a_up[out] * f["uOut"] * np.broadcast_to(ay, out.shape)[out]).sum()
        r_disch = (q_out - self.q_in) / self.q_in
        top = g.ykind[0] == INLET
        at = a[0, top]
        w = g.area_y[top]
        r_load = (w * (ph.a_in * ph.P_in - at * P[0, top])).sum() / w.sum() / (ph.a_in * ph.P_in)
        fs = self.f_scale
        return np.concatenate(
            [
                C.of(cont_f) / cs,  # rows at the p unknowns
                C.of(cont_s) / cs,  # rows at the a unknowns
                r_usr / fs,
                r_ufr / fs,
                r_usy / fs,
                r_ufy / fs,
                r_ufo / fs,
                [r_disch],
                [r_load],
            ]
        )
