"""`setup vessel --map-from`: which stage a mapped state belongs to, where the
continuation then starts, and the errors for a source that cannot be mapped."""

from __future__ import annotations

import json

import pytest
from test_cli_errors import assert_one_line_error, foamgran

from foamgran.errors import UserError
from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.initial import REQUIRED_FIELDS, continuation_start, mapped_start, stage_d0_at

# run.json stages of a resumed 36x82 run: 0.0125 from 60000, converged at 74534, ...
STAGES = [[0.0125, 60000], [0.00625, 74534], [0.003125, 101247]]


def test_stage_of_a_mapped_state():
    assert stage_d0_at(STAGES, 60000) == 0.0125  # the run's first stage, resumed there
    assert stage_d0_at(STAGES, 70000) == 0.0125
    assert stage_d0_at(STAGES, 74534) == 0.0125  # kept: the converged 0.0125 stage
    assert stage_d0_at(STAGES, 74535) == 0.00625
    assert stage_d0_at(STAGES, 101247) == 0.00625
    assert stage_d0_at(STAGES, 122510) == 0.003125
    assert stage_d0_at(STAGES, 100) is None  # before any stage


def test_continuation_starts_at_the_mapped_stage():
    assert continuation_start(0.1, 1e-5, 0.0125) == 0.0125
    assert continuation_start(0.1, 1e-5, None) == 0.1  # unknown stage: from the start
    assert continuation_start(0.1, 1e-5, 1.0) == 0.1  # never above the preset's start
    assert continuation_start(0.1, 1e-3, 1e-5) == 0.0  # already at the case's d0
    assert continuation_start(0.0, 1e-5, 0.0125) == 0.0  # no continuation in the new case


def _fake_case(root, kind="vessel", times=("0", "13250"), fields=REQUIRED_FIELDS, stages=None, zones=None):
    cfg = load_vessel_config(None).to_dict()
    if zones is not None:
        cfg["zones"] = zones
    root.mkdir()
    params = {"rheology": "MohrCoulomb", "d0": 1e-5, "config": cfg}
    (root / "foamgran.json").write_text(json.dumps({"kind": kind, "parameters": params}))
    for t in times:
        (root / t).mkdir()
        for f in fields:
            (root / t / f).write_text("")
    if stages is not None:
        (root / "run.json").write_text(json.dumps({"stages": stages}))
    return root, load_vessel_config(None).to_dict()


def test_mapped_start_reads_the_stage_of_the_time(tmp_path):
    src, cfg = _fake_case(tmp_path / "src", times=("0", "13250", "18572", "20000"),
                          stages=[[0.1, 0], [0.05, 13250], [0.025, 18572]])
    latest = mapped_start(src, cfg)
    assert (latest.time, latest.d0) == ("20000", 0.025)
    kept = mapped_start(src / "13250", cfg)
    assert (kept.case, kept.time, kept.d0) == (src.resolve(), "13250", 0.1)


@pytest.mark.parametrize(
    "make, needle",
    [
        (lambda p: p / "missing", "is not a folder"),
        (lambda p: (p / "plain").mkdir() or p / "plain", "is not a foamgran case"),
        (lambda p: _fake_case(p / "ch", kind="channel")[0], "is a channel case"),
        (lambda p: _fake_case(p / "other", zones=[])[0], "another vessel"),
        (lambda p: _fake_case(p / "new", times=("0",))[0], "has no results yet"),
        (lambda p: _fake_case(p / "part", fields=("U.solid",))[0], "lacks"),
    ],
)
def test_unmappable_sources(tmp_path, make, needle):
    source = make(tmp_path)
    with pytest.raises(UserError, match=needle) as e:
        mapped_start(source, load_vessel_config(None).to_dict())
    assert str(e.value).startswith("--map-from:")


def test_setup_refuses_an_unmappable_source_and_writes_nothing(tmp_path):
    case = tmp_path / "c"
    r = foamgran("setup", "vessel", case, "--map-from", tmp_path / "nowhere")
    assert_one_line_error(r, "--map-from")
    assert not case.exists()
    assert list(tmp_path.iterdir()) == []
