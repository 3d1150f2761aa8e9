"""paper-case3 (Mohr-Coulomb vessel) as shipped: wall time and iterations to convergence.

    .venv/bin/python benchmarks/vessel_case3_speed.py [--repeat 3] [--grids 18x41,36x82] [--json FILE]
        [--solver granularTwoPhaseFoam|coupled] [--wall-cell-shear with-slip|without-slip]
        [--zones | --point-sources]

Produces docs/results.md#vessel-case-3-speed ("Vessel case 3 speed") and
README.md, table "Paper against foamgran": case 3 on 72x164 with the
coupled solver: its iterations and median wall time (the speed-target
row) and the column's mean P below 0.5 m (the case-3 row).
Stored outputs (benchmarks/):
  vessel_case3_speed.txt/.json                 granularTwoPhaseFoam, 18x41 (its JSON gives
                                               validation/vessel_source_loosening.py the case-3 column)
  vessel_case3_speed_coupled.txt/.json         --solver coupled --grids 18x41,36x82,72x164
  vessel_case3_speed_coupled_without_slip.*    the same with --wall-cell-shear without-slip

Each run is a fresh case (`setup --force`) of the preset (phi = phi_w =
45 deg, d0 = 1e-5 1/s, its d0 continuation 0.1 -> 1e-5), serial; the wall
time is the solver's, measured by `foamgran run` (mesh generation
excluded). Prints, per grid, the median of the repeats and the spread, the
iterations each continuation stage took (last run), the per-phase mass
imbalance, and P on mid-radius. `--solver coupled`: the same cases set up
with `setup vessel --solver coupled` (its iterations are Newton iterations:
the d0 = 0.1 stage, then the corrector iterations of the arclength to 1e-5);
`--wall-cell-shear` is passed to setup; `--point-sources` runs the default case
file without its source zones for inlets 1 and 2 (one cell layer within the pipe
radius, the default before the zones); `--zones` with zones of 0.05 m x 0.3 m
(foamgran.bench.WIDE_ZONES), wider than the default's.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from foamgran.bench import (
    DEPTHS,
    WIDE_ZONES,
    mid_radius_columns,
    point_sources_config,
    time_cell,
    timed_runs,
    wide_zones_config,
    write_json,
)
from foamgran.params import WALL_CELL_SHEARS
from foamgran.post.dispatch import post_case
from foamgran.provenance import header_line, load_now, provenance
from foamgran.vessel.setup import SOLVER, SOLVERS, setup_vessel, vessel_spec_from_args


def stage_iterations(stages: list[list[float]], total: int) -> list[tuple[float, int]]:
    """(d0, iterations spent at it) from the runner's [d0, started after] list."""
    ends = [s[1] for s in stages[1:]] + [total]
    return [(d0, int(end - start)) for (d0, start), end in zip(stages, ends, strict=False)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--grids", default="18x41,36x82")
    ap.add_argument("--json", type=Path, help="also write the rows here")
    ap.add_argument("--solver", default=SOLVER, choices=SOLVERS)
    ap.add_argument("--wall-cell-shear", choices=WALL_CELL_SHEARS, help="setup's flag (--solver coupled)")
    sources = ap.add_mutually_exclusive_group()
    sources.add_argument("--zones", action="store_true",
                         help="source zones of {:g} m x {:g} m for inlets 1 and 2".format(*WIDE_ZONES))
    sources.add_argument("--point-sources", action="store_true",
                    help="inlets 1 and 2 without source zones (the cells within the pipe radius, one layer)")
    a = ap.parse_args()
    prov = provenance()
    print(header_line(prov), flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-case3-") as tmp:
        for grid in a.grids.split(","):
            case = Path(tmp) / f"c{grid}"
            config = None  # the default case file
            if a.zones:
                config = wide_zones_config(Path(tmp) / "zones.toml")
            elif a.point_sources:
                config = point_sources_config(Path(tmp) / "point_sources.toml")
            spec = vessel_spec_from_args(preset="paper-case3", grid=grid, solver=a.solver, config=config,
                                         wall_cell_shear=a.wall_cell_shear)
            stats, results = timed_runs(lambda case=case, spec=spec: setup_vessel(case, spec, force=True), a.repeat,
                                        grid)
            row = {"grid": grid, "status": sorted({r.status for r in results})} | stats | {
                "stages": stage_iterations(results[-1].stages, results[-1].iterations)}
            s = post_case(case)
            if s.get("mass_balance") and s.get("axial"):  # none after a divergence
                row |= {"imbalance": {ph: s["mass_balance"][ph]["imbalance"] for ph in ("solid", "liquid")}}
                row |= mid_radius_columns(s["axial"])
            rows.append(row)
    how = "arclength" if a.solver == "coupled" else "continuation"
    extra = "".join([f", --wall-cell-shear {a.wall_cell_shear}" if a.wall_cell_shear else "",
                     ", inlets 1 and 2 without source zones" if a.point_sources else "",
                     ", source zones {:g} m x {:g} m".format(*WIDE_ZONES) if a.zones else ""])
    print(f"\npaper-case3 (Mohr-Coulomb, d0 = 1e-5 by {how} from 0.1), {a.solver}{extra}, serial; "
          f"median of {a.repeat} runs (at the end: {load_now()})")
    print("| grid | end | iterations | wall time (s) median [min-max] | ms/iteration | iterations per stage d0 "
          "(last run) | imbalance solid / liquid | mean P below 0.5 m Pa | "
          + " | ".join(f"P({d:g} m) Pa" for d in DEPTHS) + " |")
    print("|---" * (8 + len(DEPTHS)) + "|")
    for r in rows:
        st = ", ".join(f"{d0:g}: {n}" for d0, n in r["stages"])
        res = "- | - | " + " | ".join("-" for _ in DEPTHS)
        if "imbalance" in r:
            res = (f"{r['imbalance']['solid']:.1e} / {r['imbalance']['liquid']:.1e} | "
                   f"{r['mean_P_below_0_5_m_Pa']:.0f} | " + " | ".join(f"{p:.0f}" for p in r["P_mid_Pa"]))
        print(f"| {r['grid']} | {'/'.join(r['status'])} | {r['iterations']} | "
              f"{time_cell(r)} | "
              f"{r['ms_per_iteration']:.1f} | {st} | {res} |")
    if a.json:
        write_json(a.json, prov, rows=rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
