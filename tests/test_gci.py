"""Richardson extrapolation and GCI on manufactured grid sequences."""

from __future__ import annotations

import pytest

from foamgran.study.gci import grid_convergence, observed_order
from foamgran.study.plan import grid_study_cases, paper_plan, sweep_plan


@pytest.mark.parametrize("h", [(1.0, 2.0, 4.0), (1.0, 1.5, 2.25), (1.0, 4 / 3, 2.0)])
@pytest.mark.parametrize("p", [1.0, 2.0])
def test_recovers_order_and_limit(h, p):
    f = tuple(10.0 + 3.0 * hi**p for hi in h)
    g = grid_convergence(h, f)
    assert g.order == pytest.approx(p, rel=1e-6)
    assert g.extrapolated == pytest.approx(10.0, rel=1e-9)
    assert not g.oscillatory
    # asymptotic range: GCI_32 = r21^p GCI_21 up to the f1/f2 normalisation
    assert g.asymptotic_ratio == pytest.approx(f[0] / f[1], rel=1e-6)


def test_oscillatory_and_flat_sequences():
    g = grid_convergence((1.0, 2.0, 4.0), (1.0, 1.2, 1.1))
    assert g.oscillatory
    assert observed_order(1.0, 1.0, 1.0, 2.0, 2.0) is None


def test_paper_plan_covers_the_paper():
    full = {c.name: c for c in paper_plan(quick=False)}
    assert {f"channel_D2_phi{p}" for p in (0, 10, 20, 30, 45)} <= set(full)
    assert {"channel_D1_phi30", "channel_D3_phi30", "vessel_case2", "vessel_case3"} <= set(full)
    assert {f"vessel_case3_phi{p}" for p in (10, 20, 40)} <= set(full)
    grids = {c.flags["grid"] for c in full.values() if c.kind == "vessel"}
    assert {"18x41", "36x82", "54x123", "72x164"} <= grids
    quick = {c.name: c for c in paper_plan(quick=True)}
    # the same cases on coarser grids (the grid study uses its own coarse set)
    same = {n for n in full if "_grid" not in n}
    assert same == {n for n in quick if "_grid" not in n}
    assert all(quick[n].key() != full[n].key() for n in same)
    assert sum("_grid" in n for n in quick) == 2 and sum("_grid" in n for n in full) == 3
    # the grid study runs the viscous case, which converges on every grid
    assert all(c.flags["preset"] == "paper-case2" for n, c in {**full, **quick}.items() if "_grid" in n)
    # case 2 and its grid study on Newton, named in the flags (so in the key: a SIMPLE run is not reused)
    case2 = [c for plan in (full, quick) for n, c in plan.items() if n.startswith("vessel_case2")]
    assert len(case2) == 4 + 3 and all(c.flags["algorithm"] == "newton" for c in case2)
    assert [n for n, _ in grid_study_cases(quick=False)][-1] == "vessel_case2"


def test_sweep_plan_is_a_product():
    cases = sweep_plan("channel", {"phi": ["10", "20"], "width": ["1", "2", "3"]}, {"cells": "8x24"})
    assert len(cases) == 6
    assert len({c.key() for c in cases}) == 6
    assert all(c.flags["cells"] == "8x24" for c in cases)
