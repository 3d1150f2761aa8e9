"""Grid sequencing of the coupled solver's first stage (foamgran.coupled.sequencing):
the coarse grid, the interpolation of r_s, and a 36x82 stage started from 18x41's."""

from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np
import pytest

from foamgran.coupled.case_run import EXACT_BELOW, TOL, solve_first_stage
from foamgran.coupled.equations import Equations
from foamgran.coupled.grid import vessel_grid
from foamgran.coupled.newton import Controls, solve_stage
from foamgran.coupled.sequencing import coarser_grid, prolong_r_s
from foamgran.coupled.start import initial_state, physics_for
from foamgran.vessel.config import load_vessel_config


@pytest.fixture(scope="module")
def cfg():
    return load_vessel_config(None, warn=lambda m: None)


def _equations(cfg, nr: int, nz: int) -> Equations:
    return Equations(vessel_grid(cfg, nr, nz), replace(physics_for(cfg, 45, 45, 0.1), smooth=True))


def test_the_coarser_grid_halves_both_ways_down_to_18_columns(cfg):
    g = coarser_grid(cfg, vessel_grid(cfg, 72, 164))
    assert (g.nr, g.nz) == (36, 82)
    g = coarser_grid(cfg, g)
    assert (g.nr, g.nz) == (18, 41)
    assert coarser_grid(cfg, g) is None
    assert coarser_grid(cfg, vessel_grid(cfg, 34, 80)) is None  # 17 columns


def test_prolonged_r_s_reproduces_fields_linear_in_depth_and_radius(cfg):
    ec, ef = _equations(cfg, 18, 41), _equations(cfg, 36, 82)
    kc, ic = ec.lay.cells.T
    kf, i_f = ef.lay.cells.T
    yf, rf = ef.g.yc[kf], ef.g.rc[i_f]
    # linear in height: exact everywhere, also past the outer centres (extrapolated)
    xc = np.zeros(ec.lay.n)
    xc[ec.lay.offsets[1] : ec.lay.offsets[2]] = 0.3 + 0.02 * ec.g.yc[kc]
    assert np.abs(prolong_r_s(ec, xc, ef) - (0.3 + 0.02 * yf)).max() < 1e-12
    # linear in radius: exact in the top zone's rows (no step beside them), and
    # within the coarse centres' radii
    xc[ec.lay.offsets[1] : ec.lay.offsets[2]] = 0.4 + 0.5 * ec.g.rc[ic]
    n_top = int(ec.g.cell[0].sum())
    inside = (yf < ec.g.yc[0]) & (yf > ec.g.yc[10]) & (rf <= ec.g.rc[n_top - 1])
    assert inside.sum() > 200
    assert np.abs(prolong_r_s(ec, xc, ef)[inside] - (0.4 + 0.5 * rf[inside])).max() < 1e-12


@pytest.mark.solver  # the coupled solver's first stage
def test_the_36x82_first_stage_from_18x41_is_the_columns_state_in_fewer_iterations(cfg):
    eq = _equations(cfg, 36, 82)
    lines: list[str] = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        xs, res = solve_first_stage(eq, cfg, 45.0, 200, log=lines.append)
        floor = eq.ph.r_loose + 1e-3
        xr, ref = solve_stage(eq, initial_state(eq, cfg, 45.0), Controls(TOL, True, floor, exact_below=EXACT_BELOW))
    assert res.converged and ref.converged
    assert any(line.startswith("Grid sequencing: the stage on 18x41 converged") for line in lines)
    assert not any("did not converge" in line or "stalled" in line for line in lines)
    # measured: 10 against 17 (and 14 on 18x41, which are not in res.iterations)
    assert res.iterations < ref.iterations
    lay, ph = eq.lay, eq.ph

    def bed_stress(x):
        return ph.eos_C * np.maximum(lay.block(x, "a") - ph.r_loose, 0.0) ** ph.eos_n

    # the same state: P within 1e-6 of its largest value (measured 2e-9), p to 1 mPa (5e-5 Pa)
    assert np.abs(bed_stress(xs) - bed_stress(xr)).max() < 1e-6 * bed_stress(xr).max()
    assert np.abs(lay.block(xs, "p") - lay.block(xr, "p")).max() < 1e-3


def _sequenced_36x82(cfg, monkeypatch, iterations: int):
    """The 36x82 first stage with SEQUENCED_ITERATIONS = iterations: (equations,
    result, log lines, the iterations the monitor saw)."""
    import foamgran.coupled.case_run as case_run

    monkeypatch.setattr(case_run, "SEQUENCED_ITERATIONS", iterations)
    eq = _equations(cfg, 36, 82)
    lines: list[str] = []
    seen: list[int] = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        _, res = solve_first_stage(eq, cfg, 45.0, 200, monitor=lambda it, norm: seen.append(it), log=lines.append)
    return eq, res, lines, seen


@pytest.mark.solver  # the coupled solver's first stage
def test_a_sequenced_start_that_does_not_converge_gives_way_to_the_column(cfg, monkeypatch):
    # one iteration allowed from the 18x41 stage's r_s: not converged, so the stage
    # starts again from the column, and both attempts' iterations are counted
    eq, res, lines, seen = _sequenced_36x82(cfg, monkeypatch, 1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        floor = eq.ph.r_loose + 1e-3
        _, ref = solve_stage(eq, initial_state(eq, cfg, 45.0), Controls(TOL, True, floor, exact_below=EXACT_BELOW))
    assert res.converged
    assert any(line.startswith("From the 18x41 stage's r_s the stage did not converge") for line in lines)
    assert res.iterations == 1 + ref.iterations
    assert seen == list(range(1, res.iterations + 1))  # the monitor counts on across the restart


@pytest.mark.solver  # the coupled solver's first stage
def test_a_sequenced_start_in_its_exact_tail_goes_on_from_there(cfg, monkeypatch):
    # eight iterations allowed from the 18x41 stage's r_s: not converged, but below
    # EXACT_BELOW (measured 3.2e-3), so exact Newton goes on from that state rather
    # than from the column (measured: 14 in all; from the column 17 more)
    _, res, lines, seen = _sequenced_36x82(cfg, monkeypatch, 8)
    assert res.converged
    assert any(line.startswith("From the 18x41 stage's r_s: residual") and "exact Newton on from there" in line
               for line in lines)
    assert not any("did not converge" in line or "stalled" in line for line in lines)
    assert 8 < res.iterations <= 16
    assert seen == list(range(1, res.iterations + 1))
