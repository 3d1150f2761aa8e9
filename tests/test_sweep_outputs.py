"""`foamgran sweep --output`: the table's columns from a case's summary."""

from __future__ import annotations

import pytest

from foamgran.errors import UserError
from foamgran.study.study import output_fn

VESSEL = {
    "kind": "vessel",
    "axial": {"depth_m": [0.1, 0.3, 1.0, 6.0, 11.5], "P_Pa": [5000.0, 900.0, 300.0, 200.0, 100.0]},
    "drift": {"iteration": 25000, "window": 1000, "value": 3.5e-3},
}


def test_vessel_outputs_below_the_inlet_load_and_the_drift():
    # below 0.5 m: the inlet load's first rows are left out of the mean
    assert output_fn("P_mean_below_0.5m_Pa")(VESSEL) == pytest.approx(200.0)
    assert output_fn("P_mean_mid_radius_Pa")(VESSEL) == pytest.approx(1300.0)
    assert output_fn("P_drift_last")(VESSEL) == pytest.approx(3.5e-3)
    assert output_fn("P_at_6m")(VESSEL) == pytest.approx(200.0)


def test_unknown_output_names_the_choices():
    with pytest.raises(UserError, match="P_mean_below_0.5m_Pa"):
        output_fn("P_mean_below")
