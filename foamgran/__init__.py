"""foamgran: dense granular flow (wood chips, alone or in liquor) on OpenFOAM.

The public API, the library under the `foamgran` command (docs/cli.md):

    spec = foamgran.vessel_spec_from_args("paper-case2", grid="18x41")
    case = foamgran.setup_vessel(Path("c2"), spec)      # or setup_channel(case, ChannelSpec(...))
    result = foamgran.run_case(case)                    # a RunResult; run.json in the case
    summary = foamgran.post_case(case)                  # CASE/post/summary.json, also read_summary(case)
    foamgran.study_paper(Path("study"), quick=True)     # the paper's cases and report.html

The names are imported on first use (PEP 562), so `import foamgran` and the
command's start-up stay light.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

# public name -> the module that defines it
_EXPORTS = {
    "ChannelSpec": "foamgran.channel.spec",
    "channel_spec_from_args": "foamgran.channel.spec",
    "setup_channel": "foamgran.channel.setup",
    "VesselSpec": "foamgran.vessel.setup",
    "VesselConfig": "foamgran.vessel.model",
    "load_vessel_config": "foamgran.vessel.config",
    "vessel_spec_from_args": "foamgran.vessel.setup",
    "setup_vessel": "foamgran.vessel.setup",
    "RunResult": "foamgran.run_record",
    "read_run": "foamgran.run_record",
    "run_case": "foamgran.runner",
    "post_case": "foamgran.post.dispatch",
    "read_summary": "foamgran.post.summary",
    "study_paper": "foamgran.study.study",
    "sweep": "foamgran.study.study",
    "UserError": "foamgran.errors",
    "RunError": "foamgran.errors",
}

__all__ = [
    "ChannelSpec",
    "RunError",
    "RunResult",
    "UserError",
    "VesselConfig",
    "VesselSpec",
    "__version__",
    "channel_spec_from_args",
    "load_vessel_config",
    "post_case",
    "read_run",
    "read_summary",
    "run_case",
    "setup_channel",
    "setup_vessel",
    "study_paper",
    "sweep",
    "vessel_spec_from_args",
]

if TYPE_CHECKING:
    from .channel.setup import setup_channel
    from .channel.spec import ChannelSpec, channel_spec_from_args
    from .errors import RunError, UserError
    from .post.dispatch import post_case
    from .post.summary import read_summary
    from .run_record import RunResult, read_run
    from .runner import run_case
    from .study.study import study_paper, sweep
    from .vessel.config import load_vessel_config
    from .vessel.model import VesselConfig
    from .vessel.setup import VesselSpec, setup_vessel, vessel_spec_from_args


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'foamgran' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)
