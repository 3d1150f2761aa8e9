"""How much bed stress the liquor of inlets 1 and 2 takes from the chips, by grid.

    .venv/bin/python validation/vessel_source_loosening.py > validation/vessel_source_loosening.txt

Produces docs/results.md#source-loosening ("Source loosening"): per grid and
source zone, the drop dPi of the bed stress at the zone's edge and its
ratio to the column's Pi, for case 2's and case 3's packing (README.md,
table "Paper against foamgran", case-2 row: how deep P drops below inlets 1
and 2 depends on how concentrated the source is). Writes
vessel_source_loosening.json beside this file.

For each grid a case file without source zones puts liquid inlets 1 and 2 into
a zone of axis cells (radius a, one cell layer of height H;
foamgran/vessel/mesh.py). The liquor
leaves that zone through the chips and its drag pushes them off the axis; the
bed stress Pi = r_s P at the zone's edge is lower than the column's by dPi
(foamgran/vessel/source_loosening.py: potential flow from a uniform volume
source, Table 1's drag, the chips at rest). Where dPi approaches the column's
own Pi the axis cells go loose. The column's Pi at the inlets' depths is read
from the benchmarks' converged runs on mid-radius (case 2: 72x164,
benchmarks/vessel_case2_grids.json; case 3: 18x41, benchmarks/vessel_case3_speed.json), with r_s from
the EOS inverse. The last rows are zones of a fixed size (the case file's
`zone_radius` and `zone_height`), as meshed on each grid, and one wider zone as
in a hand run on 36x82.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path

import numpy as np

from foamgran.bench import DEPTHS, write_json
from foamgran.provenance import header_line, provenance
from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.mesh import vessel_mesh_context
from foamgran.vessel.source_loosening import source_stress_drop

HERE = Path(__file__).resolve().parent
BENCHMARKS = HERE.parent / "benchmarks"
GRIDS = ((18, 41), (36, 82), (54, 123), (72, 164))
FIXED = (0.05, 0.3)  # zone_radius, zone_height (m) of the fixed-size zones
WIDE = (0.1, 0.3)  # radius, height (m) of the wider hand-run zone


def column_state(cfg, P_mid: list[float], depth: float) -> tuple[float, float]:
    """Bed stress r_s P and r_s on mid-radius at `depth` (P linear between the table's depths)."""
    P = float(np.interp(depth, DEPTHS, P_mid))
    r_s = cfg.eos.r_s(P)
    return r_s * P, r_s


def benchmark_row(name: str, grid: str) -> dict:
    """The row of `grid` in benchmarks/<name>.json."""
    rows = json.loads((BENCHMARKS / f"{name}.json").read_text())["rows"]
    return next(r for r in rows if r["grid"] == grid)


def main() -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    prov = provenance()
    print(header_line(prov))
    cfg = load_vessel_config(None, warn=lambda m: None)
    c2 = benchmark_row("vessel_case2_grids", "72x164")
    c3 = benchmark_row("vessel_case3_speed", "18x41")
    inlets = {n: getattr(cfg.ports, n) for n in ("inlet1", "inlet2")}
    col = {n: (*column_state(cfg, c2["P_mid_Pa"], s.depth), *column_state(cfg, c3["P_mid_Pa"], s.depth))
           for n, s in inlets.items()}
    print("Bed stress Pi = r_s P of the column on mid-radius at the inlets' depths:")
    for n, s in inlets.items():
        pi2, rs2, pi3, rs3 = col[n]
        print(f"  {n} ({s.depth:g} m, {s.velocity * s.area:.3e} m^3/s): case 2 (72x164) {pi2:.0f} Pa (r_s {rs2:.3f}), "
              f"case 3 (18x41) {pi3:.0f} Pa (r_s {rs3:.3f})")
    print()
    print("| zone | inlet | radius a (mm) | height H (m) | dPi, case-2 packing (Pa) | / case-2 Pi | "
          "dPi, case-3 packing (Pa) | / case-3 Pi |")
    print("|---|---|---|---|---|---|---|---|")
    rows = []
    zr, zh = FIXED
    fixed = replace(cfg, ports=replace(cfg.ports, **{n: replace(s, zone_radius=zr, zone_height=zh) for n,
                                                     s in inlets.items()}))
    # the one-layer zones within the pipe radius (the case file without zone_ lines)
    point = replace(cfg, ports=replace(cfg.ports, **{n: replace(s, zone_radius=None, zone_height=None)
                                                      for n, s in inlets.items()}))
    zones = [(f"{nr}x{nz}", vessel_mesh_context(point, nr, nz)["ports"]) for nr, nz in GRIDS]
    zones += [(f"{nr}x{nz}, zone r < {zr:g} m, {zh:g} m", vessel_mesh_context(fixed, nr, nz)["ports"]) for nr,
              nz in GRIDS]
    for name, ports in zones:
        for n in inlets:
            p = ports[n]
            a, (d0, d1) = p["cell_radius_m"], p["cell_depth_range_m"]
            rows.append((name, n, a, d1 - d0))
    rows += [(f"spread r < {WIDE[0]:g} m, {WIDE[1]:g} m", n, *WIDE) for n in inlets]
    out = []
    for name, n, a, H in rows:
        s = inlets[n]
        pi2, rs2, pi3, rs3 = col[n]
        d2 = source_stress_drop(s.velocity * s.area, a, H, rs2, cfg.drag)
        d3 = source_stress_drop(s.velocity * s.area, a, H, rs3, cfg.drag)
        print(f"| {name} | {n} | {a * 1e3:.1f} | {H:.3f} | {d2:.1f} | {d2 / pi2:.3f} | {d3:.1f} | {d3 / pi3:.2f} |")
        out.append({"zone": name, "inlet": n, "radius_m": a, "height_m": H, "drop_case2_Pa": d2,
                    "ratio_case2": d2 / pi2, "drop_case3_Pa": d3, "ratio_case3": d3 / pi3})
    write_json(HERE / "vessel_source_loosening.json", prov, column=col, rows=out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
