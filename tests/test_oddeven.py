"""The odd-even (sawtooth) indicator of P down a column (foamgran/post/oddeven.py), on synthetic profiles."""

from __future__ import annotations

import numpy as np
import pytest

from foamgran.post.foamdata import CellData
from foamgran.post.oddeven import LIMIT, alternating_part, odd_even, odd_even_line, odd_even_summary
from foamgran.post.vessel import axial_profile, nearest_column

HEIGHT = 12.0


def _depths(n: int) -> np.ndarray:
    """Cell-centre depths of n equal rows over the vessel's 12 m."""
    return (np.arange(n) + 0.5) * HEIGHT / n


def _graded(n: int) -> np.ndarray:
    """Cell-centre depths of n rows, finer in the middle third (spacing up to 2x)."""
    edges = np.cumsum(np.r_[0.0, np.where(np.abs(np.arange(n) - n / 2) < n / 6, 1.0, 2.0)])
    edges *= HEIGHT / edges[-1]
    return 0.5 * (edges[1:] + edges[:-1])


def _smooth(z: np.ndarray) -> np.ndarray:
    """A case-2-like column: ~1 kPa at the top, rising with some curvature."""
    return 1000.0 + 1200.0 * z + 30.0 * z**2


def test_pure_sawtooth_has_its_amplitude_on_any_spacing():
    for z in (_depths(41), _graded(41)):
        saw = 50.0 * (-1.0) ** np.arange(len(z))
        a = alternating_part(z, saw)
        assert np.isnan(a[0]) and np.isnan(a[-1])
        assert np.allclose(np.abs(a[1:-1]), 50.0)
        # and a linear profile has none, graded or not
        assert np.allclose(alternating_part(z, 3.0 + 2.0 * z)[1:-1], 0.0, atol=1e-12)


@pytest.mark.parametrize("n", [41, 82, 164])
@pytest.mark.parametrize("spacing", [_depths, _graded])
def test_two_percent_sawtooth_on_a_smooth_column_reads_two_percent(n, spacing):
    z = spacing(n)
    P = _smooth(z) * (1 + 0.02 * (-1.0) ** np.arange(n))
    r = odd_even(z, P)
    assert r.value == pytest.approx(0.02, rel=0.03)
    assert 1.0 <= r.depth_m <= 11.0
    assert r.windows > 0 and r.loose_windows == 0


def test_smooth_column_reads_zero():
    # a quadratic on a fine grid: its second difference has one sign everywhere
    z = _depths(164)
    assert odd_even(z, _smooth(z)).value == pytest.approx(0.0, abs=1e-9)
    # and on the coarse graded one, where the spacing changes
    z = _graded(41)
    r = odd_even(z, _smooth(z))
    assert r.value == pytest.approx(0.0, abs=1e-9)
    assert r.depth_m is None


def test_single_kink_or_step_is_not_a_sawtooth():
    z = _depths(41)
    kink = _smooth(z) + 800.0 * np.maximum(0.0, z - 5.0)  # the slope changes at a port
    assert odd_even(z, kink).value < 1e-3
    step = _smooth(z) + 400.0 * (z > 3.0)  # P steps at a zone edge
    assert odd_even(z, step).value < 1e-3
    # nor is one cell off its neighbours (its a_i and its two neighbours' alternate)
    for k in (20, 21):  # either parity, against the curvature's sign
        spike = _smooth(z)
        spike[k] *= 1.05
        assert odd_even(z, spike).value < 1e-3


def test_a_local_sawtooth_is_found_where_it_is():
    z = _depths(82)
    band = (z > 6.0) & (z < 8.0)
    P = _smooth(z) * (1 + 0.05 * band * (-1.0) ** np.arange(len(z)))
    r = odd_even(z, P)
    assert r.value == pytest.approx(0.05, rel=0.05)
    assert 6.0 < r.depth_m < 8.0
    # outside the depth range it does not count
    P = _smooth(z) * (1 + 0.05 * (z > 11.2) * (-1.0) ** np.arange(len(z)))
    assert odd_even(z, P).value == pytest.approx(0.0, abs=1e-9)


def test_loose_cells_use_the_window_mean_and_all_loose_windows_are_skipped():
    z = _depths(41)
    # packed and loose rows alternating: P = M (1 + (-1)^i), a 100 % sawtooth
    P = 200.0 * (1 + (-1.0) ** np.arange(len(z)))
    assert odd_even(z, P).value == pytest.approx(1.0, rel=1e-9)
    # a loose band (P = 0) in the middle: its windows are skipped, not divided by 0
    P = np.where((z > 4.0) & (z < 8.0), 0.0, _smooth(z))
    r = odd_even(z, P)
    assert r.loose_windows > 0 and r.windows > 0
    assert np.isfinite(r.value) and r.value < 1e-3


def test_order_of_the_cells_does_not_matter_and_bad_input_is_refused():
    z = _depths(41)
    P = _smooth(z) * (1 + 0.02 * (-1.0) ** np.arange(len(z)))
    o = np.random.default_rng(0).permutation(len(z))
    assert odd_even(z[o], P[o]) == odd_even(z, P)
    with pytest.raises(ValueError):
        odd_even(z, P[:-1])
    # too few cells in the range: no window
    assert odd_even(z[:6], P[:6]).value is None


def test_summary_entry_and_the_printed_line():
    z = _depths(41)
    entry = odd_even_summary({"mid_radius": (z, _smooth(z) * (1 + 0.0012 * (-1.0) ** np.arange(41))),
                              "axis": (z, _smooth(z))})
    assert entry["limit"] == LIMIT == 0.01
    assert entry["depth_range_m"] == [1.0, 11.0]
    assert entry["mid_radius"]["value"] == pytest.approx(0.0012, rel=0.03)
    assert odd_even_line(entry) == "odd-even indicator 1-11 m: mid-radius 0.12 %, axis 0 % (limit 1 %)"
    entry["axis"] = {"value": 0.023, "depth_m": 6.04, "windows": 30, "loose_windows": 0}
    assert odd_even_line(entry).endswith("axis 2.3 % (ABOVE the limit, at 6.0 m) (limit 1 %)")


def _checkerboard_vessel(nr: int = 18, nz: int = 41, amplitude: float = 0.03,
                         zone_radius: float = 0.201) -> tuple[CellData, list[dict]]:
    """A one-zone vessel of nr x nz cells over a radius of 0.2 m whose P has a
    checkerboard (-1)^(i+j); its zone says `zone_radius`, so that r = R/2
    falls between two cell centres, near the middle."""
    x = (np.arange(nr) + 0.5) * 0.2 / nr
    depth = _depths(nz)
    X, Z = np.meshgrid(x, depth)
    ij = np.add.outer(np.arange(nz), np.arange(nr))
    P = _smooth(Z) * (1 + amplitude * (-1.0) ** ij)
    centres = np.column_stack([X.ravel(), HEIGHT - Z.ravel(), np.zeros(X.size)])
    n = X.size
    fields = {"P": P.ravel(), "p": np.zeros(n), "alpha.solid": np.full(n, 0.5),
              "U.solid": np.zeros((n, 3)), "U.liquid": np.zeros((n, 3))}
    data = CellData(1.0, centres, fields, {}, {}, {}, np.ones(n))
    return data, [{"depth_top": 0.0, "depth_bottom": HEIGHT, "radius": zone_radius}]


def test_mid_radius_column_is_a_cell_column_not_an_interpolation():
    data, zones = _checkerboard_vessel()
    col = nearest_column(data, HEIGHT, zones)
    inner, outer = 8.5 * 0.2 / 18, 9.5 * 0.2 / 18  # the centres either side of R/2 = 0.1005 m
    assert np.allclose(col["r_m"], outer)
    assert odd_even(np.array(col["depth_m"]), np.array(col["P_Pa"])).value == pytest.approx(0.03, rel=0.03)
    # the interpolated mid-radius profile mixes the two columns, weights 1 - w
    # and w: the checkerboard is left with |2 w - 1| of its amplitude (0 midway)
    w = (0.1005 - inner) / (outer - inner)
    ax = axial_profile(data, HEIGHT, zones)
    interp = odd_even(np.array(ax["depth_m"]), np.array(ax["P_Pa"])).value
    assert interp == pytest.approx(0.03 * abs(2 * w - 1), rel=0.05)
    assert interp < 0.1 * 0.03
