"""Bad input: one line naming the parameter, exit code 2, nothing written."""

from __future__ import annotations

import os
import subprocess
import sys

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
        (["--regularisation", "soft"], "--regularisation"),
        (["--algorithm", "picard"], "--algorithm"),
        (["--bogus"], "unrecognized arguments"),
    ],
)
def test_setup_channel_bad_input(tmp_path, flags, needle):
    case = tmp_path / "c"
    r = foamgran("setup", "channel", case, *flags)
    assert_one_line_error(r, needle)
    assert not case.exists()
    assert list(tmp_path.iterdir()) == []  # no temp folder left either


@pytest.mark.skipif(not HAVE_OPENFOAM, reason="needs OpenFOAM: setup checks for it before the case folder")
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


def no_build_env(tmp_path) -> dict[str, str]:
    """An empty build area, no OpenFOAM source and no way to fetch it: the
    `apt-get source` the build would run fails at once, as on a machine
    without a deb-src entry (the real one downloads 45 MB each time)."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    apt = bin_dir / "apt-get"
    apt.write_text("#!/bin/sh\necho \"E: You must put some 'deb-src' URIs in your sources.list\" >&2\nexit 100\n")
    apt.chmod(0o755)
    return dict(os.environ, FOAMGRAN_DATA=str(tmp_path / "data"), FOAMGRAN_OPENFOAM_SRC=str(tmp_path / "nosrc"),
                PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}")


@pytest.mark.skipif(not HAVE_OPENFOAM, reason="needs OpenFOAM to get past the runtime check")
def test_built_solver_missing(tmp_path):
    # An empty build area and no headers/wmake to be had: nothing can be built
    case = tmp_path / "c"
    r = foamgran("setup", "channel", case, env=no_build_env(tmp_path))
    assert_one_line_error(r, "apt-get")
    assert not case.exists()


@pytest.mark.solver  # the build fixture
@pytest.mark.skipif(not HAVE_OPENFOAM, reason="needs a real case")
def test_run_without_build_and_post_without_run(tmp_path, build):
    case = tmp_path / "c"
    r = foamgran("setup", "channel", case, "--cells", "8x24")
    assert r.returncode == 0, r.stderr
    r = foamgran("post", case)
    assert_one_line_error(r, "has not been run")
    r = foamgran("run", case, env=no_build_env(tmp_path))
    assert_one_line_error(r, "apt-get")
    assert not (case / "run.json").exists()


def test_run_and_post_on_missing_case(tmp_path):
    assert_one_line_error(foamgran("run", tmp_path / "nope"), "does not exist")
    assert_one_line_error(foamgran("post", tmp_path / "nope"), "does not exist")
    (tmp_path / "plain").mkdir()
    assert_one_line_error(foamgran("run", tmp_path / "plain"), "not a foamgran case")


@pytest.mark.parametrize(
    "flags, needle",
    [
        (["--preset", "paper-case9"], "--preset"),
        (["--preset", "paper-case2", "--phi", "30"], "--phi"),
        (["--phi", "95"], "--phi"),
        (["--phi", "30", "--phi-wall", "40"], "--phi-wall"),
        (["--preset", "paper-case2", "--d0", "1e-3"], "--d0"),
        (["--preset", "paper-case2", "--regularisation", "smooth"], "--regularisation"),
        (["--regularisation", "Smooth"], "--regularisation"),
        (["--eta-interpolation", "cubic"], "--eta-interpolation"),
        (["--preset", "paper-case2", "--eta-interpolation", "harmonic"], "--eta-interpolation"),
        (["--d0", "0"], "--d0"),
        (["--d0", "fast"], "--d0"),
        (["--max-iterations", "0"], "--max-iterations"),
        (["--max-iterations", "lots"], "--max-iterations"),
        (["--grid", "2x3"], "--grid"),
        (["--grid", "36by82"], "--grid"),
        (["--config", "/nonexistent/vessel.toml"], "--config"),
        (["--solver", "icoFoam"], "--solver"),
        (["--solver", "coupled", "--regularisation", "max"], "--regularisation"),
        (["--solver", "coupled", "--map-from", "/nonexistent/case"], "--map-from"),
        (["--solver", "coupled", "--wall-cell-shear", "no-slip"], "--wall-cell-shear"),
        (["--wall-cell-shear", "without-slip"], "--wall-cell-shear"),  # granularTwoPhaseFoam has no such choice
        (["--petsc", "ksp_type=gmres"], "--petsc"),  # PETSc options are for --algorithm newton
        (["--solver", "coupled", "--petsc", "ksp_type=gmres"], "--petsc"),
        (["--algorithm", "newton", "--petsc", "-ksp_type gmres"], "--petsc"),
    ],
)
def test_setup_vessel_bad_input(tmp_path, flags, needle):
    case = tmp_path / "v"
    r = foamgran("setup", "vessel", case, *flags)
    assert_one_line_error(r, needle)
    assert not case.exists()
    assert list(tmp_path.iterdir()) == []


def test_vessel_config_field_errors(tmp_path):
    from foamgran.paths import REPO_ROOT

    text = (REPO_ROOT / "foamgran" / "data" / "vessel_default.toml").read_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("radius = 0.195", "radius = -0.195"))
    case = tmp_path / "v"
    r = foamgran("setup", "vessel", case, "--config", bad)
    assert_one_line_error(r, "radius")
    assert not case.exists()


@pytest.mark.parametrize("value", ["0", "-1", "1.5", "65", '"three"', "true", "nan"])
def test_vessel_azimuthal_cells_errors(tmp_path, value):
    from foamgran.vessel.config import DEFAULT_CONFIG

    bad = tmp_path / "bad.toml"
    text = DEFAULT_CONFIG.read_text()
    bad.write_text(text.replace("\nwedge_angle = ", f"\nazimuthal_cells = {value}\nwedge_angle = ", 1))
    case = tmp_path / "v"
    r = foamgran("setup", "vessel", case, "--config", bad)
    assert_one_line_error(r, "vessel.azimuthal_cells")
    assert not case.exists()


def test_vessel_sector_refused_by_the_coupled_solver(tmp_path):
    from foamgran.vessel.config import DEFAULT_CONFIG

    cfg = tmp_path / "sector.toml"
    cfg.write_text(DEFAULT_CONFIG.read_text().replace("\nwedge_angle = ", "\nazimuthal_cells = 3\nwedge_angle = ", 1))
    case = tmp_path / "v"
    r = foamgran("setup", "vessel", case, "--config", cfg, "--solver", "coupled")
    assert_one_line_error(r, "vessel.azimuthal_cells: the coupled solver works on the axisymmetric wedge only")
    assert not case.exists()


@pytest.mark.parametrize(
    "content, needle",
    [
        (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xfe", "is not UTF-8"),  # a binary file
        ("[vessel]\nheight = 12.5\n".encode("utf-16"), "is not UTF-8"),  # text, but not UTF-8
        (b"[vessel\nheight = 12.5\n", "is not valid TOML"),
        (b"[vessel]\nheight = = 12.5\n", "is not valid TOML"),
        (b"[vessel]\nheight = 1\x00\n", "is not valid TOML"),  # UTF-8, but a control character
    ],
)
def test_vessel_config_not_utf8_or_toml(tmp_path, content, needle):
    bad = tmp_path / "bad.toml"
    bad.write_bytes(content)
    case = tmp_path / "v"
    r = foamgran("setup", "vessel", case, "--config", bad)
    assert_one_line_error(r, "--config")
    assert needle in r.stderr and str(bad) in r.stderr, r.stderr
    assert not case.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]


def test_study_and_sweep_bad_input(tmp_path):
    assert_one_line_error(foamgran("study", "paper", tmp_path / "s", "--jobs", "0"), "--jobs")
    assert_one_line_error(foamgran("sweep", "channel", tmp_path / "w"), "--vary")
    assert_one_line_error(foamgran("sweep", "tank", tmp_path / "w", "--vary", "phi=1"), "KIND")
    assert_one_line_error(foamgran("sweep", "channel", tmp_path / "w", "--vary", "phi"), "--vary")
    assert_one_line_error(foamgran("sweep", "channel", tmp_path / "w", "--vary", "phi=1", "--output", "bogus"),
                          "--output")
    # every case's setup flags are checked before any case is written
    assert_one_line_error(foamgran("sweep", "channel", tmp_path / "w", "--vary", "phi=10,abc"), "--phi")
    assert_one_line_error(foamgran("sweep", "channel", tmp_path / "w", "--vary", "phi=10",
                                   "--set", "max-iterations=5"), "--max-iterations")
    assert_one_line_error(foamgran("sweep", "vessel", tmp_path / "w", "--vary", "grid=18x41,3x3"), "--grid")
    assert not (tmp_path / "w").exists()
