"""ParaView export: foamToVTK (XML .vtm/.vtu in v1912), checked with meshio."""

from __future__ import annotations

import subprocess
from pathlib import Path

import meshio

from ..errors import UserError


def export_vtk(case: Path, env: dict[str, str], expect: tuple[str, ...]) -> dict:
    """Write VTK/ for the latest time and confirm the internal mesh holds `expect`."""
    with open(case / "log.foamToVTK", "w") as log:
        r = subprocess.run(["foamToVTK", "-latestTime"], cwd=case, env=env, stdout=log, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise UserError(f"foamToVTK failed; see {case / 'log.foamToVTK'}")
    vtus = sorted((case / "VTK").rglob("internal.vtu"))
    if not vtus:
        raise UserError(f"foamToVTK wrote no internal.vtu under {case / 'VTK'}")
    mesh = meshio.read(vtus[-1])
    names = sorted(mesh.cell_data.keys())
    missing = [f for f in expect if f not in names]
    if missing:
        raise UserError(f"VTK export {vtus[-1]} lacks fields {missing}")
    return {
        "internal": str(vtus[-1].relative_to(case)),
        "series": [str(p.relative_to(case)) for p in sorted((case / "VTK").glob("*.vtm"))],
        "cells": int(sum(len(c.data) for c in mesh.cells)),
        "fields": names,
    }
