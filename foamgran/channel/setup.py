"""`foamgran setup channel`: render templates/channel and mesh it."""

from __future__ import annotations

from pathlib import Path

from .. import toolchain
from ..casefiles import create_case, render_tree, run_logged, run_utility
from ..errors import UserError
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
            check_settings(tmp, env)

    meta = {"kind": "channel", "solver": SOLVER, "parameters": spec.to_dict()}
    return create_case(case, force, fill, meta)


def check_settings(case: Path, env: dict[str, str]) -> None:
    """The solver's -checkSettings on a case (Newton: PETSc builds its solver
    from the case's options and takes one step, writing nothing); logs to
    log.checkSettings. An option PETSc does not know or use, or an unknown
    solver name, is a UserError naming --petsc."""
    log = case / "log.checkSettings"
    rc = run_logged([SOLVER, "-checkSettings"], case, env, log.name)
    if rc == 0:
        return
    lines = [ln.strip() for ln in log.read_text(errors="replace").splitlines()]
    fatal = next((i for i, ln in enumerate(lines) if "FOAM FATAL" in ln), None)
    detail = next((ln for ln in lines[fatal + 1:] if ln), "") if fatal is not None else ""
    if rc == 2 and detail.startswith("Newton.petsc: "):
        what = detail.removeprefix("Newton.petsc: ").split("; correct")[0]
        raise UserError(f"--petsc: {what}; correct or remove that --petsc option")
    raise UserError(f"{SOLVER} -checkSettings failed (exit {rc}): {detail or 'see its log'}; "
                    f"log in {log}")
