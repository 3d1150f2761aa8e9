"""The coupled Newton prototype (foamgran.coupled): its Jacobian and case 2 on 18x41.

The tests that solve (a stage, a continuation, a branch) carry the solver marker."""

from __future__ import annotations

import functools
import warnings
from dataclasses import replace
from itertools import pairwise

import numpy as np
import pytest
import scipy.sparse as sp

from foamgran.coupled.arclength import follow_branch
from foamgran.coupled.equations import Equations
from foamgran.coupled.grid import INLET, vessel_grid
from foamgran.coupled.jacobian import ColouredJacobian
from foamgran.coupled.newton import Controls, solve_continuation, solve_stage
from foamgran.coupled.report import continuity_errors, mid_radius_P
from foamgran.coupled.start import initial_state, physics_for
from foamgran.vessel.config import load_vessel_config, with_inlet_solid_pressure
from foamgran.vessel.slice_balance import slice_profile


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        yield


def _cfg():
    return load_vessel_config(None, warn=lambda m: None)


def _assert_continuity(eq: Equations, x: np.ndarray, tol: float = 1e-8) -> None:
    """Each phase's cell-by-cell continuity error (report.continuity_errors, the
    runs' mass_balance.<phase>.continuity) within what a converged state allows.
    The continuity rows of the residual are each cell's net flux over c_scale, so
    for |R| rms <= tol (the solvers' TOL) Cauchy-Schwarz gives sum |net flux| <=
    sqrt(N) tol |c_scale| (3e-6 of the solid inflow on 18x41, measured 3e-9 for
    case 2); the liquid's inflow is the larger. It holds only if the residual's
    uniform solid source lam, which the error leaves out, vanishes (equations.py)."""
    bound = np.sqrt(x.size) * tol * np.linalg.norm(eq.c_scale[eq.g.cell]) / eq.q_in
    err = continuity_errors(eq, x)
    assert err["solid"] < bound and err["liquid"] < bound, (err, bound)


def _first_stage_18x41():
    """paper-case3's converged d0 = 0.1 stage on 18x41, smooth regularisation,
    from the column: (cfg, physics, equations, state)."""
    cfg = _cfg()
    ph = replace(physics_for(cfg, 45, 45, 0.1), smooth=True)
    eq = Equations(vessel_grid(cfg, 18, 41), ph)
    x, res = solve_stage(eq, initial_state(eq, cfg, 45), Controls(1e-8, True, ph.r_loose + 1e-3))
    assert res.converged
    return cfg, ph, eq, x


@functools.cache
def _differences(wall_slip_in_delta: bool, picard: bool, d0: float, smooth: bool):
    """(equations, state, column-by-column differences of the residual) at a
    perturbed 12x24 state (Mohr-Coulomb with the wall law), computed once per
    case: the windows' tests change only the coloured Jacobian."""
    cfg = _cfg()
    ph = replace(physics_for(cfg, 45, 45, d0), wall_slip_in_delta=wall_slip_in_delta, smooth=smooth)
    eq = Equations(vessel_grid(cfg, 12, 24), ph)
    x = initial_state(eq, cfg, 45)
    rng = np.random.default_rng(1)
    kind = eq.lay.kind
    x = x + 1e-4 * rng.standard_normal(x.size) * np.where(kind == 0, 1e5, np.where(kind == 1, 10, 1))
    frozen = eq.rates(x) if picard else None
    r = eq.residual(x, frozen)
    h = 1e-7 * np.maximum(np.abs(x), ColouredJacobian(eq).typical(x))
    D = np.empty((r.size, x.size))
    for j in range(x.size):
        xp = x.copy()
        xp[j] += h[j]
        D[:, j] = (eq.residual(xp, frozen) - r) / h[j]
    x.flags.writeable = D.flags.writeable = False
    return eq, x, D


def _jacobian_and_differences(wall_slip_in_delta: bool, picard: bool, d0: float, smooth: bool):
    """The coloured Jacobian (with jacobian.WINDOW as it is now) and the
    column-by-column differences at _differences' state."""
    eq, x, D = _differences(wall_slip_in_delta, picard, d0, smooth)
    J = ColouredJacobian(eq)(x, eq.residual(x), picard=picard).toarray()
    return J, D


def _row_error(J: np.ndarray, D: np.ndarray) -> float:
    """The largest |J - D| relative to its row's largest |D| (rows differ by 1e5
    in scale: p against r_s rows)."""
    row = np.abs(D).max(axis=1, keepdims=True)
    return float((np.abs(J - D) / np.where(row > 0, row, 1.0)).max())


@pytest.mark.parametrize("wall_slip_in_delta,picard,d0,smooth",
                         [(True, False, 0.1, False), (False, False, 0.1, False), (True, True, 0.1, False),
                          (True, False, 1e-5, True), (False, False, 1e-5, True)])
def test_coloured_jacobian_equals_column_by_column_differences(wall_slip_in_delta, picard, d0, smooth):
    # On a grid wide and tall enough (12x24) that the colouring's windows
    # (jacobian.WINDOW: 5x4 and 4x5 for the solid velocities, 3x3 for r_s, 2x2 for
    # p and the liquid velocities; with the rates frozen 3x3 for the solid ones)
    # repeat, any dependency outside a kind's window
    # would be credited to the wrong unknown and show here (with the wall cells'
    # Delta with and without the slip at the wall, and for the Picard Jacobian).
    # At d0 = 1e-5 with the smooth threshold every cell's eta varies with its rate
    # (with max() at d0 = 0.1 it does not where the rate is below d0)
    J, D = _jacobian_and_differences(wall_slip_in_delta, picard, d0, smooth)
    assert np.abs(J - D).max() <= 1e-9 * np.abs(D).max()
    assert _row_error(J, D) <= 1e-6  # measured 1.8e-7 in every case


@pytest.mark.parametrize("name,window", [("usr", ((-2, 2), (-1, 1))), ("usr", ((-1, 1), (-1, 2))),
                                         ("usy", ((-1, 1), (-2, 2))), ("usy", ((-1, 2), (-1, 1))),
                                         ("a", ((-1, 1), (0, 1))), ("a", ((-1, 0), (-1, 1))),
                                         ("p", ((-1, 0), (0, 0))), ("p", ((0, 0), (-1, 0))),
                                         ("ufr", ((-1, 0), (1, 1))), ("ufr", ((0, 0), (0, 1))),
                                         ("ufy", ((0, 1), (0, 0))), ("ufy", ((1, 1), (-1, 0))),
                                         ("ufo", ((0, 1), (0, 0))), ("ufo", ((1, 1), (-1, 0)))])
def test_a_window_one_cell_narrower_misses_dependencies(name, window, monkeypatch):
    # each kind's window is as narrow as it can be, both ways: one cell less and
    # some row's entries are credited to the wrong unknown (measured: from 9e-5 of
    # the row's largest, ufo's and ufy's radial reach through the Forchheimer
    # term, to 1.0; a right window leaves 1.8e-7)
    from foamgran.coupled import jacobian
    monkeypatch.setitem(jacobian.WINDOW, name, window)
    J, D = _jacobian_and_differences(True, False, 1e-5, True)
    assert _row_error(J, D) > 2e-5


@pytest.mark.solver  # the coupled solver
def test_case2_converges_and_agrees_with_the_openfoam_solver_on_18x41():
    cfg = with_inlet_solid_pressure(_cfg(), None)
    _, eq, x, stages = solve_continuation(cfg, 18, 41, viscous_nu=1e-3)
    st = stages[-1]
    assert st.converged and st.residual <= 1e-8
    assert st.iterations <= 30
    _assert_continuity(eq, x)
    P = mid_radius_P(eq, x, (0.5, 3.0, 6.0, 9.0, 11.5), cfg.height)
    assert all(b > a for a, b in pairwise(P))  # the paper's rise with depth
    # granularTwoPhaseFoam's paper-case2 on 18x41 (README): a different discretisation
    # (collocated, with both phases' inertia and the liquor's viscosity), so not equal;
    # measured 1.5-4.2 % apart
    openfoam = (1379, 4222, 8492, 13049, 15135)
    for p, ref in zip(P, openfoam, strict=True):
        assert abs(p / ref - 1) < 0.05


@pytest.mark.solver  # the coupled solver
def test_case3_first_stage_converges_and_agrees_with_the_openfoam_stage_on_18x41():
    # Mohr-Coulomb, phi = phi_w = 45 deg, inlet P 5000 Pa, d0 = 0.1 (the paper's max
    # regularisation): the first stage of both solvers' continuation
    # (with the arithmetic corner mean of eta, the counterpart of the OpenFOAM
    # preset's linear face interpolation; the harmonic one gives the same column,
    # 216 / 340 / 338 Pa, and 1924 Pa at 0.5 m)
    cfg = _cfg()
    _, eq, x, stages = solve_continuation(cfg, 18, 41, d0_start=0.1, d0_final=0.1, eta_mean="arithmetic")
    st = stages[-1]
    assert st.converged and st.residual <= 1e-8 and st.iterations <= 60
    _assert_continuity(eq, x)
    P = mid_radius_P(eq, x, (0.5, 3.0, 6.0, 9.0, 11.5), cfg.height)
    # granularTwoPhaseFoam's d0 = 0.1 stage on 18x41 (notebook-2026-12:benchmarks/vessel_case3_stages.txt,
    # r18x41): 1549 / 226 / 340 / 327 / 345 Pa. In the column the two discretisations
    # agree within 5 % (measured 4.4, 0.0, 3.4 %); at 0.5 m, inside the inlet load's
    # decay (P falls from ~4.8 kPa in the first row to ~0.2 kPa within a metre), and
    # at 11.5 m, over the outlet, they differ by 13.8 % and 7.8 %
    for p, ref in zip(P[1:4], (226, 340, 327), strict=True):
        assert abs(p / ref - 1) < 0.05
    for p, ref in ((P[0], 1549), (P[4], 345)):
        assert abs(p / ref - 1) < 0.2


@pytest.mark.solver  # the coupled solver
def test_case3_branch_on_18x41_with_the_arithmetic_corner_eta_turns_back_short_of_the_papers_d0():
    # With the arithmetic mean of r_s eta at the corner nodes a loose cell (P = 0)
    # borrows its plastic neighbours' strength there, so it can sit in a plug with
    # no stiffness of its own: the steady branch from the d0 = 0.1 stage (smooth)
    # reaches states with loose cells whose r_s falls towards 0 while d0 hardly
    # moves (a family of states that differ only in how many chips a loose cell
    # holds), and turns back (a fold) far above the paper's d0 = 1e-5: no steady
    # state on it there. The d0 continuation, which cannot pass a fold, stops
    # converging above it. Where the loose cells appear and where the fold lies
    # are this grid's (18x41 measured: the axis cell of the second row at
    # d0 = 0.0596, the fold at 0.0473; README "Where the steady branch goes"), so
    # they are not pinned here.
    cfg = _cfg()
    _, eq, x, stages = solve_continuation(cfg, 18, 41, smooth=True, eta_mean="arithmetic", march_fallback=False)
    assert not stages[-1].converged
    last = [s.d0 for s in stages if s.converged][-1]
    br = follow_branch(eq, x, cfg.height, max_steps=150, max_folds=1)
    assert br.ended == "1 turning points" and len(br.folds) == 1
    fold = br.folds[0]
    assert fold > 10 * 1e-5  # more than a decade above the paper's d0
    assert fold < last < 0.1  # the continuation stopped before the fold
    assert min(p.d0 for p in br.points) > 0.99 * fold  # the fold is the branch's least d0
    first = next(p for p in br.points if p.loose)
    near = [p for p in br.points if abs(p.d0 / first.d0 - 1) < 0.01]
    assert min(p.r_s_min for p in near) < 0.01  # a loose cell's r_s on the way to 0 within 1 % of d0


@pytest.mark.solver  # the coupled solver
def test_case3_reaches_the_papers_d0_on_18x41_with_the_harmonic_corner_eta():
    # With the harmonic mean (the default: a loose cell, eta = 0, carries no shear
    # across its corners) the branch from the d0 = 0.1 stage has no fold and no
    # loose cell down to the paper's d0 = 1e-5 (README "Where the steady branch
    # goes"): the whole discrete system solved to |R| < 1e-8 there
    cfg = _cfg()
    _, eq, x, stages = solve_continuation(cfg, 18, 41, smooth=True, d0_final=0.1)
    assert stages[-1].converged
    br = follow_branch(eq, x, cfg.height, d0_stop=1e-5, max_steps=300, ds_max=5.0)
    assert br.ended == "d0 reached" and br.folds == []
    end = br.points[-1]
    assert end.d0 == pytest.approx(1e-5)
    assert end.loose == () and end.r_s_min > 0.356
    e = eq.with_physics(replace(eq.ph, d0=1e-5))
    assert np.sqrt(np.mean(e.residual(br.x) ** 2)) < 1e-8
    # the chord corrector (a Jacobian LU reused while the residual falls fast) lands
    # on the state a new LU at every corrector iteration lands on, with fewer LUs
    newton = follow_branch(eq, x, cfg.height, d0_stop=1e-5, max_steps=300, ds_max=5.0, chord=False)
    assert newton.ended == "d0 reached" and newton.folds == []
    assert br.factorizations < 0.5 * newton.factorizations
    P_chord, P_newton = np.array(end.P_mid), np.array(newton.points[-1].P_mid)  # at arclength.DEPTHS
    assert np.max(np.abs(P_chord - P_newton)) < 1e-4 * P_newton.max()
    # and the Anderson mixing of the chord steps (the default) to the same state in
    # fewer corrector iterations than plain chord steps
    plain = follow_branch(eq, x, cfg.height, d0_stop=1e-5, max_steps=300, ds_max=5.0, anderson=0)
    assert plain.ended == "d0 reached"
    assert sum(p.iterations for p in br.points) < sum(p.iterations for p in plain.points)
    assert np.max(np.abs(P_chord - np.array(plain.points[-1].P_mid))) < 1e-4 * P_newton.max()
    # the points on the way converged only to 1e-6 (case_run.POINT_TOL; the last
    # one still to 1e-8): the same state in fewer corrector iterations
    tight = follow_branch(eq, x, cfg.height, d0_stop=1e-5, max_steps=300, ds_max=3.0)
    loose = follow_branch(eq, x, cfg.height, d0_stop=1e-5, max_steps=300, ds_max=3.0, point_tol=1e-6)
    assert tight.ended == loose.ended == "d0 reached" and loose.folds == []
    assert sum(p.iterations for p in loose.points) < sum(p.iterations for p in tight.points)
    assert np.sqrt(np.mean(e.residual(loose.x) ** 2)) < 1e-8
    assert np.max(np.abs(P_chord - np.array(loose.points[-1].P_mid))) < 1e-4 * P_newton.max()
    _assert_continuity(e, br.x)
    # the walls carry the column: P below 0.5 m above the fully mobilised slice
    # balance (the 2-D wall shear is at most that) and far below the paper's 5.3 kPa
    depths = tuple(np.linspace(1.0, 11.5, 22))
    P = np.array(mid_radius_P(e, br.x, depths, cfg.height))
    sb = slice_profile(cfg, 45.0, 5000.0)
    slice_mean = float(np.interp(depths, sb.depth_m, sb.P_Pa).mean())
    assert slice_mean < P.mean() < 0.2 * 5.3e3


def test_the_bordered_solve_matches_the_whole_bordered_system_near_a_singular_jacobian():
    # _Factored.bordered eliminates the arclength row by hand (two solves with J's
    # LU); at a fold J is singular. With J a rank-1 change of a regular matrix that
    # leaves it 1e-12 from singular, the bordered system itself is regular and its
    # solution must come out as a direct solve of the whole system gives it (plain
    # bordering, without the refinement, is off by 2e-4 here)
    from foamgran.coupled.arclength import _Factored
    rng = np.random.default_rng(3)
    n = 60
    M = sp.random(n, n, density=0.1, random_state=rng) + sp.eye(n) * 4
    u, w = rng.standard_normal(n), rng.standard_normal(n)
    # J = M - (1 - 1e-12) (M y)(w^T)/(w^T y) with y = M^-1 u: J y = 1e-12 u
    y = np.linalg.solve(M.toarray(), u)
    J = sp.csc_matrix(M.toarray() - (1 - 1e-12) * np.outer(M @ y, w) / (w @ y))
    rs, tz, r = rng.standard_normal(n), rng.standard_normal(n), rng.standard_normal(n)
    ts, c = 0.3, 0.7
    A = np.block([[J.toarray(), rs[:, None]], [tz[None, :], np.array([[ts]])]])
    want = np.linalg.solve(A, -np.concatenate([r, [c]]))
    dz, dss = _Factored(J).bordered(r, rs, tz, ts, c)
    assert np.linalg.norm(np.concatenate([dz, [dss]]) - want) < 1e-10 * np.linalg.norm(want)
    # single-precision factors (the corrector's): the refinement, with the residual
    # in double, takes them to the whole system's residual of 1e-10 |r| it is
    # asked for, and so to the direct solution within cond(A) times that (cond(A)
    # ~6e3 here; measured 1.2e-13 run alone, 3e-10 after the tests before it in
    # the suite, with numpy 2.4.6, scipy 1.17.1 and python-mumps 0.0.4; earlier
    # builds met 1e-10 in the error too)
    lu = _Factored(J, single=True)
    dz, dss = lu.bordered(r, rs, tz, ts, c, rtol=1e-10)
    assert lu.single
    got, rhs = np.concatenate([dz, [dss]]), -np.concatenate([r, [c]])
    res = np.linalg.norm(A @ got - rhs)
    assert res <= 1e-10 * np.linalg.norm(r)
    assert np.linalg.norm(got - want) / np.linalg.norm(want) <= np.linalg.cond(A) * res / np.linalg.norm(rhs)
    # where J's condition number (1e9) is beyond single precision the refinement
    # cannot get there: the same J is factored again in double
    U, _ = np.linalg.qr(rng.standard_normal((n, n)))
    V, _ = np.linalg.qr(rng.standard_normal((n, n)))
    K = sp.csc_matrix(U @ np.diag(np.logspace(0, -9, n)) @ V.T)
    A = np.block([[K.toarray(), rs[:, None]], [tz[None, :], np.array([[ts]])]])
    want = np.linalg.solve(A, -np.concatenate([r, [c]]))
    lu = _Factored(K, single=True)
    dz, dss = lu.bordered(r, rs, tz, ts, c, rtol=1e-8)
    assert not lu.single
    # in double, as good as a backward-stable solve can be: a residual within
    # eps |A| |x| (cond(A) 1.2e10, |x| 8e8: 1.8e-7 |r|; measured 3.1e-8 |r|, a dense
    # LAPACK solve of the whole system 7.1e-9 |r|; earlier builds met 1e-8 |r|)
    got = np.concatenate([dz, [dss]])
    res = np.linalg.norm(A @ got + np.concatenate([r, [c]]))
    assert res <= np.finfo(float).eps * np.linalg.norm(A, 2) * np.linalg.norm(got)
    # and the direct solution within cond(A) eps, a stable solve's forward error (2.7e-6; measured 4.7e-9)
    assert np.linalg.norm(got - want) <= np.linalg.cond(A) * np.finfo(float).eps * np.linalg.norm(want)


@pytest.mark.solver  # the coupled solver
def test_the_landing_goes_on_from_the_nearer_point_where_the_interpolation_fails():
    # _land starts at d0_stop from the secant's interpolation between the last two
    # branch points; where that fails (a 72x164 run: a fresh LU's step made the
    # residual worse) it starts again from the nearer point. Here the far point is
    # unusable (NaN), so only the second start can land, on the state at d0_stop
    import math

    from foamgran.coupled.arclength import _Factored, _jacobian, _land

    cfg, ph, eq, x = _first_stage_18x41()
    scale = ColouredJacobian(eq).typical(x)
    s_prev, s_stop = math.log(0.1), math.log(0.099)
    s_far = s_prev + (s_stop - s_prev) / 0.3  # the interpolation weight is 0.3: the nearer point is x
    lu = _Factored(_jacobian(eq, x, s_prev, scale, eq.residual(x)))
    z, built = _land(eq, lu, x / scale, s_prev, np.full(x.size, np.nan), s_far, s_stop, scale, 1e-8)
    assert z is not None and built >= 1
    e = eq.with_physics(replace(ph, d0=0.099))
    assert np.linalg.norm(e.residual(z * scale)) / math.sqrt(x.size) < 1e-8


@pytest.mark.solver  # the coupled solver
def test_a_slow_chord_newton_takes_a_new_lu_before_it_runs_out_of_iterations(monkeypatch):
    # The landing's chord-Newton keeps an LU while the residual falls by 0.75 an
    # iteration; where that rate cannot reach tol in the iterations left, it takes
    # an LU at the iterate (36x82, pipe-radius zones: both landings went at 0.71
    # and stopped at 1.3e-8 and 5.3e-8 of 1e-8). Here: the LU of the d0 = 0.1
    # state, solving at d0 = 0.05 and 0.03 in 12 iterations.
    import math

    from foamgran.coupled import arclength

    cfg, ph, eq, x = _first_stage_18x41()
    scale = ColouredJacobian(eq).typical(x)
    lu = arclength._Factored(arclength._jacobian(eq, x, math.log(0.1), scale, eq.residual(x)), single=True)
    monkeypatch.setattr(arclength, "MAX_CORRECTOR", 12)
    for d0 in (0.05, 0.03):
        z, built = arclength._chord_newton(eq, lu, x / scale, math.log(d0), scale, 1e-8)
        assert z is not None and built >= 1, d0
        e = eq.with_physics(replace(ph, d0=d0))
        assert np.linalg.norm(e.residual(z * scale)) / math.sqrt(x.size) < 1e-8
    monkeypatch.setattr(arclength, "_too_slow", lambda *a: False)  # the rule before
    for d0 in (0.05, 0.03):
        assert arclength._chord_newton(eq, lu, x / scale, math.log(d0), scale, 1e-8)[0] is None, d0


@pytest.mark.solver  # the coupled solver
def test_picard_steps_handing_over_to_exact_newton_reach_the_same_state_sooner():
    # Picard's tail converges linearly; from |R| < exact_below exact Newton's
    # converges quadratically (foamgran run's first stage: EXACT_BELOW)
    cfg = _cfg()
    ph = replace(physics_for(cfg, 45, 45, 0.1), smooth=True)
    eq = Equations(vessel_grid(cfg, 18, 41), ph)
    x0 = initial_state(eq, cfg, 45)
    floor = ph.r_loose + 1e-3
    xp, rp = solve_stage(eq, x0, Controls(1e-8, True, floor))
    xe, re = solve_stage(eq, x0, Controls(1e-8, True, floor, exact_below=1e-2))
    assert rp.converged and re.converged
    assert re.iterations < rp.iterations
    Pp, Pe = (np.array(mid_radius_P(eq, x, (0.5, 3.0, 6.0, 9.0, 11.5), cfg.height)) for x in (xp, xe))
    assert np.abs(Pe - Pp).max() < 1e-4 * np.abs(Pp).max()


def test_the_start_lets_the_main_inlets_liquor_out_through_the_outlet():
    # initial_state once put the net liquid flow down the bottom cross-section
    # (inlet 3's upflow in it) through the outlet: liquor entering there
    cfg = _cfg()
    eq = Equations(vessel_grid(cfg, 18, 41), physics_for(cfg, 45, 45, 0.1))
    x = initial_state(eq, cfg, 45)
    g, ph, lay = eq.g, eq.ph, eq.lay
    ufo = lay.block(x, "ufo")
    assert np.all(ufo < 0)  # out, downward
    a_bottom = lay.cell_field(lay.block(x, "a"))[g.nz - 1, : ufo.size]
    out = -(ufo * (1 - a_bottom) * g.area_y[: ufo.size]).sum()
    main_in = (1 - ph.a_in) * ph.u_in * g.area_y[g.ykind[0] == INLET].sum()
    assert out == pytest.approx(main_in, rel=1e-12)


@pytest.mark.solver  # the coupled solver
def test_case3_first_stage_on_45x103_converges_without_the_slip_in_the_wall_cells_delta():
    # With the slip at the wall in the wall cells' Delta (the default, as the OpenFOAM
    # solver's gradient has it) the d0 = 0.1 stage's Picard steps stall from 45x103
    # on, the residual at the wall column under the inlet (|R| 0.54 after 28
    # iterations with the start before its outlet was corrected; notebook, "The wall
    # cells' shear rate"); without it the stage converges (measured: 38 iterations).
    # Measured on the case file without source zones; with the default's zones these
    # Picard steps from the column stall too (0.67 after 24), and the run's start
    # from the 22x51 stage converges the stage in 12 (11 with the slip)
    import tomllib

    from conftest import point_source_text

    from foamgran.vessel.config import parse_vessel_config

    cfg = parse_vessel_config(tomllib.loads(point_source_text()))
    ph = replace(physics_for(cfg, 45, 45, 0.1), smooth=True, wall_slip_in_delta=False)
    eq = Equations(vessel_grid(cfg, 45, 103), ph)
    x, st = solve_stage(eq, initial_state(eq, cfg, 45), Controls(1e-8, True, ph.r_loose + 1e-3), max_iter=80)
    assert st.converged and st.residual <= 1e-8 and st.iterations <= 60
    _assert_continuity(eq, x)


@pytest.mark.solver  # the coupled solver
def test_case3_first_stage_on_54x123_with_the_default_source_zones_keeps_the_jet_cells_packed():
    # The default case file's source zones for inlets 1 and 2 keep 0.3 m of height
    # on every grid. With one cell layer (0.10 m at 54x123) inlet 1's cells sat on
    # the stage's r_s floor, 0.357, one thousandth above the loose limit, and the
    # stage stalled (notebook, "Grid sequencing"); with the zones it converges
    # (measured: 11 iterations after 27x61's 13) and the source cells keep r_s
    # 0.378-0.388, as on 18x41 (0.382-0.387)
    from foamgran.coupled.case_run import solve_first_stage

    cfg = _cfg()
    assert cfg.ports.inlet1.zone_height == 0.3 and cfg.ports.inlet2.zone_height == 0.3
    eq = Equations(vessel_grid(cfg, 54, 123), replace(physics_for(cfg, 45, 45, 0.1), smooth=True))
    x, res = solve_first_stage(eq, cfg, 45.0, 200)
    assert res.converged and res.iterations <= 30
    a = eq.lay.block(x, "a")
    jets = (eq.g.source > 0)[eq.g.cell]
    assert jets.sum() == 2 * 2 * 3  # 2 x 3 cells per inlet
    assert a[jets].min() > eq.ph.r_loose + 0.015


@pytest.mark.solver  # the coupled solver
def test_when_every_step_from_the_secant_fails_the_branch_goes_on_from_the_tangent(monkeypatch):
    # near a turning point the secant can point off the branch, and a cap of 12 on
    # the step (case_run.DS_MAX) made a 72x164 run end "corrector failed". After
    # ATTEMPTS failed steps the corrector takes the tangent at the last point again.
    # Here every landing of the first step is refused (the far-landing guard set to
    # refuse all) until the tangent is taken again: the branch must go on, say so,
    # and land on the state an undisturbed branch lands on
    from foamgran.coupled import arclength

    cfg, ph, eq, x = _first_stage_18x41()
    ref = follow_branch(eq, x, cfg.height, d0_stop=0.05, max_steps=100, ds_max=3.0)
    assert ref.ended == "d0 reached"

    guard = (arclength.JUMP_STEPS, arclength.JUMP_UNITS)
    tangent = arclength._tangent
    calls = {"n": 0}

    def restoring(lu):
        calls["n"] += 1
        if calls["n"] == 2:  # the restart's tangent: landings are judged as usual again
            monkeypatch.setattr(arclength, "JUMP_STEPS", guard[0])
            monkeypatch.setattr(arclength, "JUMP_UNITS", guard[1])
        return tangent(lu)

    monkeypatch.setattr(arclength, "JUMP_STEPS", -1.0)
    monkeypatch.setattr(arclength, "JUMP_UNITS", -1.0)
    monkeypatch.setattr(arclength, "_tangent", restoring)
    lines: list[str] = []
    br = follow_branch(eq, x, cfg.height, d0_stop=0.05, max_steps=100, ds_max=3.0, log=lines.append)
    assert calls["n"] == 2
    assert sum("the steps from the secant failed; from the tangent" in line for line in lines) == 1
    assert br.ended == "d0 reached"
    assert br.restarts == 1 and ref.restarts == 0
    assert br.factorizations > ref.factorizations  # the tangent's own J
    P, P_ref = np.array(br.points[-1].P_mid), np.array(ref.points[-1].P_mid)
    assert np.max(np.abs(P - P_ref)) < 1e-6 * P_ref.max()
