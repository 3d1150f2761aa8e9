"""Pure functions: Janssen estimate, parameter parsing, spec validation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from foamgran.channel.spec import ChannelSpec, channel_spec_from_args, template_context
from foamgran.errors import UserError
from foamgran.params import parse_cells
from foamgran.post.janssen import G, janssen_pressure, janssen_saturation


def test_janssen_limits():
    z = np.array([0.0, 1.0, 12.0])
    # phi_w = 0 is the hydrostatic column: 1132.4 * 9.81 * 12 = 1.333e5 Pa
    assert janssen_pressure(z, 2.0, 0.0, 1132.4)[-1] == pytest.approx(1.3331e5, rel=1e-3)
    # saturation rho g D / (2 sin phi_w): D = 2, phi_w = 30 -> 22.2 kPa
    assert janssen_saturation(2.0, 30.0, 1132.4) == pytest.approx(1132.4 * G * 2 / (2 * 0.5))
    p = janssen_pressure(np.array([100.0]), 2.0, 30.0, 1132.4)[0]
    assert p == pytest.approx(janssen_saturation(2.0, 30.0, 1132.4), rel=1e-12)
    # small depth: the wall does not yet carry anything
    assert janssen_pressure(np.array([1e-4]), 2.0, 30.0, 1132.4)[0] == pytest.approx(1132.4 * G * 1e-4, rel=1e-3)
    assert math.isinf(janssen_saturation(2.0, 0.0, 1132.4))


def test_defaults_are_the_paper():
    s = channel_spec_from_args()
    assert (s.width, s.height, s.phi, s.phi_wall, s.outflow_velocity, s.rho) == (2.0, 12.0, 30.0, 30.0, 1e-3, 1132.4)
    assert channel_spec_from_args(phi="20").phi_wall == 20.0  # phi_wall defaults to phi
    ctx = template_context(ChannelSpec())
    assert ctx["rheology"] == "MohrCoulomb" and ctx["nx"] == 48


@pytest.mark.parametrize(
    "flags, needle",
    [
        ({"phi": "95"}, "--phi"),
        ({"phi": "-1"}, "--phi"),
        ({"phi": "90"}, "--phi"),
        ({"phi": "abc"}, "--phi"),
        ({"phi": "20", "phi_wall": "25"}, "--phi-wall"),
        ({"width": "0"}, "--width"),
        ({"width": "-2"}, "--width"),
        ({"height": "0"}, "--height"),
        ({"cells": "24by72"}, "--cells"),
        ({"cells": "24x"}, "--cells"),
        ({"cells": "2x72"}, "--cells"),
        ({"cells": "24x5"}, "--cells"),
        ({"outflow_velocity": "0"}, "--outflow-velocity"),
        ({"d0": "-1e-5"}, "--d0"),
        ({"width": "nan"}, "--width"),
    ],
)
def test_bad_channel_input_names_the_parameter(flags, needle):
    with pytest.raises(UserError) as e:
        channel_spec_from_args(**flags)
    msg = str(e.value)
    assert needle in msg and "\n" not in msg


def test_parse_cells():
    assert parse_cells("--cells", "24x72") == (24, 72)
    assert parse_cells("--cells", "8X16") == (8, 16)
