"""Discrete steady two-fluid equations of the vessel on the MAC grid, as one residual.

The same model as granularTwoPhaseFoam (DESIGN 3.1, 3.3), written so that a Newton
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

from .grid import INLET, INLET3, INTERIOR, NONE, OUTLET, SCREEN, WALL, Grid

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
            [self.cells, self.cells, self.rfaces, self.rfaces, self.yfaces, self.yfaces, self.ofaces, [[-100, -100]] * 2]
        )
        self.loc = loc.astype(int)
        self.kind = np.repeat(np.arange(len(sizes)), sizes)

    def block(self, x: np.ndarray, name: str) -> np.ndarray:
        j = self.names.index(name)
        return x[self.offsets[j] : self.offsets[j + 1]]

    def cell_field(self, v: np.ndarray, fill: float = 0.0) -> np.ndarray:
        out = np.full(self.g.cell.shape, fill)
        out[self.cells[:, 0], self.cells[:, 1]] = v
        return out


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
    usr[lay.rfaces[:, 0], lay.rfaces[:, 1]] = lay.block(x, "usr")
    ufr[lay.rfaces[:, 0], lay.rfaces[:, 1]] = lay.block(x, "ufr")
    usy = np.zeros((nz + 1, nr))
    ufy = g.uf_y_fixed.copy()
    usy[lay.yfaces[:, 0], lay.yfaces[:, 1]] = lay.block(x, "usy")
    ufy[lay.yfaces[:, 0], lay.yfaces[:, 1]] = lay.block(x, "ufy")
    inlet = g.ykind == INLET
    usy[inlet] = -ph.u_in
    ufy[inlet] = -ph.u_in
    u_out = lay.block(x, "uOut")[0]
    usy[g.ykind == OUTLET] = -u_out
    ufy[lay.ofaces[:, 0], lay.ofaces[:, 1]] = lay.block(x, "ufo")
    return {"p": p, "a": a, "usr": usr, "ufr": ufr, "usy": usy, "ufy": ufy, "uOut": u_out, "lam": lay.block(x, "lam")[0]}


def volume_fluxes(g: Grid, ph: Physics, f: dict[str, np.ndarray]) -> tuple[np.ndarray, ...]:
    """Each phase's volume flux through every face (per radian, + towards +r and
    +y), with r_s and r_f upwinded; the liquid's through the screens and inlet 3
    is the imposed superficial one. Also returns the r_s above each axial face
    (the bottom row's at the outlet). Shared by the residual and the port flows."""
    nz, nr = g.nz, g.nr
    a, usr, ufr, usy, ufy = f["a"], f["usr"], f["ufr"], f["usy"], f["ufy"]
    area_r = g.rf[None, :] * g.dy[:, None]
    ay = g.area_y[None, :]
    a_r_face = np.zeros((nz, nr + 1))
    a_r_face[:, 1:-1] = _upwind(usr[:, 1:-1], a[:, :-1], a[:, 1:])
    rf_r_face = np.zeros((nz, nr + 1))
    rf_r_face[:, 1:-1] = _upwind(ufr[:, 1:-1], 1 - a[:, :-1], 1 - a[:, 1:])
    qs_r = a_r_face * usr * area_r
    qf_r = np.where(g.rkind == SCREEN, ufr * area_r, rf_r_face * ufr * area_r)
    a_up = np.zeros((nz + 1, nr))
    a_lo = np.zeros((nz + 1, nr))
    a_up[1:] = a
    a_lo[:-1] = a
    a_y_face = _upwind(usy, a_lo, a_up)  # u > 0 (up): from the cell below
    a_y_face[g.ykind == INLET] = ph.a_in
    a_y_face[g.ykind == OUTLET] = a_up[g.ykind == OUTLET]
    rf_y_face = _upwind(ufy, 1 - a_lo, 1 - a_up)
    rf_y_face[g.ykind == INLET] = 1 - ph.a_in
    rf_y_face[g.ykind == OUTLET] = 1 - a_up[g.ykind == OUTLET]  # the bottom cell's, either way
    qs_y = a_y_face * usy * ay
    qf_y = np.where(g.ykind == INLET3, ufy * ay, rf_y_face * ufy * ay)
    wall_y = (g.ykind == WALL) | (g.ykind == NONE)
    qs_y = np.where(wall_y | (g.ykind == INLET3), 0.0, qs_y)
    qf_y = np.where(wall_y, 0.0, qf_y)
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


class Equations:
    """Residual R(x) of the discrete equations, scaled so that every row is O(1)
    for an O(1) relative error: momentum by r_s (rho_s - rho_f) g at r_s = 0.5,
    continuity by u_in times the cell's axial face area."""

    def __init__(self, g: Grid, ph: Physics) -> None:
        self.g, self.ph = g, ph
        self.lay = Unknowns(g)
        self.node_kind = _node_kinds(g)
        self.f_scale = 0.5 * (ph.rho_s - ph.rho_f) * G
        self.c_scale = ph.u_in * np.where(g.cell, g.area_y[None, :], 1.0)
        self.q_in = ph.a_in * ph.u_in * g.area_y[g.ykind[0] == INLET].sum()

    def with_physics(self, ph: Physics) -> "Equations":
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
        # d u_r / d y at the nodes (kf, i), from the radial faces above and below
        dury = np.zeros((nz + 1, nr + 1))
        up_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        lo_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        exists_r = g.rkind != NONE
        up_ok[1:] = exists_r
        lo_ok[:-1] = exists_r
        u_up = np.zeros((nz + 1, nr + 1))
        u_lo = np.zeros((nz + 1, nr + 1))
        u_up[1:] = usr
        u_lo[:-1] = usr
        y_up = np.zeros(nz + 1)
        y_lo = np.zeros(nz + 1)
        y_up[1:] = g.yc
        y_up[0] = g.yf[0]
        y_lo[:-1] = g.yc
        y_lo[-1] = g.yf[-1]
        yf = g.yf[:, None]
        both = up_ok & lo_ok
        dury = np.where(
            both,
            (u_up - u_lo) / (y_up - y_lo)[:, None],
            np.where(lo_ok, (0.0 - u_lo) / (yf - y_lo[:, None]), np.where(up_ok, u_up / (y_up[:, None] - yf), 0.0)),
        )
        # d u_y / d r at the nodes, from the axial faces left and right
        exists_y = g.ykind != NONE
        le_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        ri_ok = np.zeros((nz + 1, nr + 1), dtype=bool)
        le_ok[:, 1:] = exists_y
        ri_ok[:, :-1] = exists_y
        u_le = np.zeros((nz + 1, nr + 1))
        u_ri = np.zeros((nz + 1, nr + 1))
        u_le[:, 1:] = usy
        u_ri[:, :-1] = usy
        r_le = np.zeros(nr + 1)
        r_ri = np.zeros(nr + 1)
        r_le[1:] = g.rc
        r_ri[:-1] = g.rc
        r_ri[-1] = g.rf[-1]
        rf = g.rf[None, :]
        two = le_ok & ri_ok
        duyr = np.where(
            two,
            (u_ri - u_le) / (r_ri - r_le)[None, :],
            np.where(le_ok, (0.0 - u_le) / (rf - r_le[None, :]), np.where(ri_ok, u_ri / (r_ri[None, :] - rf), 0.0)),
        )
        nk = self.node_kind
        dry = 0.5 * (dury + duyr)
        dry[nk == 1] = 0.0  # axis: symmetry
        dry[nk == -1] = 0.0
        dry_c = _cell_mean(dry, nk, ph.wall_slip_in_delta)
        m = (drr + dtt + dyy) / 3.0
        dev2 = (drr - m) ** 2 + (dtt - m) ** 2 + (dyy - m) ** 2 + 2 * dry_c**2
        shear = np.sqrt(2 * dev2 + 1e-30)
        eta = np.where(g.cell, self._eta_cells(P, shear if frozen is None else frozen["shear"]), 0.0)
        etae = a * eta
        # node eta: mean of the cells around (bulk), the wall law at walls
        pad = np.zeros((nz + 2, nr + 2))
        pad[1:-1, 1:-1] = etae
        cnt = np.zeros((nz + 2, nr + 2))
        cnt[1:-1, 1:-1] = g.cell
        c4 = np.maximum(cnt[:-1, :-1] + cnt[:-1, 1:] + cnt[1:, :-1] + cnt[1:, 1:], 1)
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

    def residual(self, x: np.ndarray, frozen: dict[str, np.ndarray] | None = None) -> np.ndarray:
        g, ph, lay = self.g, self.ph, self.lay
        nz, nr = g.nz, g.nr
        f = fields(x, lay, ph)
        st = self.stresses(f, frozen)
        p, a, usr, ufr, usy, ufy = f["p"], f["a"], f["usr"], f["ufr"], f["usy"], f["ufy"]
        P = st["P"]
        Pi = a * P
        drel_y = ufy - usy
        drel_r = ufr - usr
        # --- radial faces (k, i), i = 1 .. NR-1 between (k, i-1) and (k, i)
        k, i = lay.rfaces[:, 0], lay.rfaces[:, 1]
        drc = g.rc[i] - g.rc[i - 1]
        af = 0.5 * (a[k, i - 1] + a[k, i])
        dp = (p[k, i] - p[k, i - 1]) / drc
        dPi = (Pi[k, i] - Pi[k, i - 1]) / drc
        dvy = 0.25 * (drel_y[k, i - 1] + drel_y[k + 1, i - 1] + drel_y[k, i] + drel_y[k + 1, i])
        dv = np.sqrt(drel_r[k, i] ** 2 + dvy**2 + 1e-30)
        K = ph.darcy * af**2 / (1 - af) + ph.forchheimer * af * dv
        trr, ttt, tyy, tr_ = st["trr"], st["ttt"], st["tyy"], st["try"]
        Fr = (
            (g.rc[i] * trr[k, i] - g.rc[i - 1] * trr[k, i - 1]) / (g.rf[i] * drc)
            + (tr_[k, i] - tr_[k + 1, i]) / g.dy[k]
            - 0.5 * (ttt[k, i - 1] + ttt[k, i]) / g.rf[i]
        )
        src = g.source * ph.rho_f
        sf = 0.5 * (src[k, i - 1] + src[k, i])
        r_usr = -af * dp - dPi + Fr + K * drel_r[k, i]
        r_ufr = -(1 - af) * dp - K * drel_r[k, i] - sf * ufr[k, i]
        # --- axial faces (kf, i) between (kf-1, i) above and (kf, i) below
        k, i = lay.yfaces[:, 0], lay.yfaces[:, 1]
        dyc = g.yc[k - 1] - g.yc[k]
        af = 0.5 * (a[k - 1, i] + a[k, i])
        dp = (p[k - 1, i] - p[k, i]) / dyc
        dPi = (Pi[k - 1, i] - Pi[k, i]) / dyc
        dvr = 0.25 * (drel_r[k - 1, i] + drel_r[k - 1, i + 1] + drel_r[k, i] + drel_r[k, i + 1])
        dv = np.sqrt(drel_y[k, i] ** 2 + dvr**2 + 1e-30)
        K = ph.darcy * af**2 / (1 - af) + ph.forchheimer * af * dv
        ar = g.area_y[i]
        Fy = (g.rf[i + 1] * tr_[k, i + 1] - g.rf[i] * tr_[k, i]) / ar + (tyy[k - 1, i] - tyy[k, i]) / dyc
        sv = src * g.source_v
        sf = 0.5 * (src[k - 1, i] + src[k, i])
        svf = 0.5 * (sv[k - 1, i] + sv[k, i])
        r_usy = -af * dp - dPi - af * (ph.rho_s - ph.rho_f) * G + Fy + K * drel_y[k, i]
        r_ufy = -(1 - af) * dp - K * drel_y[k, i] + (-svf - sf * ufy[k, i])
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
        kc, ic = lay.cells[:, 0], lay.cells[:, 1]
        cs = self.c_scale[kc, ic]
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
                cont_f[kc, ic] / cs,  # rows at the p unknowns
                cont_s[kc, ic] / cs,  # rows at the a unknowns
                r_usr / fs,
                r_ufr / fs,
                r_usy / fs,
                r_ufy / fs,
                r_ufo / fs,
                [r_disch],
                [r_load],
            ]
        )
