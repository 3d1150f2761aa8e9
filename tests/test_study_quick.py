"""`foamgran study paper --quick`: the whole paper on coarse grids, the report, the files."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from conftest import assert_continuity, cli

pytestmark = pytest.mark.solver


def test_study_writes_report_and_json(study):
    out, rc, s = study
    html = (out / "report.html").read_text()
    assert html.startswith("<!doctype html>")
    # every figure named in study.json is embedded, and they carry the paper's numbers
    for name in s["figures"]:
        assert name in html
    assert html.count("data:image/png;base64,") == len(s["figures"])
    assert {"fig03_velocity_profiles.png", "fig04_pressure_width.png", "fig05_pressure_phi.png"} <= set(s["figures"])
    assert all(re.match(r"(fig\d\d_|operator_)", n) for n in s["figures"])
    # the claims table: every statement has a status, and none is hidden
    assert len(s["claims"]) >= 12  # every statement is listed, run or not
    assert {c["status"] for c in s["claims"]} <= {"reproduced", "differs", "not run"}
    channel = [c for c in s["claims"] if "phi = 0" in c["statement"] or "proportional" in c["statement"]]
    assert channel and all(c["status"] == "reproduced" for c in channel)
    # a value says which run and grid it comes from
    assert all(re.search(r"channel_D\d_phi\d+ \d+x\d+", c["basis"]) for c in channel)
    assert {c["grid"] for c in s["cases"] if c["name"] == "vessel_case2"} == {"18x41"}
    # the exit code says whether every case converged
    assert rc == (0 if all(c["converged"] for c in s["cases"]) else 1)


def test_resume_reuses_finished_cases(study, capsys):
    out, _, s = study
    cli("study", "paper", out, "--quick", "--jobs", "2", capsys=capsys)
    s2 = json.loads((out / "study.json").read_text())
    done = {c["name"]: c["status"] for c in s["cases"] if c["status"] not in ("setup_failed", "failed")}
    again = {c["name"]: c for c in s2["cases"]}
    assert done
    for name, status in done.items():
        assert again[name]["message"].startswith("reused") and again[name]["status"] == status


def test_every_case_opens_in_paraview(study):
    # every case of the study has results (a capped run too: its last written
    # time) that ParaView's reader opens, in the case and in its VTK export
    import pyvista as pv

    out, _, s = study
    opened = []
    for c in s["cases"]:
        folder = Path(c["folder"])
        summary = json.loads((folder / "post" / "summary.json").read_text())
        assert summary.get("time") is not None, c["name"]
        r = pv.OpenFOAMReader(str(folder / "case.foam"))
        r.set_active_time_value(r.time_values[-1])
        names = set(r.read()["internalMesh"].cell_data.keys())
        want = {"P", "U"} if c["kind"] == "channel" else {"P", "p", "alpha.solid", "U.solid", "U.liquid"}
        assert want <= names, (c["name"], names)
        vtm = sorted((folder / "VTK").glob("*.vtm"))
        assert vtm, c["name"]
        assert want <= set(pv.read(vtm[-1])["internal"].cell_data.keys())
        opened.append(c["name"])
    assert s["cases"] and len(opened) == len(s["cases"])


def test_mohr_coulomb_vessel_flows_without_jamming(study):
    # paper-case3 runs on the coupled solver (plan.py) and converges to the
    # paper's d0 = 1e-5 on 18x41 in --quick too (341 Newton iterations): the
    # bed stays far from the r_s bound 0.8, the chips move down everywhere on
    # mid-radius and both phases balance at the boundaries, and the case-3
    # statements of the paper are evaluated, none "not run"
    out, rc, s = study
    case = next(c for c in s["cases"] if c["name"] == "vessel_case3")
    assert case["status"] == "converged", case["status"]
    summ = json.loads((Path(case["folder"]) / "post" / "summary.json").read_text())
    assert summ["parameters"]["solver"] == "coupled"
    ax = summ["axial"]
    # a jam sits at the bound 0.8; a column the walls carry never packs
    # beyond the chips' inflow packing (0.525, the EOS inverse of 5 kPa)
    assert max(ax["r_s"]) < 0.55
    assert min(ax["v_s_m_s"]) > 0
    assert_continuity(summ)
    case3 = [c for c in s["claims"] if c["statement"].startswith("case 3") or "(vessel)" in c["statement"]]
    assert len(case3) == 4 and all(c["status"] != "not run" for c in case3), case3
    assert rc == 0 and all(c["converged"] for c in s["cases"])


def test_grid_study_runs_the_viscous_case(study):
    # --quick runs the grid study on paper-case2 at 18x41, 36x82 and 54x123
    # (all converge; 27x62, before, puts the 0.3 m source zones in 0.37 m of
    # cells: plan.QUICK_GRID_STUDY). The paper's criterion is for its four
    # grids, so the claim stays "not run" here; the numbers must still show a
    # converging sequence: the p difference without the hydrostatic head
    # changes less from 36x82 to 54x123 than from 18x41 to 36x82, both under
    # the paper's 30 % first step (measured on Newton 6.4 % and 1.4 %; on
    # SIMPLE 5.1 % and 1.3 %). The case-2 runs are Newton's (plan.CASE2): 8, 8
    # and 9 Newton steps measured.
    _, _, s = study
    g = s["grid_study"]
    assert g["preset"] == "paper-case2" and g["grids"] == ["18x41", "36x82", "54x123"]
    assert all(g["converged"])
    case2 = [c for c in s["cases"] if c["name"].startswith("vessel_case2")]
    assert len(case2) == 3
    for c in case2:
        summ = json.loads((Path(c["folder"]) / "post" / "summary.json").read_text())
        assert summ["parameters"]["algorithm"] == "newton" and c["iterations"] <= 15, (c["name"], c["iterations"])
    d = g["dp_excess"]
    first, second = abs(d[1] / d[0] - 1), abs(d[2] / d[1] - 1)
    assert second < first < 0.3
    assert g["gci_dp"]["order"] is not None
    row = next(c for c in s["claims"] if c["statement"].startswith("grid:"))
    assert row["status"] == "not run" and "paper-case2" in row["ours"]
    assert row["basis"] == "paper-case2 on 18x41, 36x82, 54x123"
