"""`setup vessel --map-from`: start a case from another case's fields (grid sequencing).

A vessel case of the same vessel on another grid (usually coarser) is
interpolated onto the new mesh by OpenFOAM's mapFields, into the new case's
0/ folder. The new run then starts near its answer: on 72x164 the paper-case3
d0 = 0.1 stage from the converged 36x82 one (the stages benchmark's set-up
with Newton-Krylov steps) took 4961 iterations plus 549 in the steps; from
the uniform start the same set-up had not converged after 9597 + 3355
(README, case 3). The face fluxes are formed again from the mapped cell
fields.

Where the source is Mohr-Coulomb with a continuation in d0, the mapped state
belongs to one of its stages; the new case's continuation starts at that
stage's d0 (a converged stage needs no second pass at the larger d0's).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

from ..casefiles import CASE_META, run_utility
from ..errors import UserError

# fields the solver reads at its start (its createFields.H)
REQUIRED_FIELDS = ("U.solid", "U.liquid", "alpha.solid", "p_rgh")
_NUMBER = re.compile(r"^[0-9]+(\.[0-9]*)?(e[-+]?[0-9]+)?$")


@dataclass(frozen=True)
class MappedStart:
    case: Path  # the source case
    time: str  # its time folder that is mapped
    d0: float | None  # the continuation stage of that state (1/s); None: not a Mohr-Coulomb stage or unknown

    def to_dict(self) -> dict:
        return {"case": str(self.case), "time": self.time, "d0": self.d0}


def _geometry(config: dict) -> str:
    """What mapFields needs to match: the vessel's shape (ports may differ)."""
    return json.dumps({k: config.get(k) for k in ("height", "wedge_angle", "zones")}, sort_keys=True)


def _time_folders(case: Path) -> list[str]:
    return sorted((p.name for p in case.iterdir() if p.is_dir() and _NUMBER.match(p.name)), key=float)


def stage_d0_at(stages: list[list[float]], iteration: float) -> float | None:
    """d0 of the continuation stage the state at `iteration` belongs to, from
    run.json's stages [[d0, first iteration], ...]. A stage's first iteration
    is also where the stage before it converged (the solver keeps that state
    there), so a state written exactly then is the earlier stage's."""
    d0 = None
    for i, (stage_d0, start) in enumerate(stages):
        if iteration < start:
            break
        d0 = stages[i - 1][0] if iteration == start and i > 0 else stage_d0
    return d0


def mapped_start(source: Path, config: dict) -> MappedStart:
    """The validated source of --map-from: a vessel case (its latest time) or
    one of its time folders; `config` is the new case's vessel (to_dict())."""
    flag = "--map-from"
    source = source.resolve()
    if not source.is_dir():
        raise UserError(f"{flag}: {source} is not a folder; give a vessel case or one of its time folders")
    case, time = source, None
    if not (source / CASE_META).is_file() and _NUMBER.match(source.name) and (source.parent / CASE_META).is_file():
        case, time = source.parent, source.name
    if not (case / CASE_META).is_file():
        raise UserError(f"{flag}: {source} is not a foamgran case ({CASE_META} missing); give a case made by `foamgran "
                        "setup vessel`")
    meta = json.loads((case / CASE_META).read_text())
    if meta.get("kind") != "vessel":
        raise UserError(f"{flag}: {case} is a {meta.get('kind')} case; map only from a vessel case")
    params = meta.get("parameters", {})
    if _geometry(params.get("config") or {}) != _geometry(config):
        raise UserError(f"{flag}: {case} is of another vessel (height, wedge or zones differ); "
                        "map only between grids of the same vessel, or set up with its --config")
    if time is None:
        times = [t for t in _time_folders(case) if float(t) > 0]
        if not times:
            raise UserError(f"{flag}: {case} has no results yet; run it first (foamgran run {case})")
        time = times[-1]
    missing = [f for f in REQUIRED_FIELDS if not (case / time / f).is_file()]
    if missing:
        raise UserError(f"{flag}: {case / time} lacks {', '.join(missing)}; give a time folder the solver wrote")
    d0 = None
    if params.get("rheology") == "MohrCoulomb":
        run_file = case / "run.json"
        stages = json.loads(run_file.read_text()).get("stages") if run_file.is_file() else None
        if stages:
            d0 = stage_d0_at(stages, float(time))
        elif run_file.is_file():
            d0 = float(params["d0"])  # no continuation: the case's own d0
    return MappedStart(case, time, d0)


def continuation_start(default_from: float, case_d0: float, mapped_d0: float | None) -> float:
    """Where the new case's continuation in d0 starts (0 = none): at the
    mapped stage's d0 if it lies between the case's d0 and the default start."""
    if default_from <= 0 or mapped_d0 is None:
        return default_from
    if mapped_d0 <= case_d0:
        return 0.0  # the mapped state is already at (or below) the case's d0
    return min(default_from, mapped_d0)


def map_fields(case: Path, start: MappedStart, env: dict[str, str]) -> None:
    """Interpolate the source state into case/0 (same vessel, any grid)."""
    run_utility(["mapFields", str(start.case), "-sourceTime", start.time, "-consistent"], case, env, "log.mapFields")
