"""OUTDIR/report.html (self-contained, figures embedded) and OUTDIR/study.json."""

from __future__ import annotations

import base64
import html
import json
import math
import shutil
from pathlib import Path

import numpy as np

from ..vessel.slice_balance import G
from . import figures
from .claims import channel_claims, grid_label, vessel_claims
from .gci import grid_convergence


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


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{path.name}">'
            f"<figcaption>{path.name}</figcaption></figure>")


def write_report(outdir: Path, runs: dict[str, dict], outcomes: list, grid_cases, quick: bool) -> dict:
    figdir = outdir / "figures"
    figdir.mkdir(parents=True, exist_ok=True)
    figs: list[Path] = []

    def copy_case_fig(case: str, name: str, as_name: str) -> None:
        src = outdir / "cases" / case / "post" / name
        if src.is_file():
            shutil.copy(src, figdir / as_name)
            figs.append(figdir / as_name)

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

    def table(rows: list[dict], cols: list[str]) -> str:
        head = "".join(f"<th>{html.escape(c)}</th>" for c in cols)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(str(r.get(c, '')))}</td>" for c in cols) + "</tr>"
                       for r in rows)
        return f"<table><tr>{head}</tr>{body}</table>"

    parts = [
        "<!doctype html><html><head><meta charset='utf-8'><title>foamgran study</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
        "td,th{border:1px solid #bbb;padding:3px 6px;font-size:13px}img{max-width:100%}"
        "figure{display:inline-block;margin:6px;max-width:48%}</style></head><body>",
        f"<h1>foamgran: Djebbar, Beale &amp; Sayed (2000) reproduced{' (quick)' if quick else ''}</h1>",
        "<h2>Paper statements beside ours</h2>",
        table(claims, ["statement", "paper", "ours", "difference", "status", "criterion", "basis"]),
        "<h2>Cases</h2>",
        "<p>drift: max|P - P one drift window before| / max P at the end of the run (the solver's "
        "SIMPLE.convergence.driftWindow, 1000 iterations by default). A Mohr-Coulomb vessel "
        "case meets its criterion while P still creeps (README, case 3): read its values as the state where "
        "the criterion held, not as a steady state.</p>",
        table(study["cases"], ["name", "grid", "status", "iterations", "wall_time_s", "drift", "message"]),
    ]
    if grid:
        parts += ["<h2>Grid study</h2>",
                  "<pre>" + html.escape(json.dumps({k: v for k, v in grid.items() if k != "gci_P_mid_radius"},
                                                   indent=1, default=float)) + "</pre>"]
        if "gci_P_mid_radius" in grid:
            g = grid["gci_P_mid_radius"]
            parts.append(f"<p>GCI of P at mid-radius (fine grid): median {g['gci_fine_median']}, max "
                         f"{g['gci_fine_max']}, "
                         f"observed order median {g['order_median']}, points without an order "
                         f"{g['points_without_order']}</p>")
    if study["operator"]:
        parts += ["<h2>For the operator</h2>",
                  f"<pre>{html.escape(json.dumps(study['operator'], indent=1, default=float))}</pre>"]
    parts += ["<h2>Figures</h2>"] + [_img(f) for f in figs] + ["</body></html>"]
    (outdir / "report.html").write_text("\n".join(parts))
    return study
