"""The slice balance of the vessel model (docs/design.md section 5)."""

from __future__ import annotations

import numpy as np
import pytest

from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.slice_balance import slice_profile, wall_friction_for_level


@pytest.fixture(scope="module")
def cfg():
    return load_vessel_config(None, warn=lambda m: None)


def test_eos_inverse(cfg):
    for r in (0.42, 0.5, 0.525, 0.7):
        assert cfg.eos.r_s(cfg.eos.pressure(r)) == pytest.approx(r, rel=1e-9)
    assert cfg.eos.pressure(0.42) == pytest.approx(966, rel=0.01)
    assert cfg.eos.pressure(0.7) == pytest.approx(16.7e3, rel=0.01)


def test_full_wall_friction_hangs_the_column(cfg):
    s = slice_profile(cfg, 45.0, 5000.0)
    # within a metre the walls carry the load: P falls below 5 % of the inlet value
    assert np.interp(1.0, s.depth_m, s.P_Pa) < 0.05 * 5000
    assert np.mean(s.P_Pa) < 500  # far below the paper's ~5.3e3 Pa


def test_frictionless_walls_build_up_with_depth(cfg):
    s = slice_profile(cfg, 0.0, None)
    assert s.P_Pa[0] == pytest.approx(966, rel=0.01)
    assert np.all(np.diff(s.P_Pa[s.depth_m < 11.5]) >= -1e-9)
    assert 1.0e4 < np.interp(11.9, s.depth_m, s.P_Pa) < 2.5e4  # order of the paper's 1.8e4


def test_paper_level_needs_almost_no_wall_friction(cfg):
    a = wall_friction_for_level(cfg, 5300.0, 5000.0)
    assert 0.5 < a < 3.0
    assert np.mean(slice_profile(cfg, a, 5000.0).P_Pa) == pytest.approx(5300, rel=0.01)
