"""How the channel result depends on the threshold rate d0 and on the grid.

    .venv/bin/python validation/channel_sensitivity.py [--json validation/channel_sensitivity.json]
        > validation/channel_sensitivity.txt

Produces docs/results.md#channel-sensitivity ("Channel sensitivity"): P at
3 m and 9 m on the centreline against Janssen, the plug's core spread and
the wall cell's slip, by threshold rate d0 (24x72) and by grid (d0 = 1e-5)
(README.md, the channel's dependence on d0 and on the grid).

phi = phi_w = 30 deg, D = 2 m, H = 12 m. Prints P on the centreline at 3 m
and 9 m depth (Janssen for K = 1, mu_w = sin phi_w: 17.3 kPa and 22.0 kPa),
the velocity spread across the middle half of the width (the plug), and the
slip of the wall cell relative to the centre.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

from foamgran.bench import write_json
from foamgran.channel.setup import setup_channel
from foamgran.channel.spec import channel_spec_from_args
from foamgran.post.dispatch import post_case
from foamgran.post.janssen import janssen_pressure
from foamgran.provenance import header_line, provenance
from foamgran.runner import run_case


def one(tmp: Path, **flags) -> dict:
    case = tmp / "_".join(f"{k}{v}" for k, v in flags.items()).replace(".", "p")
    setup_channel(case, channel_spec_from_args(phi="30", **flags), force=True)
    run_case(case, show_progress=False)
    s = post_case(case)
    cl, cs = s["centerline"], s["cross_section"]
    x, v = np.array(cs["x_m"]), np.array(cs["v_m_s"])
    core = np.abs(x - 1.0) <= 0.5
    return {
        **flags, "converged": s["converged"], "iterations": s["iterations"],
        "P3_Pa": float(np.interp(3.0, cl["depth_m"], cl["P_Pa"])),
        "P9_Pa": float(np.interp(9.0, cl["depth_m"], cl["P_Pa"])),
        "core_spread": float(1 - v[core].min() / v[core].max()),
        "wall_cell_over_centre": float(v[0] / v.max()),
    }


def table(title: str, rows: list[dict], key: str) -> None:
    j3, j9 = janssen_pressure(np.array([3.0, 9.0]), 2.0, 30.0, 1132.4)
    print(f"\n{title}  (Janssen K=1: P3 = {j3 / 1e3:.2f} kPa, P9 = {j9 / 1e3:.2f} kPa)")
    print(f"| {key} | converged | iterations | P(3 m) kPa | P(9 m) kPa | P(9 m)/Janssen | core spread | wall cell v / "
          "centre v |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r[key]} | {r['converged']} | {r['iterations']} | {r['P3_Pa'] / 1e3:.2f} | {r['P9_Pa'] / 1e3:.2f} | "
              f"{r['P9_Pa'] / j9:.4f} | {100 * r['core_spread']:.3f} % | {r['wall_cell_over_centre']:.4f} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", type=Path, help="also write the rows here")
    a = ap.parse_args()
    prov = provenance()
    print(header_line(prov), flush=True)
    out: dict[str, list[dict]] = {}
    with tempfile.TemporaryDirectory(prefix="foamgran-sens-") as t:
        tmp = Path(t)
        out["d0"] = [one(tmp, cells="24x72", d0=d0) for d0 in ("1e-6", "1e-5", "1e-4", "1e-3")]
        out["grid"] = [one(tmp, cells=g) for g in ("12x36", "24x72", "48x144")]
    table("Threshold rate d0 (24x72)", out["d0"], "d0")
    table("Grid (d0 = 1e-5)", out["grid"], "cells")
    if a.json:
        write_json(a.json, prov, **out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
