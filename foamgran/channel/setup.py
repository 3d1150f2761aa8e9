"""`foamgran setup channel`: render templates/channel and mesh it."""

from __future__ import annotations

from pathlib import Path

from .. import toolchain
from ..casefiles import check_settings, create_case, render_tree, run_utility
from ..paths import TEMPLATES_DIR
from .spec import ChannelSpec, template_context

SOLVER = "granularSimpleFoam"


def setup_channel(case: Path, spec: ChannelSpec, force: bool = False) -> Path:
    toolchain.require_runtime()
    build = toolchain.require_build()
    env = toolchain.run_env(build)
    ctx = template_context(spec) | {"appbin": str(build.appbin), "libbin": str(build.libbin)}

    def fill(tmp: Path) -> None:
        render_tree(TEMPLATES_DIR / "channel", tmp, ctx)
        run_utility(["blockMesh"], tmp, env, "log.blockMesh")
        if spec.algorithm == "newton":
            check_settings(tmp, env, SOLVER)

    meta = {"kind": "channel", "solver": SOLVER, "parameters": spec.to_dict()}
    return create_case(case, force, fill, meta)
