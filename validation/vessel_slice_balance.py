"""Slice balance of the vessel model: what wall friction gives what P.

    .venv/bin/python validation/vessel_slice_balance.py [--figure docs/figures/vessel_slice_balance.png]
        > validation/vessel_slice_balance.txt

Produces docs/results.md#slice-balance ("Slice balance") and README.md,
table "Paper against foamgran", case-3 row: the slice balance's P from 1 m
down at phi_w = 45 deg and the wall friction angle the paper's mean P of
5.3e3 Pa needs; the frictionless column from the EOS inlet stress beside
the paper's case 2. The balance is foamgran/vessel/slice_balance.py.

Prints the cross-section-averaged solid pressure down the default vessel for
several wall friction angles, from the paper-case3 inlet value 5000 Pa, and
the wall friction angle whose mean P equals the paper's ~5.3e3 Pa.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from foamgran.provenance import header_line, provenance
from foamgran.vessel.config import load_vessel_config
from foamgran.vessel.slice_balance import slice_profile, wall_friction_for_level


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--figure", type=Path, help="also draw the profiles into this PNG")
    args = ap.parse_args()
    print(header_line(provenance()))
    cfg = load_vessel_config(None, warn=lambda m: None)
    depths = (0.25, 0.5, 1.0, 3.0, 6.0, 9.0, 11.9)
    angles = (45, 20, 10, 5, 2, 1, 0)
    print("Slice balance, default vessel, inlet P = 5000 Pa (paper-case3), fully mobilised wall friction")
    print("| phi_w (deg) | " + " | ".join(f"P({d:g} m) Pa" for d in depths) + " | mean P Pa |")
    print("|---" * (len(depths) + 2) + "|")
    profiles = {}
    for a in angles:
        s = slice_profile(cfg, a, 5000.0)
        profiles[a] = s
        vals = [np.interp(d, s.depth_m, s.P_Pa) for d in depths]
        print(f"| {a:g} | " + " | ".join(f"{v:.0f}" for v in vals) + f" | {np.mean(s.P_Pa):.0f} |")
    a53 = wall_friction_for_level(cfg, 5300.0, 5000.0)
    print(f"\nwall friction angle for the paper's mean P = 5.3e3 Pa: phi_w = {a53:.2f} deg")
    s2 = slice_profile(cfg, 0.0, None)
    print(f"frictionless walls, inlet P from the EOS (966 Pa): P = {s2.P_Pa[0]:.0f} Pa at the top, "
          f"{np.interp(11.9, s2.depth_m, s2.P_Pa):.0f} Pa at 11.9 m (paper case 2: ~0 to 1.8e4 Pa)")
    if args.figure:
        import matplotlib.pyplot as plt

        from foamgran.post.plotting import finish_depth

        fig, ax = plt.subplots(figsize=(5, 4.5))
        for a, s in profiles.items():
            ax.plot(s.P_Pa / 1e3, s.depth_m, label=f"$\\phi_w$ = {a:g}°")
        ax.axvline(5.3, color="k", ls="--", lw=0.8, label="paper case 3, ~5.3 kPa")
        finish_depth(fig, ax, "P (kPa), slice balance",
                     f"Slice balance: walls carry the column\n(paper level needs $\\phi_w$ = {a53:.1f}°)",
                     args.figure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
