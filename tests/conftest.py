"""Shared fixtures: the solver build, and a helper to run the CLI in-process."""

from __future__ import annotations

import copy
import json
import re
import shutil
from pathlib import Path

import pytest

from foamgran.cli import main

HAVE_OPENFOAM = shutil.which("blockMesh") is not None

# granularTwoPhaseFoam's own test of convergence (SIMPLE.convergence.imbalance,
# tol_imbalance in templates/vessel/system/fvSolution) bounds each phase's
# cell-by-cell continuity error by it. That error bounds the boundary imbalance
# as well (|in - out| = |sum of div| <= sum of |div|), which for the solid holds
# by construction under the controlled discharge (massBalance.H)
CONTINUITY_TOL = 1e-3


def set_newton_entry(case: Path, text: str) -> None:
    """Put `text` at the top of the Newton dictionary of system/fvSolution."""
    f = case / "system" / "fvSolution"
    s = f.read_text()
    f.write_text(re.sub(r"^Newton\n\{\n", "Newton\n{\n    " + text + "\n", s, count=1, flags=re.MULTILINE))


def run_solver(case: Path, build, *args: str, solver: str = "granularSimpleFoam") -> str:
    """The solver run by hand (no runner): its log."""
    import subprocess

    from foamgran import toolchain

    r = subprocess.run([str(build.solver(solver)), *args], cwd=case, env=toolchain.run_env(build),
                       capture_output=True, text=True, timeout=600, check=False)
    assert r.returncode == 0, r.stdout[-3000:]
    return r.stdout


def mpirun_solver(case: Path, build, np_: int, solver: str = "granularSimpleFoam") -> str:
    """The solver run by hand on np_ ranks of a decomposed case: its log."""
    import os
    import subprocess

    from foamgran import toolchain

    cmd = ["mpirun", *(["--allow-run-as-root"] if os.geteuid() == 0 else []), "--oversubscribe", "-np", str(np_),
           str(build.solver(solver)), "-parallel"]
    r = subprocess.run(cmd, cwd=case, env=toolchain.run_env(build), capture_output=True, text=True, timeout=600,
                       check=False)
    assert r.returncode == 0, r.stdout[-3000:]
    return r.stdout


def solver_log(case: Path, build, np_: int = 1, solver: str = "granularSimpleFoam") -> str:
    """The solver run by hand on the case's latest time, serial, or decomposed
    into np_ slabs along y (as `foamgran run --np`) and run on np_ ranks: its log."""
    from foamgran import toolchain
    from foamgran.casefiles import run_utility

    if np_ == 1:
        return run_solver(case, build, solver=solver)
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        f"numberOfSubdomains {np_};\nmethod simple;\ncoeffs {{ n (1 {np_} 1); delta 0.001; }}\n")
    run_utility(["decomposePar", "-force", "-latestTime"], case, toolchain.run_env(build), "log.decomposePar")
    return mpirun_solver(case, build, np_, solver=solver)


def jacobian_difference(log: str) -> float:
    """||J - Jfd||_F/||J||_F of a `Newton { check jacobian; }` run's log: the
    coloured Jacobian against PETSc's full finite-difference one."""
    m = re.search(r"\|\|J - Jfd\|\|_F/\|\|J\|\|_F = (\S+), \|\|J - Jfd\|\|_F = (\S+)", log)
    assert m, log[-2000:]
    return float(m.group(1).rstrip(","))


def pattern_difference(log: str) -> tuple[int, int, float]:
    """(colours of the system's pattern, colours of the whole stencil, ||J -
    J_stencil||_F/||J_stencil||_F) of a `Newton { check jacobian; }` log."""
    m = re.search(r"the pattern \((\d+) colours\) against the whole stencil \((\d+) colours\): "
                  r"\|\|J - J_stencil\|\|_F/\|\|J_stencil\|\|_F = (\S+)", log)
    assert m, log[-2000:]
    return int(m.group(1)), int(m.group(2)), float(m.group(3))


def check_jacobian(case: Path, build, tmp_path: Path, np_: int = 1, check: str = "jacobian") -> str:
    """The log of `Newton { check jacobian; }` (or `check pattern;`, the
    comparison with the whole stencil only) on a copy of the vessel case
    (decomposed into np_ slabs along y if np_ > 1, as `foamgran run --np`)."""
    copy = tmp_path / "check"
    shutil.copytree(case, copy, ignore=shutil.ignore_patterns("processor*"))
    set_newton_entry(copy, f"check {check};")
    return solver_log(copy, build, np_, solver="granularTwoPhaseFoam")


def assert_continuity(s: dict, tol: float = CONTINUITY_TOL) -> None:
    """summary.json reports each phase's cell-by-cell continuity error
    (mass_balance.<phase>.continuity), and it is below tol."""
    for phase in ("solid", "liquid"):
        err = s["mass_balance"][phase]["continuity"]
        assert err is not None and 0 <= err < tol, (phase, err)


def zoned_config(out: Path, radius: float, height: float) -> Path:
    """The default case file with source zones of this size (m) for inlets 1
    and 2, written to out."""
    from foamgran.vessel.config import DEFAULT_CONFIG, source_zone_text

    out.write_text(source_zone_text(DEFAULT_CONFIG.read_text(), (radius, height)))
    return out


def point_source_text() -> str:
    """The default case file without source zones for inlets 1 and 2 (the cells
    within the pipe radius in one cell layer)."""
    from foamgran.vessel.config import DEFAULT_CONFIG, source_zone_text

    return source_zone_text(DEFAULT_CONFIG.read_text(), None)


def point_source_config(out: Path) -> Path:
    """point_source_text(), written to out."""
    out.write_text(point_source_text())
    return out


def cli(*args: str | Path, capsys=None) -> tuple[int, str, str]:
    """Run `foamgran ARGS` in-process; returns (exit code, stdout, stderr)."""
    rc = main([str(a) for a in args])
    out, err = capsys.readouterr() if capsys else ("", "")
    return rc, out, err


@pytest.fixture(scope="session")
def build():
    if not HAVE_OPENFOAM:
        pytest.skip("OpenFOAM (blockMesh) not installed: run ./scripts/bootstrap.sh")
    from foamgran import toolchain

    return toolchain.ensure_built()


@pytest.fixture(scope="session")
def study(build, tmp_path_factory):
    """(OUTDIR, exit code, study.json) of one `foamgran study paper --quick`
    run, shared by every test file that reads the study or its report."""
    out = tmp_path_factory.mktemp("study")
    rc = cli("study", "paper", out, "--quick", "--jobs", "2")[0]
    return out, rc, json.loads((out / "study.json").read_text())


def _spec_key(kind: str, flags: dict) -> tuple[str, str]:
    """(kind, the filled-in spec as JSON): the flags' spec after the defaults
    are filled in, so that two flag sets naming the same case share one run.
    A vessel spec holds its solver and the vessel read from its case file (the
    file's path is left out: two copies of one file are one case)."""
    if kind == "channel":
        from foamgran.channel.spec import channel_spec_from_args

        d = channel_spec_from_args(**flags).to_dict()
    else:
        from foamgran.vessel.setup import vessel_spec_from_args

        d = vessel_spec_from_args(**flags).to_dict()
        d.pop("config_file")
    return kind, json.dumps(d, sort_keys=True, default=str)


@pytest.fixture(scope="session")
def case_runs(build, tmp_path_factory):
    """case_runs(kind, np=1, **flags): the posted summary (and "case_dir") of a
    channel or vessel case set up with these setup flags and run as set up on
    np MPI ranks, once per session whichever test file asks first. For the
    tests that only read a run's results: a test that stops, resumes or edits
    a case runs its own."""
    from foamgran.channel.setup import setup_channel
    from foamgran.channel.spec import channel_spec_from_args
    from foamgran.post.dispatch import post_case
    from foamgran.runner import run_case
    from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args

    root = tmp_path_factory.mktemp("runs")
    cache: dict[tuple[str, str], dict] = {}

    def get(kind: str, np: int = 1, **flags) -> dict:
        key = (*_spec_key(kind, flags), np)
        if key not in cache:
            name = "_".join(f"{k}{Path(v).name if isinstance(v, Path) else v}"
                            for k, v in sorted((flags | ({"np": np} if np > 1 else {})).items()))
            case = root / f"{kind}{len(cache)}_{name}".replace(".", "p")
            if kind == "channel":
                setup_channel(case, channel_spec_from_args(**flags))
            else:
                setup_vessel(case, vessel_spec_from_args(**flags))
            run_case(case, np=np, show_progress=False)
            cache[key] = post_case(case) | {"case_dir": str(case)}
        return copy.deepcopy(cache[key])

    return get


@pytest.fixture(scope="session")
def channel_runs(case_runs):
    """channel_runs(**flags): case_runs("channel", ...)."""
    return lambda **flags: case_runs("channel", **flags)


@pytest.fixture(scope="session")
def vessel_runs(case_runs):
    """vessel_runs(**flags): case_runs("vessel", ...), flags as vessel_spec_from_args's."""
    return lambda **flags: case_runs("vessel", **flags)
