"""Shared fixtures: the solver build, and a helper to run the CLI in-process."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from foamgran.cli import main

HAVE_OPENFOAM = shutil.which("blockMesh") is not None


def zoned_config(out: Path, radius: float = 0.05, height: float = 0.3) -> Path:
    """The default case file with fixed-size source zones for inlets 1 and 2
    (README: the coupled solver's 72x164 set-up), written to out."""
    from foamgran.vessel.config import DEFAULT_CONFIG

    text = DEFAULT_CONFIG.read_text()
    for port in ("[ports.inlet1]\n", "[ports.inlet2]\n"):
        assert port in text, port
        text = text.replace(port, f"{port}zone_radius = {radius}\nzone_height = {height}\n")
    out.write_text(text)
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
