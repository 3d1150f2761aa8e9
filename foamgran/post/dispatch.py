"""`foamgran post CASE`: dispatch on the case kind."""

from __future__ import annotations

from pathlib import Path

from .. import toolchain
from ..casefiles import read_meta
from ..errors import UserError
from ..run_record import read_run
from .summary import summary_header, write_summary


def post_case(case: Path) -> dict:
    case = case.resolve()
    if not case.is_dir():
        raise UserError(f"CASE: {case} does not exist; create it with `foamgran setup`")
    meta = read_meta(case)
    run = read_run(case)
    if not _has_results(case):
        return _summary_without_results(case, meta, run)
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


def _has_results(case: Path) -> bool:
    for p in case.iterdir():
        try:
            if p.is_dir() and float(p.name) > 0:
                return True
        except ValueError:
            continue
    return False


def _summary_without_results(case: Path, meta: dict, run: dict) -> dict:
    """A run that stopped before writing any iteration still gets an honest summary."""
    s = summary_header(meta, run, None) | {
        "converged": False,
        "message": f"{run['message']}; no iteration was written, so there are no profiles",
        "figures": [],
    }
    write_summary(case, s)
    return s
