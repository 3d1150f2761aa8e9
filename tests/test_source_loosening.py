"""The estimate of how much bed stress an axis liquor source takes from the chips."""

from __future__ import annotations

import math

import numpy as np
import pytest

from foamgran.vessel.model import Drag
from foamgran.vessel.source_loosening import (
    point_source_stress_drop,
    source_stress_drop,
    source_superficial_speed,
)

TABLE1 = Drag(darcy=4.6e3, forchheimer=3.9e6)
Q1 = 2.5e-4 * 1.27  # liquid inlet 1, m^3/s


def test_far_from_the_zone_the_source_is_a_point():
    x = np.array([0.2, 1.0])
    j = source_superficial_speed(Q1, 0.01, 0.02, x)
    assert j == pytest.approx(Q1 / (4 * math.pi * x**2), rel=1e-3)


def test_beside_a_long_zone_the_flux_is_the_line_source_one():
    # Gauss: outside a long uniform cylinder the radial flux is Q / (2 pi x H).
    x = np.array([0.0101, 0.02, 0.04])
    j = source_superficial_speed(Q1, 0.01, 2.0, x)
    assert j == pytest.approx(Q1 / (2 * math.pi * x * 2.0), rel=1e-3)


def test_stress_drop_beside_a_long_zone_is_the_closed_form():
    a, H, r_out, r_s = 0.01, 20.0, 0.15, 0.38
    r_f = 1 - r_s
    c = Q1 / (2 * math.pi * H * r_f)  # interstitial slip c / x
    expect = (TABLE1.darcy * r_s**2 / r_f * c * math.log(r_out / a)
              + TABLE1.forchheimer * r_s * c * c * (1 / a - 1 / r_out))
    assert source_stress_drop(Q1, a, H, r_s, TABLE1, r_out=r_out, n_ray=2000) == pytest.approx(expect, rel=2e-3)


def test_point_closed_form_and_the_concentration_of_the_source():
    # 5 cm from a point source, by hand: c = Q / (4 pi r_f) = 4.075e-5 m^3/s,
    # Forchheimer 3.9e6 0.38 c^2 / (3 x^3) = 6.56 Pa, Darcy 1071 c / x = 0.87 Pa.
    assert point_source_stress_drop(Q1, 0.05, 0.38, TABLE1) == pytest.approx(7.43, rel=0.01)
    # The same flow through a shorter zone takes more of the bed stress:
    # ~ the 18x41, 36x82 and 72x164 source layers (0.29, 0.14, 0.07 m).
    drops = [source_stress_drop(Q1, 0.01, H, 0.38, TABLE1) for H in (0.29, 0.14, 0.07)]
    assert drops[0] < drops[1] < drops[2]
    assert drops[2] > 10 * drops[0]


def test_bad_geometry_is_refused():
    with pytest.raises(ValueError):
        source_stress_drop(Q1, 0.2, 0.1, 0.38, TABLE1, r_out=0.15)
