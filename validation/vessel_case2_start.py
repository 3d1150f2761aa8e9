"""paper-case2: does the converged column depend on where the iteration starts?

    .venv/bin/python validation/vessel_case2_start.py [--json validation/vessel_case2_start.json]
        > validation/vessel_case2_start.txt

Produces docs/results.md#case-2-start ("Case 2 start"): per start, P on
mid-radius and in the first cell row, and the largest difference from the
shipped preset's run on the same grid, with the inflow's load level (as
shipped) and without it (templates/vessel/README.md, `inlet_load`).

Every solid boundary speed of the vessel is imposed (the inflow, the no-slip
walls, the discharge that takes out what comes in), so steady solid
continuity fixes the solid flux but not how much solid the column holds:
the r_s transport (alphaEqn.H) has a family of fixed points, and a run
lands on the one its start leads to. The preset now fixes that level by
the inflow's load (SIMPLE.inletLoad yes after 100 iterations,
inletLoadShift.H), as case 3 does. This runs the preset, each run
converged to its criterion, with the level (as shipped) and without it
(inletLoad no, the preset before), from:
  - a vessel filled at the inflow packing r_s = 0.42 (the preset's start; 18x41, 36x82, 72x164);
  - a uniform r_s = 0.5 (18x41);
  - the converged 18x41 answer mapped onto 36x82 (`setup --map-from`);
  - the converged 36x82 answer mapped onto itself (with the level);
and prints P on mid-radius at DEPTHS, in the first cell row (against the
inlet's EOS stress, 966 Pa at r_s = 0.42) and the largest difference from
the shipped preset's run from r_s 0.42 on the same grid. One run each (the
runs are deterministic). On SIMPLE (`--algorithm simple`; the preset's default
is Newton, which needs the level and does not converge from a coarser grid's
mapped answer).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

from foamgran.bench import DEPTHS, edit_case_file, mid_radius_P, write_json
from foamgran.post.dispatch import post_case
from foamgran.provenance import header_line, provenance
from foamgran.runner import run_case
from foamgran.vessel.setup import setup_vessel, vessel_spec_from_args


def uniform_start(case: Path, r_s: float) -> None:
    """Start the case from a uniform r_s."""
    edit_case_file(case / "0" / "alpha.solid", r"^internalField\s+uniform\s+\S+;", f"internalField   uniform {r_s};")


def no_level(case: Path) -> Path:
    """The preset before the level: SIMPLE.inletLoad no."""
    edit_case_file(case / "system" / "fvSolution", r"^(\s*inletLoad\s+)yes;", r"\g<1>no;")
    return case


def row(name: str, case: Path) -> dict:
    res = run_case(case, show_progress=False)
    s = post_case(case)
    ax = s["axial"]
    grid = f"{s['parameters']['nr']}x{s['parameters']['nz']}"
    return {"start": name, "grid": grid, "status": res.status, "iterations": res.iterations,
            "P_first_Pa": ax["P_Pa"][0], "P_Pa": ax["P_Pa"],
            "P_mid_Pa": mid_radius_P(ax)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    prov = provenance()
    print(header_line(prov), flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-case2-start-") as t:
        root = Path(t)

        def case(name: str, grid: str, level: bool = True, r_s: float | None = None,
                 map_from: Path | None = None) -> Path:
            spec = vessel_spec_from_args(preset="paper-case2", grid=grid, map_from=map_from, algorithm="simple")
            c = setup_vessel(root / name.replace(" ", "_"), spec)
            if r_s is not None:
                uniform_start(c, r_s)
            return c if level else no_level(c)

        for level, tag in ((True, "level"), (False, "no level")):
            c18 = case(f"{tag}18", "18x41", level)
            rows.append(row(f"{tag}, r_s 0.42", c18))
            rows.append(row(f"{tag}, r_s 0.5", case(f"{tag}18_05", "18x41", level, 0.5)))
            c36 = case(f"{tag}36", "36x82", level)
            rows.append(row(f"{tag}, r_s 0.42", c36))
            rows.append(row(f"{tag}, 18x41 answer mapped", case(f"{tag}m36", "36x82", level, map_from=c18)))
            if level:
                rows.append(row(f"{tag}, 36x82 answer mapped onto itself",
                                case(f"{tag}s36", "36x82", level, map_from=c36)))
            rows.append(row(f"{tag}, r_s 0.42", case(f"{tag}72", "72x164", level)))
    ref = {r["grid"]: np.array(r["P_Pa"]) for r in rows[::-1] if r["start"] == "level, r_s 0.42"}
    print("paper-case2, P on mid-radius by start (inlet EOS stress 966 Pa)")
    print("| grid | start | end | iterations | first row P (Pa) | "
          + " | ".join(f"P({d:g} m) Pa" for d in DEPTHS) + " | max |P - shipped preset's| / max P |")
    print("|---|---|---|---|---|" + "---|" * len(DEPTHS) + "---|")
    for r in rows:
        P = np.array(r["P_Pa"])
        r["max_diff_of_max_P"] = float(np.max(np.abs(P - ref[r["grid"]])) / ref[r["grid"]].max())
        print(f"| {r['grid']} | {r['start']} | {r['status']} | {r['iterations']} | {r['P_first_Pa']:.0f} | "
              + " | ".join(f"{v:.0f}" for v in r["P_mid_Pa"]) + f" | {r['max_diff_of_max_P']:.2g} |")
    if a.json:
        write_json(a.json, prov, rows=rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
