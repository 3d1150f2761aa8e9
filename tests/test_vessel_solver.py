"""Real granularTwoPhaseFoam runs of the paper's vessel on the coarse 18x41 grid.

The paper's statements are checked where they follow from the model; where
the model itself says otherwise (docs/design.md section 5), the test checks the 2-D
result against the model's own slice balance, and the report's claims table
carries the paper comparison with its status.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from conftest import assert_continuity, cli, zoned_config

from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.slice_balance import slice_profile

pytestmark = pytest.mark.solver


def _p(s: dict, depth: float) -> float:
    return float(np.interp(depth, s["axial"]["depth_m"], s["axial"]["P_Pa"]))


def _edited_case(
    case, pattern: str, repl: str, preset: str = "paper-case3", dictionary: str = "system/fvSolution", **flags
):
    """A set-up 18x41 case of `preset` whose `dictionary` has one entry edited."""
    import re

    from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

    setup_vessel(case, vessel_spec_from_args(preset=preset, grid="18x41", **flags))
    path = case / dictionary
    text, n = re.subn(pattern, repl, path.read_text(), flags=re.M)
    assert n == 1, pattern
    path.write_text(text)
    return case


def test_case2_converges_with_mass_balance(vessel_runs):
    s = vessel_runs(preset="paper-case2", grid="18x41")
    assert s["converged"] is True
    assert_continuity(s)
    # the solid leaves through the main outlet only, the liquid through outlet and screens
    assert s["ports"]["outlet"]["solid_kg_s"] == pytest.approx(s["mass_balance"]["solid"]["in_kg_s"], rel=1e-3)


def test_case2_pressure_rises_linearly(vessel_runs):
    s = vessel_runs(preset="paper-case2", grid="18x41")
    a = s["axial"]
    d, P = np.array(a["depth_m"]), np.array(a["P_Pa"])
    assert np.all(np.diff(P) > 0)  # rises all the way down
    assert np.corrcoef(d, P)[0, 1] > 0.99  # roughly linear
    assert 5e3 < P[-1] < 5e4  # order 1e4 Pa at the bottom (paper: 1.8e4)
    # It is what the model's own 1-D slice balance (frictionless walls, EOS
    # inlet) says. That balance drops the viscous stresses and the radial
    # structure (the 2-D inflow row now carries the EOS inlet value, the
    # preset's inlet-load level; without it it sat below, r_s 0.414 against
    # 0.42); it is an estimate, and this check
    # guards against gross departures (a wrong EOS, drag or buoyancy would
    # be off by tens of per cent or a factor), not against its own error.
    sb = slice_profile(load_vessel_config(None, warn=lambda m: None), 0.0, None)
    for z in (1.0, 4.0, 6.0, 8.0, 10.0, 11.5):
        assert _p(s, z) == pytest.approx(float(np.interp(z, sb.depth_m, sb.P_Pa)), rel=0.2)


def test_case2_liquor_path_closes(vessel_runs):
    s = vessel_runs(preset="paper-case2", grid="18x41")
    lp = s["liquor_path"]
    assert set(lp) >= {"inlet", "inlet1", "inlet2", "inlet3"}
    for name, d in lp.items():
        total = sum(v["fraction"] for v in d["to"].values())
        assert total == pytest.approx(1.0, abs=0.01), (name, d)


def test_case2_has_no_odd_even_mode_and_post_prints_it(vessel_runs, tmp_path, capsys):
    """Issue 38: the viscous column has no sawtooth. Every 8-cell window
    between 1 and 11 m deep (28 on 18x41, none loose) reads 0 on both
    columns: the only alternating cells are the kinks at inlets 1 and 2 and
    at the zone edges, 1-2 cells each (docs/results.md, "Odd-even indicator").
    On SIMPLE: on Newton the axis column reads 1.1e-5 at 2.4 m, not 0."""
    s = vessel_runs(preset="paper-case2", grid="18x41", algorithm="simple")
    oe = s["odd_even"]
    assert oe["limit"] == 0.01 and oe["depth_range_m"] == [1.0, 11.0]
    for column in ("mid_radius", "axis"):
        assert oe[column] == {"value": 0.0, "depth_m": None, "windows": 28, "loose_windows": 0}, column
    # `foamgran post` prints it (on a copy: the shared run stays as it was posted)
    case = tmp_path / "c2"
    shutil.copytree(s["case_dir"], case)
    rc, out, _ = cli("post", case, capsys=capsys)
    assert rc == 0
    assert "foamgran: odd-even indicator 1-11 m: mid-radius 0 %, axis 0 % (limit 1 %)" in out


def test_case2_on_newton_is_below_the_odd_even_limit(vessel_runs):
    """The default algorithm of paper-case2 (Newton): the mid-radius column
    reads 0 in all 28 windows and the axis 1.1e-5 at 2.4 m, three orders
    below the 1 % limit (the P indicator; the cell velocities' mode in the
    bottom rows is docs/notebook/2026-12-24-case2-newton-liquid-pressure.md)."""
    s = vessel_runs(preset="paper-case2", grid="18x41")
    assert s["parameters"]["algorithm"] == "newton"
    oe = s["odd_even"]
    assert oe["mid_radius"] == {"value": 0.0, "depth_m": None, "windows": 28, "loose_windows": 0}
    assert oe["axis"]["windows"] == 28 and oe["axis"]["loose_windows"] == 0
    assert 0 <= oe["axis"]["value"] < 1e-4


def test_case2_fixed_size_source_zones_take_less_stress_from_the_axis(vessel_runs, tmp_path):
    # The liquor leaving an axis source pushes the chips off the axis; the bed
    # stress at the zone's edge drops by the drag integrated along the radius,
    # more the smaller the zone (foamgran/vessel/source_loosening.py). Spread
    # over r < 0.05 m and 0.3 m of height (4 cells instead of the default's
    # pipe-radius zone, the axis cell, on 18x41), the same liquor flow must dip
    # the axis P below inlets 1 and 2 far less.
    config = zoned_config(tmp_path / "spread.toml", 0.05, 0.3)
    point = vessel_runs(preset="paper-case2", grid="18x41")
    spread = vessel_runs(preset="paper-case2", grid="18x41", config=config)
    assert spread["converged"] is True
    assert_continuity(spread)
    # Table 1: (1.27 + 0.95) m/s x 2.5e-4 m^2 of liquor, 1000 kg/m^3
    assert spread["ports"]["sources"]["liquid_kg_s"] == pytest.approx(-0.555, rel=1e-6)

    def dip(s: dict, depth: float) -> float:
        ax, mid = s["axis"], s["axial"]
        return 1 - float(np.interp(depth, ax["depth_m"], ax["P_Pa"]) / np.interp(depth, mid["depth_m"], mid["P_Pa"]))

    for depth in (3.2, 5.2):  # the first cell row below each inlet on 18x41
        assert 0 < dip(point, depth)
        assert abs(dip(spread, depth)) < 0.5 * dip(point, depth), depth


def test_anderson_mixing_reaches_the_plain_fixed_point(vessel_runs, tmp_path):
    # paper-case2 on SIMPLE mixes the last 6 iterates from iteration 100 on
    # (SIMPLE.accelerator anderson). The same case without it must reach the
    # same state, and the mixing must save iterations (measured on 18x41: 354 against
    # 986; before the inlet-load level 360 against 982; the preset's test of
    # convergence is a 1e-6 change of P per iteration: then measured 1.1e-6
    # of max P apart).
    from foamgran.post.dispatch import post_case
    from foamgran.runner import run_case

    mixed = vessel_runs(preset="paper-case2", grid="18x41", algorithm="simple")
    log = (Path(mixed["case_dir"]) / "log.granularTwoPhaseFoam").read_text()
    assert "Anderson mixing: depth 5, once a stage has run 100 iterations" in log
    case = _edited_case(tmp_path / "plain", r"^(\s*accelerator\s+)anderson;", r"\g<1>none;", preset="paper-case2",
                        algorithm="simple")
    run_case(case, show_progress=False)
    plain = post_case(case)
    assert plain["converged"] is True and mixed["converged"] is True
    assert mixed["iterations"] < 0.5 * plain["iterations"]
    for key in ("P_Pa", "r_s"):
        got, ref = np.array(mixed["axial"][key]), np.array(plain["axial"][key])
        assert np.max(np.abs(got - ref)) < 1e-5 * np.max(np.abs(ref)), key


def test_case2_parallel_matches_serial(vessel_runs, tmp_path):
    # SIMPLE's decomposed run (Newton's: tests/test_vessel_newton.py)
    from foamgran.post.foamdata import read_latest
    from foamgran.runner import run_case
    from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

    serial = vessel_runs(preset="paper-case2", grid="18x41", algorithm="simple")
    case = tmp_path / "np2"
    setup_vessel(case, vessel_spec_from_args(preset="paper-case2", grid="18x41", algorithm="simple"))
    r = run_case(case, np=2, show_progress=False)
    assert r.converged
    from pathlib import Path

    a, b = read_latest(Path(serial["case_dir"])), read_latest(case)
    for f in ("P", "p"):
        assert np.max(np.abs(a.fields[f] - b.fields[f])) / np.max(np.abs(a.fields[f])) < 1e-3, f


def test_case3_without_plastic_cells_converges_above_the_slice_balance(vessel_runs):
    # paper-case3 with the threshold rate raised to d0 = 0.1 1/s: no cell
    # deforms faster than d0 (validation/vessel_case3_d0.txt), so the
    # Mohr-Coulomb bed acts as a P-dependent viscous one, and the iteration
    # converges from the start (the setup runs no continuation for
    # d0 >= 0.1; with d0 = 1e-5 it needs one, next test). Its wall shear
    # r_s P sin(phi_w) min(1, slip rate/d0) is at most the fully mobilised
    # friction of the slice balance, so the walls carry less of the column
    # and P lies above that balance's level, and still far below the paper's
    # ~5.3e3 Pa.
    # (started at the inflow packing it needs ~34000 iterations)
    s = vessel_runs(preset="paper-case3", grid="18x41", d0="0.1", max_iterations="60000")
    assert s["converged"] is True
    assert_continuity(s)
    a = s["axial"]
    depth, P = np.array(a["depth_m"]), np.array(a["P_Pa"])
    below = depth > 0.5
    assert min(a["v_s_m_s"]) > 0  # the chips move down everywhere on mid-radius
    sb = slice_profile(load_vessel_config(None, warn=lambda m: None), 45.0, 5000.0)
    slice_mean = float(np.interp(depth[below], sb.depth_m, sb.P_Pa).mean())
    assert P[below].mean() > slice_mean
    assert P[below].mean() < 0.2 * 5.3e3


def test_case3_preset_converges_by_continuation_in_d0(vessel_runs):
    # paper-case3 as shipped (d0 = 1e-5 1/s, a mostly plastic bed): from the
    # start it does not converge (validation/vessel_case3_d0.txt); the solver
    # converges it at d0 = 0.1 first and then lowers d0 100-fold at each
    # convergence. Every stage must show in the log, the last one at the
    # case's d0, and the end must meet the full criteria.
    import re
    from pathlib import Path

    s = vessel_runs(preset="paper-case3", grid="18x41")
    assert s["converged"] is True
    assert_continuity(s)
    log = (Path(s["case_dir"]) / "log.granularTwoPhaseFoam").read_text()
    stages = [float(v) for v in re.findall(r"^Threshold continuation: d0 = (\S+)", log, re.M)]
    assert stages == pytest.approx([0.1, 1e-3, 1e-5])
    # the cycle damping is on in the preset and finds no cycle here
    assert "after 5 windows of 200 iterations in a row" in log
    assert "Cycle damping: mean cosine" not in log
    # how far P moved over each 1000 iterations, in the log and in run.json:
    # the criterion tests single iterations and the plastic bed still drifts
    # (docs/design.md 3.5, "Drift"), so the run must say how much
    drift = [float(v) for v in re.findall(r"^Drift over 1000 iterations: P (\S+)", log, re.M)]
    run = json.loads((Path(s["case_dir"]) / "run.json").read_text())
    assert len(drift) >= 20 and all(d >= 0 for d in drift)
    assert [d[2] for d in run["drift"]] == pytest.approx(drift)
    assert all(d[1] == 1000 for d in run["drift"])
    assert s["drift"] == {"iteration": run["drift"][-1][0], "window": 1000, "value": pytest.approx(drift[-1])}
    a = s["axial"]
    depth, P = np.array(a["depth_m"]), np.array(a["P_Pa"])
    below = depth > 0.5
    assert P[0] == pytest.approx(5000.0, rel=0.05)  # the inlet load
    # each converged stage before the last is kept in its iteration's folder
    # (the purge of old writes must not remove it: on the finer grids it can
    # be the only converged state), with its d0, and post reports its column
    case = Path(s["case_dir"])
    kept = s["stages"]
    assert [k["d0_1_s"] for k in kept] == pytest.approx([0.1, 1e-3])
    for (d0, _), (_, end), k in zip(run["stages"], run["stages"][1:], kept, strict=False):
        assert k["converged_at"] == end < s["iterations"]
        assert f"Continuation stage d0 = {d0:g} 1/s converged: kept in {end}" in log
        cont = (case / str(end) / "uniform" / "continuation").read_text()
        assert float(re.search(r"^d0\s+(\S+);", cont, re.M).group(1)) == pytest.approx(d0)
        assert all((case / str(end) / f).is_file() for f in ("P", "alpha.solid", "U.solid", "U.liquid", "p"))
        Pk = np.array(k["axial"]["P_Pa"])
        assert Pk[0] == pytest.approx(5000.0, rel=0.05)  # the inlet load holds in every stage
        # a state of its own, not a copy of the last
        assert np.abs(Pk - P).max() > 1e-3 * P.max()
    assert min(a["v_s_m_s"]) > 0
    # the walls carry the column: P below 0.5 m above the fully mobilised
    # slice balance (the 2-D wall shear is at most that) and far below the
    # paper's ~5.3e3 Pa
    sb = slice_profile(load_vessel_config(None, warn=lambda m: None), 45.0, 5000.0)
    slice_mean = float(np.interp(depth[below], sb.depth_m, sb.P_Pa).mean())
    assert slice_mean < P[below].mean() < 0.2 * 5.3e3


def test_case3_with_harmonic_eta_interpolation_converges_in_half_the_iterations(vessel_runs):
    # --eta-interpolation harmonic: r_s eta to the faces of the solid Laplacian as
    # the harmonic mean, so that a loose cell (P = 0, eta floored at the liquor's
    # 1e-3 Pa s) carries no shear across its faces. On 18x41 the preset's
    # continuation converges in 12140 iterations instead of 25018 (hand run,
    # notebook "The corner mean of eta"), the d0 = 0.1 stage in 3423 instead of
    # 4005, and the column's P lies nearer the slice balance: mean below 0.5 m
    # 183 Pa (linear: 217; fully mobilised slice balance 180)
    import re
    from pathlib import Path

    plain = vessel_runs(preset="paper-case3", grid="18x41")
    s = vessel_runs(preset="paper-case3", grid="18x41", eta_interpolation="harmonic")
    case = Path(s["case_dir"])
    assert "laplacian(alphaEta.solid,U.solid)  Gauss harmonic corrected;" in (case / "system/fvSchemes").read_text()
    assert re.search(r"^\s*etaMin\s+0.001;", (case / "constant/twoPhaseProperties").read_text(), re.M)
    assert s["converged"] is True
    assert s["parameters"]["eta_interpolation"] == "harmonic"
    assert_continuity(s)
    assert [k["d0_1_s"] for k in s["stages"]] == pytest.approx([0.1, 1e-3])
    assert s["iterations"] < 0.6 * plain["iterations"]
    a = s["axial"]
    depth, P = np.array(a["depth_m"]), np.array(a["P_Pa"])
    below = depth > 0.5
    # the inlet load fixes the first row's mean r_s P; its P rises from the axis to
    # the wall, and at mid-radius it is 4706 Pa (linear: within 5 % of 5000)
    assert 4500 < P[0] < 5000
    sb = slice_profile(load_vessel_config(None, warn=lambda m: None), 45.0, 5000.0)
    slice_mean = float(np.interp(depth[below], sb.depth_m, sb.P_Pa).mean())
    assert slice_mean < P[below].mean() < np.array(plain["axial"]["P_Pa"])[below].mean()


def test_case3_two_iteration_cycle_of_the_last_stage_is_damped(vessel_runs, tmp_path):
    # paper-case3 at phi = phi_w = 20 deg on 18x41 (the paper's Fig. 9
    # sweep): with the last stage's momentum relaxation of 0.7 the solid
    # velocity in one cell of the bottom row over the outlet's edge flipped
    # between two states every iteration (dU_s 2.6e-2 U_ref, for 90000
    # iterations). The preset's SIMPLE.cycleDamping must find the cycle,
    # lower the relaxation, and the run meet the full criterion (measured:
    # 0.7 -> 0.49 at 15015 iterations, cosine -0.9999, -> 0.343 at 29415,
    # converged at 40530; ~5 min on one core).
    import re
    from pathlib import Path

    s = vessel_runs(preset="paper-case3", grid="18x41", phi="20", max_iterations="60000")
    assert s["converged"] is True
    assert_continuity(s)
    log = (Path(s["case_dir"]) / "log.granularTwoPhaseFoam").read_text()
    damped = [float(v) for v in re.findall(r"^Cycle damping: mean cosine .* -> (\S+)$", log, re.M)]
    assert damped and damped[0] == pytest.approx(0.49)
    # only in the last stage, at the case's d0
    last_stage = log.index("Threshold continuation: d0 = 1e-05 1/s")
    assert log.index("Cycle damping: mean cosine") > last_stage
    # the damped factor goes with the fields, so that a resumed run keeps it
    case = Path(s["case_dir"])
    last = max((d for d in case.iterdir() if d.name.isdigit()), key=lambda d: int(d.name))
    cont = (last / "uniform" / "continuation").read_text()
    assert float(re.search(r"^cycleRelaxU\s+(\S+);", cont, re.M).group(1)) == pytest.approx(damped[-1])
    # ... and a resumed run goes on with it
    import shutil

    from foamgran.runner import run_case

    again = tmp_path / "again"
    shutil.copytree(case, again)
    cd = again / "system" / "controlDict"
    cd.write_text(re.sub(r"^endTime\s+\d+;", f"endTime         {int(last.name) + 20};", cd.read_text(), flags=re.M))
    run_case(again, show_progress=False)
    resumed = (again / "log.granularTwoPhaseFoam").read_text()
    assert f"Cycle damping: resumed with momentum relaxation {damped[-1]:g}" in resumed


@pytest.mark.parametrize("np_", [1, 2])
def test_case3_run_again_goes_on_in_the_continuation_stage_it_reached(vessel_runs, tmp_path, np_):
    # `foamgran run` on a case that has results goes on from its last written
    # time (startFrom latestTime). The d0 continuation's stage goes with the
    # fields (<time>/uniform/continuation): the second run must go on at
    # d0 = 1e-3, not start again at 0.1; the first run's log is kept. In
    # parallel the state goes through decomposePar -copyUniform and back.
    import re
    from pathlib import Path

    from foamgran.runner import run_case
    from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

    shipped = json.loads((Path(vessel_runs(preset="paper-case3", grid="18x41")["case_dir"]) / "run.json").read_text())
    cap = int(shipped["stages"][1][1]) + 300  # 300 iterations into d0 = 1e-3
    spec = vessel_spec_from_args(preset="paper-case3", grid="18x41", max_iterations=str(cap))
    case = setup_vessel(tmp_path / "again", spec)
    first = run_case(case, np=np_, show_progress=False)
    assert first.status == "not_converged" and [d for d, _ in first.stages] == [0.1, 0.001]
    assert (case / str(cap) / "uniform" / "continuation").is_file()
    # the converged d0 = 0.1 stage is kept, in parallel reconstructed too
    assert (case / str(first.stages[1][1]) / "P").is_file()
    cd = case / "system" / "controlDict"
    cd.write_text(re.sub(r"^endTime\s+\d+;", f"endTime         {cap + 50};", cd.read_text(), flags=re.M))
    again = run_case(case, np=np_, show_progress=False)
    assert again.iterations == cap + 50 and again.restart_from == cap
    # run.json keeps the case's history: the first run's stages, and the
    # resumed d0 = 1e-3 stage is not a new one
    assert again.stages == first.stages
    assert json.loads((case / "run.json").read_text())["stages"] == first.stages
    assert first.drift and again.drift[: len(first.drift)] == first.drift
    log = (case / "log.granularTwoPhaseFoam").read_text()
    assert f"Continuation resumed at iteration {cap}: stage 1" in log
    assert re.search(r"^Time = (\d+)", log, re.M).group(1) == str(cap + 1)
    assert "Threshold continuation: d0 = 0.1 1/s" in (case / "log.granularTwoPhaseFoam.1").read_text()
    # the velocity scale of the criterion is the first start's, not
    # recomputed from the boundary speeds the solver has since set (the
    # discharge: 2.3x larger, a looser criterion)
    scale = re.compile(r"^Velocity scale U_ref = (\S+) m/s", re.M)
    first_scale = scale.search((case / "log.granularTwoPhaseFoam.1").read_text()).group(1)
    assert scale.search(log).group(1) == first_scale
    assert "(kept from the first start)" in log
    # ... and the resumed run goes on where the first stopped: its first
    # iteration changes the state about as much as the first run's last one
    # did (the viscosity the first run wrote, not one recomputed at the
    # case's d0 = 1e-5 instead of the stage's 1e-3: that kicked dP and
    # d alpha up 1.57x and 1.71x here, 3.4x and 4.8x 500 iterations into
    # the stage; measured now 1.01x and 1.01x, in parallel 1.02x and 0.98x)
    from foamgran.post.logs import VESSEL_CONVERGENCE, convergence_history

    first_log = convergence_history(case / "log.granularTwoPhaseFoam.1", VESSEL_CONVERGENCE)
    again_log = convergence_history(case / "log.granularTwoPhaseFoam", VESSEL_CONVERGENCE)
    for name in ("dP", "dalpha"):
        before, after = first_log[name][-1], again_log[name][0]
        assert after < 1.2 * before, (name, before, after)


def test_case3_level_of_P_does_not_depend_on_the_start(tmp_path, build):
    # Every solid boundary velocity is imposed, so steady solid continuity
    # leaves how much solid the vessel holds free; inlet_load (paper-case3)
    # fixes it by the inlet load. Two starts, at r_s 0.42 (below the inflow
    # packing) and at the inflow packing 0.525, must reach the same column.
    # d0 = 10 1/s converges in ~4000 iterations, and with phi_w = 1.5 deg the
    # walls carry little, so the level shows: without inlet_load the 0.42
    # start ends at 0.45 kPa in the first cell and a 7.8 kPa mean below
    # 0.5 m; with it both starts end at 5.0 kPa and 12.7 kPa.
    import re

    from foamgran.post.dispatch import post_case
    from foamgran.runner import run_case
    from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

    profiles = []
    for start in ("0.42", "0.525"):
        case = tmp_path / f"start{start}"
        setup_vessel(case, vessel_spec_from_args(preset="paper-case3", grid="18x41", d0="10", phi_wall="1.5",
                                                 max_iterations="40000"))
        f = case / "0" / "alpha.solid"
        f.write_text(re.sub(r"^internalField\s+uniform\s+\S+;", f"internalField   uniform {start};",
                            f.read_text(), count=1, flags=re.M))
        assert run_case(case, show_progress=False).converged
        profiles.append(np.array(post_case(case)["axial"]["P_Pa"]))
    a, b = profiles
    assert a[0] == pytest.approx(5000.0, rel=0.01) and b[0] == pytest.approx(5000.0, rel=0.01)
    assert np.max(np.abs(a - b)) / np.max(b) < 5e-3


def test_case2_with_the_papers_volume_stress_matches_the_deviatoric_form(vessel_runs, tmp_path):
    # solid.volumeStress yes is Eq. 8 as printed, 2 eta d with the whole
    # rate; the default drops its volume part (2 eta dev(d)). With case 2's
    # eta = 1.13 Pa s that part is tiny against the bed stress, so the two
    # must agree to well within 0.1 % of max P (measured on 18x41, Newton:
    # 3.3e-6, 8 Newton steps each; SIMPLE: 5.6e-7, 394 against 354 iterations;
    # before the inlet-load level 9.7e-5).
    from foamgran.post.dispatch import post_case
    from foamgran.runner import run_case

    ref = vessel_runs(preset="paper-case2", grid="18x41")
    case = _edited_case(
        tmp_path / "volume", r"volumeStress\s+no;", "volumeStress yes;",
        preset="paper-case2", dictionary="constant/twoPhaseProperties",
    )
    run_case(case, show_progress=False)
    assert "Solid stress: 2 eta d (with its volume part)" in (case / "log.granularTwoPhaseFoam").read_text()
    s = post_case(case)
    assert s["converged"] is True
    got, want = np.array(s["axial"]["P_Pa"]), np.array(ref["axial"]["P_Pa"])
    assert 0 < np.max(np.abs(got - want)) < 1e-3 * np.max(np.abs(want))


def test_case2_inlet_load_level_makes_the_answer_independent_of_the_start(vessel_runs, tmp_path):
    """Every solid boundary speed is imposed, so the r_s transport has a family
    of fixed points that differ in how much solid the vessel holds; the
    preset's inlet-load level (inletLoadShift.H; on Newton the first inflow
    cell's row, vesselNewtonSystem) picks the one whose inflow
    cells carry the inflow's EOS stress. Without it a start at r_s 0.5
    instead of 0.42 converged 26 % of max P higher on 18x41
    (validation/vessel_case2_start.txt)."""
    from foamgran.post.dispatch import post_case
    from foamgran.runner import run_case

    ref = vessel_runs(preset="paper-case2", grid="18x41")
    case = _edited_case(tmp_path / "dense", r"^internalField\s+uniform 0\.42;", "internalField   uniform 0.5;",
                        preset="paper-case2", dictionary="0/alpha.solid")
    assert run_case(case, show_progress=False).converged
    P0, P1 = np.array(ref["axial"]["P_Pa"]), np.array(post_case(case)["axial"]["P_Pa"])
    assert np.max(np.abs(P1 - P0)) < 1e-3 * P0.max()  # Newton: 0 to the digits written, 7 steps; SIMPLE 4.5e-8
    # the first cell row carries the inflow's load: P(r_s = 0.42) by the EOS
    P_in = load_vessel_config(None).eos.pressure(0.42)
    assert P0[0] == pytest.approx(P_in, rel=1e-3)  # 966.1 against 966.1 (without the level: 901)


def test_map_from_carries_the_state_onto_the_same_and_a_finer_grid(vessel_runs, tmp_path):
    """--map-from: the same grid mapped onto itself goes back to the same state
    in fewer iterations (mapFields carries the cell fields; the face fluxes
    are formed again: 181 against 340); the 18x41 answer mapped onto 36x82
    ends at the uniform start's answer, the level being the inflow's (357
    iterations: no faster for case 2; validation/vessel_case2_start.txt).
    On SIMPLE: on Newton the 18x41 answer mapped onto 36x82 diverges (the
    line search fails in the first step)."""
    from foamgran.post.dispatch import post_case
    from foamgran.runner import run_case
    from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

    coarse = Path(vessel_runs(preset="paper-case2", grid="18x41", algorithm="simple")["case_dir"])
    scratch = vessel_runs(preset="paper-case2", grid="36x82", algorithm="simple")
    fine = Path(scratch["case_dir"])
    assert scratch["converged"]
    P0 = np.array(scratch["axial"]["P_Pa"])

    again = setup_vessel(tmp_path / "again", vessel_spec_from_args(preset="paper-case2", grid="36x82", map_from=fine,
                                                                   algorithm="simple"))
    res = run_case(again, show_progress=False)
    assert res.converged and res.iterations < 0.7 * scratch["iterations"]
    P1 = np.array(post_case(again)["axial"]["P_Pa"])
    assert np.max(np.abs(P1 - P0)) < 1e-6 * P0.max()

    mapped = setup_vessel(tmp_path / "mapped",
                          vessel_spec_from_args(preset="paper-case2", grid="36x82", map_from=coarse,
                                                algorithm="simple"))
    meta = json.loads((mapped / "foamgran.json").read_text())["parameters"]["map_from"]
    assert meta["case"] == str(coarse.resolve()) and meta["d0"] is None
    res = run_case(mapped, show_progress=False)
    s = post_case(mapped)
    assert res.converged
    assert_continuity(s)
    P2 = np.array(s["axial"]["P_Pa"])
    # 6.2e-8; the preset's criterion leaves 1.3e-4 of max P to a run
    # converged 100x tighter (72x164, vessel_case2_grids.txt), the bound here
    assert np.max(np.abs(P2 - P0)) < 1e-4 * P0.max()
