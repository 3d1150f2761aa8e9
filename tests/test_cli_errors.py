"""Bad input: one line naming the parameter, exit code 2, nothing written."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import HAVE_OPENFOAM


def foamgran(*args, env=None, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "foamgran", *map(str, args)],
        capture_output=True, text=True, env=env, cwd=cwd, timeout=600,
    )


def assert_one_line_error(r: subprocess.CompletedProcess, needle: str) -> None:
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, r.stderr
    assert "Traceback" not in r.stderr
    assert needle in lines[0], lines[0]


@pytest.mark.parametrize(
    "flags, needle",
    [
        (["--phi", "95"], "--phi"),
        (["--phi", "-5"], "--phi"),
        (["--phi", "20", "--phi-wall", "30"], "--phi-wall"),
        (["--width", "0"], "--width"),
        (["--height", "-12"], "--height"),
        (["--cells", "48-144"], "--cells"),
        (["--cells", "2x8"], "--cells"),
        (["--bogus"], "unrecognized arguments"),
    ],
)
def test_setup_channel_bad_input(tmp_path, flags, needle):
    case = tmp_path / "c"
    r = foamgran("setup", "channel", case, *flags)
    assert_one_line_error(r, needle)
    assert not case.exists()
    assert list(tmp_path.iterdir()) == []  # no temp folder left either


def test_existing_case_left_untouched(tmp_path):
    case = tmp_path / "c"
    case.mkdir()
    (case / "mine.txt").write_text("user data")
    r = foamgran("setup", "channel", case)
    assert_one_line_error(r, "--force")
    assert [p.name for p in case.iterdir()] == ["mine.txt"]
    assert (case / "mine.txt").read_text() == "user data"


def test_openfoam_missing(tmp_path):
    env = dict(os.environ, PATH=str(tmp_path))  # nothing on PATH
    case = tmp_path / "c"
    r = foamgran("setup", "channel", case, env=env)
    assert_one_line_error(r, "OpenFOAM")
    assert not case.exists()


@pytest.mark.skipif(not HAVE_OPENFOAM, reason="needs OpenFOAM to get past the runtime check")
def test_built_solver_missing(tmp_path):
    # An empty build area and no headers/wmake: nothing can be built
    env = dict(os.environ, FOAMGRAN_DATA=str(tmp_path / "data"), FOAMGRAN_OPENFOAM_SRC=str(tmp_path / "nosrc"))
    case = tmp_path / "c"
    r = foamgran("setup", "channel", case, env=env)
    assert_one_line_error(r, "headers/wmake")
    assert not case.exists()


@pytest.mark.skipif(not HAVE_OPENFOAM, reason="needs a real case")
def test_run_without_build_and_post_without_run(tmp_path, build):
    case = tmp_path / "c"
    r = foamgran("setup", "channel", case, "--cells", "8x24")
    assert r.returncode == 0, r.stderr
    r = foamgran("post", case)
    assert_one_line_error(r, "has not been run")
    env = dict(os.environ, FOAMGRAN_DATA=str(tmp_path / "data"), FOAMGRAN_OPENFOAM_SRC=str(tmp_path / "nosrc"))
    r = foamgran("run", case, env=env)
    assert_one_line_error(r, "headers/wmake")
    assert not (case / "run.json").exists()


def test_run_and_post_on_missing_case(tmp_path):
    assert_one_line_error(foamgran("run", tmp_path / "nope"), "does not exist")
    assert_one_line_error(foamgran("post", tmp_path / "nope"), "does not exist")
    (tmp_path / "plain").mkdir()
    assert_one_line_error(foamgran("run", tmp_path / "plain"), "not a foamgran case")
