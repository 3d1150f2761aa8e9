"""Which cases a study runs: the paper's set (full or quick) and generic sweeps."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field


@dataclass(frozen=True)
class StudyCase:
    name: str  # folder name under OUTDIR/cases
    kind: str  # "channel" | "vessel"
    flags: dict[str, str] = field(default_factory=dict)  # CLI flags of `foamgran setup KIND`
    group: str = ""  # which figure/statement it serves

    def key(self, solver: str = "") -> str:
        """Identity of the case: its parameters and the solver build (`solver`,
        the solver_src digest). A finished case with the same key is reused;
        a changed solver re-runs it."""
        blob = json.dumps({"kind": self.kind, "flags": self.flags, "solver": solver}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:16]

    def setup_args(self) -> list[str]:
        args = ["setup", self.kind]
        for k, v in sorted(self.flags.items()):
            args += [f"--{k}", str(v)]
        return args


CHANNEL_PHIS = (0, 10, 20, 30, 45)
CHANNEL_WIDTHS = (1, 2, 3)
VESSEL_PHIS = (10, 20, 40)
GRID_STUDY = ((18, 41), (36, 82), (54, 123), (72, 164))
# The paper's first three grids. (paper-case2 on 9x21 and 12x27 neither
# converges nor keeps the axis sources apart from the whole first ring.
# 27x62 is not used: its layers are 0.18 m, so the 0.3 m source zones of
# inlets 1 and 2 take two of them, 0.37 m, against 0.31 / 0.28 / 0.29 m on
# 18x41 / 36x82 / 54x123, and the flow's part of the p difference moves with
# the zone's height: 18x41 -> 27x62 -> 36x82 changed it by 1.2 % and 3.8 %.)
QUICK_GRID_STUDY = ((18, 41), (36, 82), (54, 123))
# The Mohr-Coulomb vessel cases (case 3 and its phi = 10, 20, 40 variants) run
# on the coupled solver (`--solver coupled`), the only one that reaches the
# paper's d0 = 1e-5 beyond 18x41 (granularTwoPhaseFoam's SIMPLE converges
# them on 18x41 only, in 25018-40530 iterations, 2-5 min each; its Newton
# algorithm's branch stops near d0 = 7e-3 there). --quick runs them on 18x41
# (339-369 Newton iterations, ~2 s each), the full study on 72x164 with
# case 2 (641-1172 iterations, 35-120 s each, hand runs)
# (docs/notebook/2026-12-24-study-mohr-coulomb-coupled.md).
# Case 2 and its grid study run on granularTwoPhaseFoam's Newton algorithm, the
# preset's default (8-10 Newton steps on every grid, within 0.12 % of SIMPLE's
# mid-radius P: benchmarks/vessel_case2_grids.txt). The flag is given, not left
# to the default, so that it is part of the case's key: a study folder whose
# case-2 runs are SIMPLE's, from before, runs them again instead of reusing them.
CASE2 = {"preset": "paper-case2", "algorithm": "newton"}


def channel_cells(width: float, quick: bool) -> str:
    """Cells of ~0.042 m x 0.083 m (full) or 0.125 m x 0.25 m (quick)."""
    per_m = 8 if quick else 24
    return f"{max(4, round(per_m * width))}x{48 if quick else 144}"


def paper_plan(quick: bool = False, with_vessel: bool = True) -> list[StudyCase]:
    cases: list[StudyCase] = []
    for phi in CHANNEL_PHIS:
        cases.append(StudyCase(f"channel_D2_phi{phi}", "channel",
                               {"width": "2", "phi": str(phi), "cells": channel_cells(2, quick)}, "channel-phi"))
    for w in CHANNEL_WIDTHS:
        if w == 2:
            continue  # the phi = 30 case of the sweep above
        cases.append(StudyCase(f"channel_D{w}_phi30", "channel",
                               {"width": str(w), "phi": "30", "cells": channel_cells(w, quick)}, "channel-width"))
    if not with_vessel:
        return cases
    grid = "18x41" if quick else "72x164"
    mc = {"preset": "paper-case3", "solver": "coupled", "grid": grid}
    cases.append(StudyCase("vessel_case2", "vessel", CASE2 | {"grid": grid}, "vessel-cases"))
    cases.append(StudyCase("vessel_case3", "vessel", mc, "vessel-cases"))
    for phi in VESSEL_PHIS:
        cases.append(StudyCase(f"vessel_case3_phi{phi}", "vessel", mc | {"phi": str(phi)}, "vessel-phi"))
    for nr, nz in (QUICK_GRID_STUDY if quick else GRID_STUDY):
        g = f"{nr}x{nz}"
        if g == grid:
            continue  # the case-2 run above is this grid
        cases.append(StudyCase(f"{GRID_STUDY_BASE}_grid{g}", "vessel", CASE2 | {"grid": g}, "vessel-grid"))
    return cases


# The grid study runs paper-case2: the paper does not say which case its
# Fig. 10 shows, and the viscous case converges on every grid of the study,
# where paper-case3 at the paper's d0 converges on none.
GRID_STUDY_BASE = "vessel_case2"


def grid_study_cases(quick: bool) -> list[tuple[str, tuple[int, int]]]:
    grid = "18x41" if quick else "72x164"
    out = []
    for nr, nz in (QUICK_GRID_STUDY if quick else GRID_STUDY):
        g = f"{nr}x{nz}"
        out.append((GRID_STUDY_BASE if g == grid else f"{GRID_STUDY_BASE}_grid{g}", (nr, nz)))
    return out


def sweep_plan(kind: str, vary: dict[str, list[str]], fixed: dict[str, str]) -> list[StudyCase]:
    """Cartesian product of the varied flags, every other flag fixed."""
    combos: list[dict[str, str]] = [dict(fixed)]
    for name, values in vary.items():
        combos = [c | {name: v} for c in combos for v in values]
    cases = []
    for c in combos:
        label = "_".join(f"{k}{c[k]}" for k in vary).replace(".", "p").replace("/", "_")
        cases.append(StudyCase(f"{kind}_{label}", kind, c, "sweep"))
    return cases
