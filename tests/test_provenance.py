"""The provenance header of benchmark and validation outputs."""

from __future__ import annotations

import datetime
import json
import re
import shutil
import socket
import subprocess
from pathlib import Path

import pytest

from foamgran.provenance import commit, header_line, is_output, provenance

HAS_GIT = shutil.which("git") is not None


def test_provenance_has_date_commit_load_and_cores() -> None:
    prov = provenance()
    date = datetime.datetime.fromisoformat(prov["date"])
    assert date.tzinfo is not None
    assert abs((datetime.datetime.now(datetime.UTC) - date).total_seconds()) < 60
    assert re.fullmatch(r"[0-9a-f]{4,40}(\+dirty)?|unknown", prov["commit"])
    assert len(prov["load_average"]) == 3 and all(v >= 0 for v in prov["load_average"])
    assert prov["nproc"] >= 1
    json.dumps(prov)  # JSON-ready


def test_header_line_names_each_field_and_no_host() -> None:
    prov = {"date": "2026-12-23T22:40:00+00:00", "commit": "ee3a019+dirty",
            "load_average": [1.23, 0.98, 0.5], "nproc": 2}
    line = header_line(prov)  # type: ignore[arg-type]
    assert line == "# 2026-12-23T22:40:00+00:00, commit ee3a019+dirty, load average 1.2 / 1.0 / 0.5 on 2 cores"
    host = socket.gethostname()
    if len(host) >= 4:  # a shorter name could occur by chance
        assert host not in header_line(provenance())


def test_outputs_do_not_count_as_code() -> None:
    assert is_output("benchmarks/channel_speed.txt")
    assert is_output("validation/vessel_case3_phi_sweep.csv")
    assert not is_output("benchmarks/channel_speed.py")
    assert not is_output("foamgran/runner.py")
    assert not is_output("README.md")


def test_commit_outside_a_checkout_is_unknown(tmp_path: Path) -> None:
    assert commit(tmp_path) == "unknown"


@pytest.mark.skipif(not HAS_GIT, reason="git is not installed")
def test_commit_is_dirty_only_for_code(tmp_path: Path) -> None:
    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(tmp_path), *args], capture_output=True, text=True,
                              check=True).stdout.strip()

    git("init", "-q")
    (tmp_path / "benchmarks").mkdir()
    (tmp_path / "benchmarks" / "speed.py").write_text("print(1)\n")
    (tmp_path / "benchmarks" / "speed.txt").write_text("1\n")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "init")
    head = git("rev-parse", "--short", "HEAD")
    assert commit(tmp_path) == head
    (tmp_path / "benchmarks" / "speed.txt").write_text("2\n")  # a rewritten output
    assert commit(tmp_path) == head
    (tmp_path / "benchmarks" / "speed.py").write_text("print(2)\n")
    assert commit(tmp_path) == head + "+dirty"
    assert commit(tmp_path / "benchmarks") == "unknown"  # not the top of the checkout
