"""`foamgran post CASE`: dispatch on the case kind."""

from __future__ import annotations

from pathlib import Path

from .. import toolchain
from ..casefiles import read_meta
from ..errors import UserError
from ..runner import read_run


def post_case(case: Path) -> dict:
    case = case.resolve()
    if not case.is_dir():
        raise UserError(f"CASE: {case} does not exist; create it with `foamgran setup`")
    meta = read_meta(case)
    run = read_run(case)
    toolchain.require_runtime()
    build = toolchain.current_build()
    env = toolchain.run_env(build) if build else toolchain.run_env(toolchain.require_build())
    if meta["kind"] == "channel":
        from .channel import post_channel

        return post_channel(case, meta, run, env)
    if meta["kind"] == "vessel":
        from .vessel import post_vessel

        return post_vessel(case, meta, run, env)
    raise UserError(f"CASE: unknown kind {meta['kind']!r} in foamgran.json")
