"""The paper's quantitative statements beside ours: value, difference, status.

Each check states its own criterion; "differs" is reported as such, never
loosened to pass. Cases that are missing or did not converge give "not run"
(the case table says which and why).
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np

from ..post.janssen import G
from .numfmt import sig

RHO = 1132.4


def _interp(depth, values, at: float) -> float:
    return float(np.interp(at, depth, values))


def _row(statement, paper, ours, diff, ok, criterion, basis: str = "") -> dict:
    return {"statement": statement, "paper": paper, "ours": ours, "difference": diff,
            "status": "not run" if ok is None else ("reproduced" if ok else "differs"), "criterion": criterion,
            "basis": basis}


def grid_label(s: dict) -> str:
    """NRxNZ of a vessel summary, NXxNY of a channel one."""
    p = s["parameters"]
    return f"{p['grid']['nr']}x{p['grid']['nz']}" if "grid" in p else f"{p.get('nx')}x{p.get('ny')}"


def case_basis(name: str, s: dict) -> str:
    """Which run a value comes from: case, grid, and the last drift report
    (a Mohr-Coulomb vessel run meets its criterion while P still creeps)."""
    txt = f"{name} {grid_label(s)}"
    d = s.get("drift")
    if d:
        txt += f" (P drift {d['value']:.1e} of max P per {d['window']} iterations at the end)"
    return txt


def _basis(runs: dict[str, dict], *names: str) -> str:
    return "; ".join(case_basis(n, runs[n]) for n in names if n in runs)


def channel_claims(runs: dict[str, dict]) -> list[dict]:
    rows = []
    s0 = runs.get("channel_D2_phi0")
    if s0:
        r = s0["derived"]["profile_min_over_max"]
        rows.append(_row("phi = 0: flat velocity profile (pure slip)", "flat", f"min/max = {sig(r)}", f"{1 - r:.2%}",
                         r > 0.95, "min/max across > 0.95", _basis(runs, "channel_D2_phi0")))
        cl = s0["centerline"]
        pb = cl["P_Pa"][-1]
        rows.append(_row("phi = 0: hydrostatic P, 1.3e5 Pa at 12 m", "1.3e5 Pa",
                         f"{sig(pb)} Pa at {sig(cl['depth_m'][-1])} m", f"{pb / 1.3e5 - 1:+.1%}",
                         abs(_interp(cl["depth_m"], cl["P_Pa"], 10.0) / (RHO * G * 10) - 1) < 0.02,
                         "P(10 m) within 2 % of rho g z", _basis(runs, "channel_D2_phi0")))
    else:
        rows.append(_row("phi = 0: hydrostatic P, flat profile", "1.3e5 Pa", "-", "-", None, "-"))
    d1, d3 = runs.get("channel_D1_phi30"), runs.get("channel_D3_phi30")
    if d1 and d3:
        p1 = _interp(d1["centerline"]["depth_m"], d1["centerline"]["P_Pa"], 9.0)
        p3 = _interp(d3["centerline"]["depth_m"], d3["centerline"]["P_Pa"], 9.0)
        rows.append(_row("saturated P proportional to D (phi = 30)", "P(D=3)/P(D=1) = 3", f"{sig(p3 / p1)} (at 9 m)",
                         f"{p3 / p1 / 3 - 1:+.1%}", abs(p3 / p1 / 3 - 1) <= 0.10, "ratio within 3 +/- 10 %",
                         _basis(runs, "channel_D1_phi30", "channel_D3_phi30")))
    else:
        rows.append(_row("saturated P proportional to D", "ratio 3", "-", "-", None, "-"))
    phis = sorted((s["parameters"]["phi"], s) for k, s in runs.items() if k.startswith("channel_D2_phi"))
    if len(phis) >= 2:
        p9 = [_interp(s["centerline"]["depth_m"], s["centerline"]["P_Pa"], 9.0) for _, s in phis]
        txt = ", ".join(f"{ph:g}: {p / 1e3:.1f}" for (ph, _), p in zip(phis, p9, strict=True))
        rows.append(_row("P decreases as phi grows (D = 2)", "monotone", f"P(9 m) kPa: {txt}", "-",
                         all(a > b for a, b in pairwise(p9)), "strictly decreasing",
                         _basis(runs, *(k for k in runs if k.startswith("channel_D2_phi")))))
    s20 = runs.get("channel_D2_phi20")
    if s20:
        c = s20["derived"]["core_min_over_max"]
        rows.append(_row("phi = 20: plug flow in the core", "plug", f"core spread {1 - c:.3%}", "-", 1 - c < 0.01,
                         "middle-half spread < 1 %", _basis(runs, "channel_D2_phi20")))
    return rows


def _inlet_drop(s: dict, depth: float) -> float:
    """P on the axis just below an axis inlet over P at mid-radius there (1 = no drop)."""
    ax, mid = s["axis"], s["axial"]
    d = np.array(ax["depth_m"])
    sel = (d >= depth) & (d <= depth + 0.5)
    if not sel.any():
        return math.nan
    i = np.where(sel)[0][np.argmin(np.array(ax["P_Pa"])[sel])]
    ref = _interp(mid["depth_m"], mid["P_Pa"], float(d[i]))
    return float(ax["P_Pa"][i] / ref) if ref > 0 else math.nan


def vessel_claims(runs: dict[str, dict], grid: dict | None) -> list[dict]:
    rows = []
    c2, c3 = runs.get("vessel_case2"), runs.get("vessel_case3")
    if c2:
        a = c2["axial"]
        top, bot = a["P_Pa"][0], a["P_Pa"][-1]
        rows.append(_row("case 2: P at mid-radius rises ~linearly from ~0 to 1.8e4 Pa", "0 -> 1.8e4 Pa",
                         f"{sig(top)} -> {sig(bot)} Pa", f"{bot / 1.8e4 - 1:+.0%} at the bottom",
                         abs(bot / 1.8e4 - 1) < 0.5, "bottom value within 50 % (order of magnitude)",
                         _basis(runs, "vessel_case2")))
        r1, r2 = _inlet_drop(c2, 3.0), _inlet_drop(c2, 5.0)
        rows.append(_row("case 2: P drops toward 0 near inlets 1 and 2", "-> 0",
                         f"axis/mid-radius P below the inlets: {r1:.2f}, {r2:.2f}", "-",
                         max(r1, r2) < 0.25, "axis P below each inlet < 25 % of mid-radius P",
                         _basis(runs, "vessel_case2")))
    else:
        rows.append(_row("case 2 (viscous) profiles", "0 -> 1.8e4 Pa", "-", "-", None, "-"))
    if not c3:
        for st, paper in (("case 3: P nearly constant, 5e3 Pa top to 5.6e3 Pa bottom (~5.3e3 mean)", "5.3e3 Pa mean"),
                          ("case 3 P far below case 2's", "5.6e3 vs 1.8e4 at the bottom"),
                          ("case 3: P drops near inlets 1 and 2 but not to 0", "drop, > 0")):
            rows.append(_row(st, paper, "-", "-", None, "case 3 did not converge or was not run"))
    if c3:
        a = c3["axial"]
        top, bot, mean = a["P_Pa"][0], a["P_Pa"][-1], float(np.mean(a["P_Pa"]))
        rows.append(_row("case 3: P nearly constant, 5e3 Pa top to 5.6e3 Pa bottom (~5.3e3 mean)", "5.3e3 Pa mean",
                         f"{sig(top)} -> {sig(bot)} Pa, mean {sig(mean)}", f"{mean / 5.3e3 - 1:+.0%} (mean)",
                         abs(mean / 5.3e3 - 1) < 0.2, "mean within 20 %", _basis(runs, "vessel_case3")))
        if c2:
            rows.append(_row("case 3 P far below case 2's", "5.6e3 vs 1.8e4 at the bottom",
                             f"{sig(bot)} vs {sig(c2['axial']['P_Pa'][-1])} Pa",
                             "-", bot < 0.5 * c2["axial"]["P_Pa"][-1], "case 3 bottom < half of case 2's",
                             _basis(runs, "vessel_case3", "vessel_case2")))
        r1, r2 = _inlet_drop(c3, 3.0), _inlet_drop(c3, 5.0)
        rows.append(_row("case 3: P drops near inlets 1 and 2 but not to 0", "drop, > 0",
                         f"axis/mid-radius P below the inlets: {r1:.2f}, {r2:.2f}", "-",
                         0.05 < min(r1, r2) and max(r1, r2) < 0.9, "ratio between 5 % and 90 %",
                         _basis(runs, "vessel_case3")))
    mc = sorted(k for k in runs if k.startswith("vessel_case3_phi") or k == "vessel_case3")
    phis = sorted((runs[k]["parameters"]["phi"], runs[k]) for k in mc)
    if len(phis) < 2:
        rows.append(_row("P decreases as phi grows (vessel)", "monotone", "-", "-", None,
                         "needs two converged Mohr-Coulomb vessel cases"))
    else:
        means = [float(np.mean(s["axial"]["P_Pa"])) for _, s in phis]
        txt = ", ".join(f"{ph:g}: {m / 1e3:.2f}" for (ph, _), m in zip(phis, means, strict=True))
        rows.append(_row("P decreases as phi grows (vessel)", "monotone", f"mean P kPa: {txt}", "-",
                         all(x > y for x, y in pairwise(means)), "strictly decreasing", _basis(runs, *mc)))
    if not (grid and grid.get("dp")):
        rows.append(_row("grid: inlet-outlet p difference changes ~30 %, ~3 %, ~0 % per refinement",
                         "30 %, 3 %, ~0 %", "-", "-", None, "needs at least two converged grids"))
    else:
        def steps(v: list[float]) -> list[float]:
            return [abs(b / a - 1) for a, b in pairwise(v)]

        ch, che = steps(grid["dp"]), steps(grid["dp_excess"])
        txt = (", ".join(f"{c:.1%}" for c in ch) + " (without the hydrostatic head: "
               + ", ".join(f"{c:.1%}" for c in che) + f"; {grid['preset']})")
        rows.append(_row("grid: inlet-outlet p difference changes ~30 %, ~3 %, ~0 % per refinement",
                         "30 %, 3 %, ~0 %", txt, "-",
                         (ch[-1] < 0.03 and che[-1] < 0.03) if len(ch) >= 3 else None,
                         "last two of the four grids within 3 %, with and without the hydrostatic head",
                         f"{grid['preset']} on {', '.join(grid['grids'])}"))
    return rows
