"""OUTDIR/report.html (self-contained, figures embedded) and OUTDIR/study.json."""

from __future__ import annotations

import base64
import html
import json
import math
import re
import shutil
from pathlib import Path

import numpy as np

from ..vessel.slice_balance import G
from . import figures
from .claims import channel_claims, grid_label, vessel_claims
from .gci import grid_convergence
from .numfmt import pct, sig


def _hydrostatic_head(summary: dict) -> float:
    """rho_f g (depth of the last minus the first mid-radius point) [Pa]."""
    depth = summary["axial"]["depth_m"]
    return summary["parameters"]["config"]["rho_f"] * G * (depth[-1] - depth[0])


def grid_study(runs: dict[str, dict], grid_cases: list[tuple[str, tuple[int, int]]]) -> dict | None:
    have = [(k, g) for k, g in grid_cases if k in runs]
    if len(have) < 2:
        return None
    cells = [g[0] * g[1] for _, g in have]
    dp = [runs[k]["axial"]["p_Pa"][0] - runs[k]["axial"]["p_Pa"][-1] for k, _ in have]
    # The same difference without the liquid's hydrostatic head between the
    # two mid-radius points (~99 % of it for paper-case2, and grid-free):
    # the part the flow makes, a sharper test of grid independence
    dp_excess = [d + _hydrostatic_head(runs[k]) for d, (k, _) in zip(dp, have, strict=True)]
    out: dict = {"preset": runs[have[0][0]]["parameters"]["preset"],
                 "grids": [f"{g[0]}x{g[1]}" for _, g in have], "cells": cells, "dp": dp,
                 "dp_excess": dp_excess, "converged": [runs[k]["converged"] for k, _ in have]}
    if len(have) >= 3:
        h = tuple(1 / math.sqrt(c) for c in cells[-3:][::-1])  # fine, medium, coarse
        out["gci_dp"] = grid_convergence(h, tuple(dp[-3:][::-1])).to_dict()
        out["gci_dp_excess"] = grid_convergence(h, tuple(dp_excess[-3:][::-1])).to_dict()
        z = np.linspace(0.5, 11.5, 23)
        prof = [np.interp(z, runs[k]["axial"]["depth_m"], runs[k]["axial"]["P_Pa"]) for k, _ in have[-3:]][::-1]
        g = [grid_convergence(h, (prof[0][i], prof[1][i], prof[2][i])) for i in range(len(z))]
        vals = [x.gci_fine for x in g if x.gci_fine is not None]
        orders = [x.order for x in g if x.order is not None]
        out["gci_P_mid_radius"] = {
            "depth_m": z.tolist(), "gci_fine": [x.gci_fine for x in g], "order": [x.order for x in g],
            "gci_fine_median": float(np.median(vals)) if vals else None,
            "gci_fine_max": float(np.max(vals)) if vals else None,
            "order_median": float(np.median(orders)) if orders else None,
            "points_without_order": int(sum(x.order is None for x in g)),
        }
    return out


def operator_numbers(runs: dict[str, dict]) -> dict:
    """Per vessel case: wall load, screens, hang-up risk (from post's summary)."""
    out = {}
    for k, s in runs.items():
        if s.get("kind") != "vessel":
            continue
        w = s.get("wall", {})
        out[k] = {
            "wall_P_max_Pa": max(w["P_Pa"]) if w.get("P_Pa") else None,
            "wall_P_mean_Pa": float(np.mean(w["P_Pa"])) if w.get("P_Pa") else None,
            "screens": s.get("operator", {}).get("screens"),
            "hang_up": s.get("operator", {}).get("hang_up"),
            "ports": s.get("ports"),
            "liquor_path": {i: {o: round(v["fraction"], 4) for o, v in d.get("to", {}).items()}
                            for i, d in (s.get("liquor_path") or {}).items()},
        }
    return out


def _img(path: Path, note: str = "") -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    cap = html.escape(path.name) + (f' <span class="nc">{html.escape(note)}</span>' if note else "")
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{html.escape(path.name)}">'
            f"<figcaption>{cap}</figcaption></figure>")


_CSS = ("body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse;margin:6px 0}"
        "td,th{border:1px solid #bbb;padding:3px 6px;font-size:13px}th{background:#eee}"
        "td.num{text-align:right;white-space:nowrap}td.nc{color:#a00;font-style:italic}"
        "caption{text-align:left;font-size:13px;padding:2px 0}img{max-width:100%}"
        "figure{display:inline-block;margin:6px;max-width:48%}"
        ".side{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}.side figure{max-width:460px;margin:0}"
        ".side .tables{flex:1;min-width:360px}")

Cell = str | tuple[str, str]  # text, or (text, CSS class of the cell)


def _td(c: Cell, colspan: int = 1) -> str:
    text, cls = c if isinstance(c, tuple) else (c, "")
    if not cls and _NUMERIC.fullmatch(text):
        cls = "num"
    attrs = (f' class="{cls}"' if cls else "") + (f' colspan="{colspan}"' if colspan > 1 else "")
    return f"<td{attrs}>{html.escape(str(text))}</td>"


_NUMERIC = re.compile(r"-?\d[\d.]*(e-?\d+)?( ?- ?-?\d[\d.]*(e-?\d+)?)?")


def _table(head: list[str], rows: list[list[Cell]], name: str, caption: str = "") -> str:
    """An HTML table; a row shorter than the header ends in one cell spanning
    the rest (e.g. "not converged (4000 iterations)")."""
    out = [f'<table class="{html.escape(name)}">']
    if caption:
        out.append(f"<caption>{html.escape(caption)}</caption>")
    out.append("<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>")
    for r in rows:
        cells = [_td(c) for c in r[:-1]] + [_td(r[-1], len(head) - len(r) + 1)] if r else []
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "".join(out)


def status_text(o) -> str:
    """What an unconverged or failed case is, for a table cell in place of its numbers."""
    if o is None:
        return "not run"
    it = o.summary.get("iterations") if o.summary else None
    if o.status == "not_converged":
        return f"not converged ({it} iterations): no values" if it is not None else "not converged: no values"
    label = o.status.replace("_", " ")
    return f"{label}" + (f" after {it} iterations" if it is not None else "") + ": no values"


def _kpa(x: float | None) -> str:
    return sig(None if x is None else x / 1e3)


def _range(r: list[float] | None, missing: str = "none") -> str:
    return missing if not r else f"{sig(r[0])} - {sig(r[1])}"


def _order(g: dict) -> Cell:
    if g["order"] is not None and g["order"] > 0:
        return sig(g["order"])
    why = "oscillatory" if g["oscillatory"] else "no monotone convergence"
    return (f"none ({why})", "nc")


def _gci(x: float | None) -> Cell:
    return pct(x) if x is not None else ("none (no order)", "nc")


def _grid_section(grid: dict | None, grid_cases, by_name: dict, fig: Path | None) -> list[str]:
    if not grid_cases:
        return []
    out = ["<h2>Grid study</h2>"]
    # every planned grid, converged or not: the study's numbers come from the converged ones
    dp = dict(zip(grid["grids"], zip(grid["dp"], grid["dp_excess"], strict=True), strict=True)) if grid else {}
    rows: list[list[Cell]] = []
    prev: tuple[float, float] | None = None
    for name, (nr, nz) in grid_cases:
        g = f"{nr}x{nz}"
        if g in dp:
            d, e = dp[g]
            ch = ("-", "-") if prev is None else (pct(abs(d / prev[0] - 1)), pct(abs(e / prev[1] - 1)))
            rows.append([g, str(nr * nz), "converged", _kpa(d), ch[0], _kpa(e), ch[1]])
            prev = (d, e)
        else:
            rows.append([g, str(nr * nz), (status_text(by_name.get(name)), "nc")])
    preset = grid["preset"] if grid else "paper-case2"
    tables = [_table(["grid (NR x NZ)", "cells", "status", "Δp = p(top) - p(bottom) (kPa)",
                      "change from the grid above (%)", "Δp without the hydrostatic head (kPa)",
                      "change from the grid above (%)"],
                     rows, "grid-study",
                     f"{preset}: pore-pressure difference p(top) - p(bottom) on mid-radius per grid; without the "
                     "liquor's hydrostatic head it is the part the flow makes")]
    if grid and "gci_dp" in grid:
        fine, med, coarse = grid["grids"][-1], grid["grids"][-2], grid["grids"][-3]
        crow: list[list[Cell]] = []
        for label, g in (("Δp inlet-outlet", grid["gci_dp"]),
                         ("Δp without the hydrostatic head", grid["gci_dp_excess"])):
            crow.append([label, _kpa(g["f"][0]), _kpa(g["extrapolated"]), _order(g), _gci(g["gci_fine"]),
                         _gci(g["gci_medium"]), sig(g["asymptotic_ratio"], missing="none")])
        m = grid.get("gci_P_mid_radius")
        if m:
            n = len(m["depth_m"])
            crow.append([f"P on mid-radius, {n} depths {sig(m['depth_m'][0])} - {sig(m['depth_m'][-1])} m",
                         "-", "-",
                         f"median {sig(m['order_median'], missing='none')}; none at {m['points_without_order']} "
                         f"of {n} depths",
                         f"median {pct(m['gci_fine_median'], missing='none')}, max "
                         f"{pct(m['gci_fine_max'], missing='none')}", "-", "-"])
        tables.append(_table(["quantity", f"value on {fine} (kPa)", "Richardson extrapolation (kPa)",
                              "observed order p (-)", f"GCI {fine} (%)", f"GCI {med} (%)", "asymptotic ratio (-)"],
                             crow, "gci",
                             f"Grid convergence index (Roache, safety factor 1.25) on {fine}, {med}, {coarse}; "
                             "asymptotic ratio ~1 in the asymptotic range"))
    else:
        n = len(grid["grids"]) if grid else 0
        tables.append(f"<p>GCI and observed order: need three converged grids; {n} converged.</p>")
    out.append('<div class="side">' + (_img(fig) if fig else "") + '<div class="tables">' + "".join(tables)
               + "</div></div>")
    return out


def _operator_section(runs: dict[str, dict], outcomes: list, grid_cases, figs: list[Path]) -> list[str]:
    grid_only = {k for k, _ in grid_cases if "_grid" in k}  # the study's own case is the base grid
    vessel = [o for o in outcomes if o.case.kind == "vessel" and o.case.name not in grid_only]
    if not vessel:
        return []
    out = ["<h2>For the operator</h2>",
           "<p>Per vessel case of the study (the grid-study runs are in the grid study). Wall load: solid "
           "pressure P in the outermost cell of each row, the load the shell sees. Hang-up: the share of the "
           "vessel's volume where the chips move slower than 10 % of their inflow speed. Flows through a port "
           "are positive out of the vessel.</p>"]
    rows: list[list[Cell]] = []
    for o in vessel:
        s = runs.get(o.case.name)
        if not s:
            rows.append([o.case.name, (status_text(o), "nc")])
            continue
        w = (s.get("wall") or {}).get("P_Pa") or []
        h = (s.get("operator") or {}).get("hang_up") or {}
        rows.append([o.case.name, _kpa(max(w)) if w else ("no wall data", "nc"),
                     _kpa(float(np.mean(w))) if w else ("no wall data", "nc"),
                     pct(h.get("volume_fraction"), missing="no data"),
                     _range(h.get("depth_range_m")), _range(h.get("radius_range_m"))])
    table = _table(["case", "wall P max (kPa)", "wall P mean (kPa)", "hang-up volume (% of vessel)",
                    "hang-up depths (m)", "hang-up radii (m)"], rows, "operator", "Wall load and hang-up per case")
    out.append('<div class="side">' + "".join(_img(f) for f in figs) + '<div class="tables">' + table
               + "</div></div>")
    for o in vessel:
        s = runs.get(o.case.name)
        out.append(f"<h3>{html.escape(o.case.name)}</h3>")
        if not s:
            out.append(f'<p class="nc">{html.escape(status_text(o))}.</p>')
            continue
        scr = (s.get("operator") or {}).get("screens") or {}
        out.append(_table(
            ["screen", "band depths (m)", "liquor out (kg/s)", "mean liquor velocity through it (mm/s)",
             "mean solid P at the screen (kPa)"],
            [[n, _range(d.get("depth_m"), "-"), sig(d.get("liquid_out_kg_s")),
              sig(None if d.get("mean_liquid_velocity_m_s") is None else 1e3 * d["mean_liquid_velocity_m_s"]),
              _kpa(d.get("solid_pressure_at_screen_Pa"))] for n, d in scr.items()] or [[("no screen data", "nc")]],
            "screens", "Extraction screens"))
        lp = s.get("liquor_path")
        if lp:
            outs = sorted({t for d in lp.values() for t in d.get("to", {})})
            out.append(_table(
                ["liquor inlet", "inflow (L/s)"] + [f"to {t} (% of the inlet's liquor)" for t in outs]
                + ["accounted for (%)"],
                [[i, sig(1e3 * d["inflow_m3_s"]) if d.get("inflow_m3_s") is not None else "-"]
                 + [pct(d["to"][t]["fraction"]) if t in d.get("to", {}) else "0" for t in outs]
                 + [pct(d["outflow_m3_s"] / d["inflow_m3_s"]) if d.get("inflow_m3_s") else "-"]
                 for i, d in lp.items()],
                "liquor-path", "Where each inlet's liquor leaves (steady tracer on the converged liquor flux)"))
        else:
            out.append('<p class="nc">Liquor path: not computed (the liquorPath utility failed).</p>')
        ports = s.get("ports") or {}
        if ports:
            out.append(_table(["port", "chips (kg/s)", "liquor (kg/s)"],
                              [[n, sig(d.get("solid_kg_s")), sig(d.get("liquid_kg_s"))] for n, d in ports.items()],
                              "ports", "Mass flow through each port, whole vessel, positive out "
                              "(sources: inlets 1 and 2 together)"))
    return out


def write_report(outdir: Path, runs: dict[str, dict], outcomes: list, grid_cases, quick: bool) -> dict:
    figdir = outdir / "figures"
    figdir.mkdir(parents=True, exist_ok=True)
    figs: list[Path] = []
    by_name = {o.case.name: o for o in outcomes}
    notes: dict[str, str] = {}  # figure -> what its caption must say besides its name

    def copy_case_fig(case: str, name: str, as_name: str) -> None:
        src = outdir / "cases" / case / "post" / name
        if src.is_file():
            shutil.copy(src, figdir / as_name)
            figs.append(figdir / as_name)
            if case not in runs:  # post draws the last iterate of an unconverged case too
                notes[as_name] = f"{case}: {status_text(by_name.get(case)).removesuffix(': no values')}; " \
                                 "the last iterate, not a result"

    copy_case_fig("channel_D2_phi20", "fig02_velocity_vectors.png", "fig02_velocity_vectors.png")
    for fn in (figures.fig03_profiles, figures.fig04_width, figures.fig05_phi):
        n = fn(figdir, runs)
        if n:
            figs.append(figdir / n)
    copy_case_fig("vessel_case2", "fig06_velocity_vectors.png", "fig06_velocity_vectors_case2.png")
    copy_case_fig("vessel_case2", "fig07_fields.png", "fig07_fields_case2.png")
    copy_case_fig("vessel_case3", "fig07_fields.png", "fig07_fields_case3.png")
    for fn in (figures.fig08_cases, figures.fig09_phi):
        n = fn(figdir, runs)
        if n:
            figs.append(figdir / n)
    n = figures.fig10_grid(figdir, runs, grid_cases)
    if n:
        figs.append(figdir / n)
    for fn in (figures.fig_wall_load, figures.fig_hang_up):
        n = fn(figdir, runs)
        if n:
            figs.append(figdir / n)

    grid = grid_study(runs, grid_cases)
    claims = channel_claims(runs) + vessel_claims(runs, grid)
    study = {
        "quick": quick,
        "cases": [{"name": o.case.name, "kind": o.case.kind, "flags": o.case.flags, "status": o.status,
                   "converged": bool(o.summary and o.summary.get("converged")),
                   "iterations": o.summary.get("iterations") if o.summary else None,
                   "wall_time_s": round(o.summary["wall_time_s"], 2) if o.summary else None,
                   "grid": grid_label(o.summary) if o.summary else None,
                   "drift": (o.summary.get("drift") or {}).get("value") if o.summary else None,
                   "folder": str(o.folder), "message": o.message} for o in outcomes],
        "claims": claims,
        "grid_study": grid,
        "operator": operator_numbers(runs),
        "figures": [f.name for f in figs],
    }
    (outdir / "study.json").write_text(json.dumps(study, indent=1, default=float) + "\n")

    placed = {"fig10_grid.png", "operator_wall_load.png", "operator_hang_up.png"}
    fig_by_name = {f.name: f for f in figs}
    parts = [
        "<!doctype html><html lang='en'><head><meta charset='utf-8'><title>foamgran study</title>",
        f"<style>{_CSS}</style></head><body>",
        f"<h1>foamgran: Djebbar, Beale &amp; Sayed (2000) reproduced{' (quick)' if quick else ''}</h1>",
        "<h2>Paper statements beside ours</h2>",
        _table(["statement", "paper", "ours", "difference", "status", "criterion", "basis"],
               [[c[k] for k in ("statement", "paper", "ours", "difference", "status", "criterion", "basis")]
                for c in claims], "claims"),
        "<h2>Cases</h2>",
        "<p>drift: max|P - P one drift window before| / max P at the end of the run (the solver's "
        "SIMPLE.convergence.driftWindow, 1000 iterations by default). A Mohr-Coulomb vessel "
        "case meets its criterion while P still creeps (docs/design.md 3.5, \"Drift\"): read its values as the "
        "state where the criterion held, not as a steady state.</p>",
        _table(["case", "grid", "status", "iterations", "wall time (s)", "drift (-)", "message"],
               [[c["name"], c["grid"] or "-", c["status"].replace("_", " "), sig(c["iterations"]),
                 sig(c["wall_time_s"]), sig(c["drift"]), c["message"]] for c in study["cases"]], "cases"),
    ]
    parts += _grid_section(grid, grid_cases, by_name, fig_by_name.get("fig10_grid.png"))
    parts += _operator_section(runs, outcomes, grid_cases,
                               [fig_by_name[n] for n in ("operator_wall_load.png", "operator_hang_up.png")
                                if n in fig_by_name])
    parts += ["<h2>Figures</h2>"] + [_img(f, notes.get(f.name, "")) for f in figs if f.name not in placed]
    parts.append("</body></html>")
    (outdir / "report.html").write_text("\n".join(parts) + "\n")
    return study
