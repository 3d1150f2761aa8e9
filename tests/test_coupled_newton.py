"""The coupled Newton prototype (foamgran.coupled): its Jacobian and case 2 on 18x41."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from foamgran.coupled.equations import Equations
from foamgran.coupled.grid import vessel_grid
from foamgran.coupled.jacobian import ColouredJacobian
from foamgran.coupled.newton import initial_state, physics_for, solve_continuation
from foamgran.coupled.report import mass_balance, mid_radius_P
from foamgran.vessel.config import load_vessel_config, with_inlet_solid_pressure


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        yield


def _cfg():
    return load_vessel_config(None, warn=lambda m: None)


def test_coloured_jacobian_equals_column_by_column_differences():
    # Mohr-Coulomb with the wall law, at a perturbed state on a grid wide and tall
    # enough (12x24) that the colouring's 5x5 windows repeat: any dependency beyond
    # two cells would be credited to the wrong unknown and show here
    cfg = _cfg()
    eq = Equations(vessel_grid(cfg, 12, 24), physics_for(cfg, 45, 45, 0.1))
    x = initial_state(eq, cfg, 45)
    rng = np.random.default_rng(1)
    kind = eq.lay.kind
    x = x + 1e-4 * rng.standard_normal(x.size) * np.where(kind == 0, 1e5, np.where(kind == 1, 10, 1))
    r = eq.residual(x)
    jac = ColouredJacobian(eq)
    J = jac(x, r).toarray()
    h = 1e-7 * np.maximum(np.abs(x), jac._typical(x))
    D = np.empty_like(J)
    for j in range(x.size):
        xp = x.copy()
        xp[j] += h[j]
        D[:, j] = (eq.residual(xp) - r) / h[j]
    assert np.abs(J - D).max() <= 1e-9 * np.abs(D).max()


def test_case2_converges_and_agrees_with_the_openfoam_solver_on_18x41():
    cfg = with_inlet_solid_pressure(_cfg(), None)
    _, eq, x, stages = solve_continuation(cfg, 18, 41, viscous_nu=1e-3)
    st = stages[-1]
    assert st.converged and st.residual <= 1e-8
    assert st.iterations <= 30
    mb = mass_balance(eq, x)
    assert abs(mb["solid_imbalance"]) < 1e-6 and abs(mb["liquid_imbalance"]) < 1e-6
    P = mid_radius_P(eq, x, (0.5, 3.0, 6.0, 9.0, 11.5), cfg.height)
    assert all(b > a for a, b in zip(P, P[1:]))  # the paper's rise with depth
    # granularTwoPhaseFoam's paper-case2 on 18x41 (README): a different discretisation
    # (collocated, with both phases' inertia and the liquor's viscosity), so not equal;
    # measured 1.5-4.2 % apart
    openfoam = (1379, 4222, 8492, 13049, 15135)
    for p, ref in zip(P, openfoam):
        assert abs(p / ref - 1) < 0.05
