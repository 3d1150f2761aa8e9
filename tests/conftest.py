"""Shared fixtures: the solver build, and a helper to run the CLI in-process."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from foamgran.cli import main

HAVE_OPENFOAM = shutil.which("blockMesh") is not None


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
def channel_runs(build, tmp_path_factory):
    """Run (once per session) channel cases keyed by their CLI flags."""
    from foamgran.channel.setup import setup_channel
    from foamgran.channel.spec import channel_spec_from_args
    from foamgran.post.dispatch import post_case
    from foamgran.runner import run_case

    root = tmp_path_factory.mktemp("channel")
    cache: dict[tuple, dict] = {}

    def get(**flags) -> dict:
        key = tuple(sorted(flags.items()))
        if key not in cache:
            name = "_".join(f"{k}{v}" for k, v in key) or "default"
            case = root / name.replace(".", "p")
            setup_channel(case, channel_spec_from_args(**flags))
            run_case(case, show_progress=False)
            cache[key] = post_case(case) | {"case_dir": str(case)}
        return cache[key]

    return get
