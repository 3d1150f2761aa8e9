"""`foamgran post` for a vessel case: axial profiles, mass balance, port flows, figures.

The axis of the vessel is y (top at y = height); the radius is the distance
from it, hypot(x, z) (a wedge's cell centres lie on the x-y plane, a 3-D
sector's off it). Mid-radius means r = half the local vessel radius,
interpolated along each cell row (`rows`: on a mesh whose cells are not in
exact rows, the cells between two gaps in their centre heights).
"""

from __future__ import annotations

import re
from itertools import pairwise
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .channel import convergence_figure  # noqa: E402
from .foamdata import CellData, read_latest, read_time  # noqa: E402
from .logs import COUPLED_CONVERGENCE, NEWTON_CONVERGENCE, VESSEL_CONVERGENCE  # noqa: E402
from .oddeven import odd_even_summary  # noqa: E402
from .plotting import finish_depth  # noqa: E402
from .summary import status_label, summary_header, write_summary  # noqa: E402

_PORT = re.compile(r"^Port (\S+): solid (\S+) liquid (\S+)")
_SOURCES = re.compile(r"^Port sources: solid (\S+) liquid (\S+)")
# the cell-by-cell continuity error of each phase at the end of a run
# (granularTwoPhaseFoam's massBalance.H; the coupled solver logs the same line)
_CONTINUITY = re.compile(r"^Continuity error \(sum \|div\| V / inflow\): solid = (\S+) liquid = (\S+)")


def local_radius(zones: list[dict], depth: np.ndarray) -> np.ndarray:
    r = np.full(np.shape(depth), np.nan)
    for z in zones:
        sel = (depth >= z["depth_top"]) & (depth <= z["depth_bottom"])
        r[sel] = z["radius"]
    return r


def rows(data: CellData) -> tuple[np.ndarray, list[np.ndarray]]:
    """Cell-row heights and, per row, the cell indices sorted by radius. On a mesh
    whose cells lie in rows (foamgran's blockMesh wedge or 3-D sector) a row is
    the cells of one centre height. On any other (cells not in exact rows, e.g.
    a perturbed one; known by data.heights, each cell's extent in y) a row is
    the cells between two gaps in their sorted centre heights wider than half
    the lowest cell, at its mean centre height: rows that the perturbation
    moved by less than that are still told apart, whatever the cell heights."""
    y = np.round(data.centres[:, 1], 9)
    ys = np.unique(y)
    r = data.radii
    if len(ys) <= len(y) // 2 or data.heights is None:
        return ys, [np.where(y == yy)[0][np.argsort(r[y == yy])] for yy in ys]
    order = np.argsort(data.centres[:, 1])
    gaps = np.diff(data.centres[order, 1]) > 0.5 * float(np.min(data.heights))
    groups = np.split(order, np.nonzero(gaps)[0] + 1)
    heights = np.array([data.centres[ii, 1].mean() for ii in groups])
    return heights, [ii[np.argsort(r[ii])] for ii in groups]


def axial_profile(data: CellData, height: float, zones: list[dict]) -> dict:
    ys, idx = rows(data)
    depth = height - ys
    R = local_radius(zones, depth)
    out = {"r_m": [], "depth_m": [], "P_Pa": [], "p_Pa": [], "r_s": [], "v_s_m_s": [], "v_f_m_s": []}
    for d, rr, ii in sorted(zip(depth, R, idx, strict=True), key=lambda t: t[0]):
        x = data.radii[ii]
        rm = 0.5 * rr
        out["r_m"].append(float(rm))
        out["depth_m"].append(float(d))
        for key, field in (("P_Pa", "P"), ("p_Pa", "p"), ("r_s", "alpha.solid")):
            out[key].append(float(np.interp(rm, x, data.fields[field][ii])))
        # phase velocities along the depth (positive downward), beyond the contract
        for key, field in (("v_s_m_s", "U.solid"), ("v_f_m_s", "U.liquid")):
            out[key].append(float(np.interp(rm, x, -data.fields[field][ii, 1])))
    return out


def mid_radius_mean(axial: dict, top: float = 1.0, bottom: float = 11.0) -> float:
    """The mid-radius P (summary.json `axial`) averaged over the rows between
    `top` and `bottom` m deep."""
    z, P = np.array(axial["depth_m"]), np.array(axial["P_Pa"])
    return float(P[(z > top) & (z < bottom)].mean())


def column_profile(data: CellData, height: float, outermost: bool) -> dict:
    """Solid pressure in the outermost (the load the shell sees) or innermost
    (on the axis, where inlets 1 and 2 discharge) cell of each row."""
    ys, idx = rows(data)
    k = -1 if outermost else 0
    r = data.radii
    pairs = sorted(((height - yy, float(data.fields["P"][ii[k]]), float(r[ii[k]]))
                    for yy, ii in zip(ys, idx, strict=True)))
    return {"depth_m": [p[0] for p in pairs], "P_Pa": [p[1] for p in pairs], "r_m": [p[2] for p in pairs]}


def nearest_column(data: CellData, height: float, zones: list[dict], fraction: float = 0.5) -> dict:
    """P in the cell of each row nearest r = `fraction` x the local vessel
    radius, not interpolated (an interpolation between two columns with
    weights 1 - w and w leaves |2 w - 1| of a checkerboard, none midway);
    rows by depth."""
    ys, idx = rows(data)
    depth = height - ys
    R = local_radius(zones, depth)
    r = data.radii
    cells = [ii[np.argmin(np.abs(r[ii] - fraction * rr))] for rr, ii in zip(R, idx, strict=True)]
    order = np.argsort(depth)
    return {"depth_m": [float(depth[k]) for k in order], "P_Pa": [float(data.fields["P"][cells[k]]) for k in order],
            "r_m": [float(r[cells[k]]) for k in order]}


def wall_profile(data: CellData, height: float) -> dict:
    return column_profile(data, height, outermost=True)


def log_port_flows(log: Path) -> dict:
    """The solver's last 'Port ...' block (whole vessel, kg/s, positive out)."""
    ports: dict[str, dict] = {}
    sources = None
    if log.is_file():
        for ln in log.read_text(errors="replace").splitlines():
            if ln.startswith("Port flows"):
                ports = {}
            elif m := _PORT.match(ln):
                ports[m.group(1)] = {"solid_kg_s": float(m.group(2)), "liquid_kg_s": float(m.group(3))}
            elif m := _SOURCES.match(ln):
                sources = {"solid_kg_s": float(m.group(1)), "liquid_kg_s": float(m.group(2))}
    if sources:
        ports["sources"] = sources
    return ports


def log_continuity(log: Path) -> dict[str, float] | None:
    """The solver's last 'Continuity error' line: per phase, the sum over cells
    of |net volume flux out| over the phase's volume inflow (None if the run
    logged none, e.g. one that was stopped)."""
    found = None
    if log.is_file():
        for ln in log.read_text(errors="replace").splitlines():
            if m := _CONTINUITY.match(ln):
                found = {"solid": float(m.group(1)), "liquid": float(m.group(2))}
    return found


def mass_balance(ports: dict, continuity: dict[str, float] | None = None) -> dict:
    """Per phase: the boundary balance of the port flows (in, out, imbalance)
    and the cell-by-cell continuity error (None where the log has none). Under
    the controlled discharge the solid's boundary balance holds by construction;
    the continuity error is the check that can fail."""
    out = {}
    for phase in ("solid", "liquid"):
        vals = [p[f"{phase}_kg_s"] for p in ports.values()]
        inflow = -sum(v for v in vals if v < 0)
        outflow = sum(v for v in vals if v > 0)
        out[phase] = {"in_kg_s": inflow, "out_kg_s": outflow,
                      "imbalance": (inflow - outflow) / inflow if inflow > 0 else None,
                      "continuity": continuity[phase] if continuity else None}
    return out


# A cell whose solid moves slower than this fraction of the inflow speed is
# a hang-up candidate (the column there barely moves compared with the plug)
HANG_UP_FRACTION = 0.1


def operator_view(data: CellData, meta: dict, ports: dict, wall: dict) -> dict:
    """What the plant engineer asks: screens (plugging) and slow regions (hang-up)."""
    p = meta["parameters"]
    cfg, portinfo = p["config"], p.get("ports", {})
    H = cfg["height"]
    screens = {}
    for name, info in portinfo.items():
        if not name.startswith("screen"):
            continue
        flow = ports.get(name, {}).get("liquid_kg_s")
        area = info.get("area_meshed_m2") or info.get("area_m2")
        top, bot = info.get("depth_range_m", [None, None])
        d = np.array(wall["depth_m"])
        sel = (d >= top) & (d <= bot) if top is not None and bot is not None else np.zeros(len(d), bool)
        screens[name] = {
            "liquid_out_kg_s": flow,
            "mean_liquid_velocity_m_s": flow / (cfg["rho_f"] * area) if flow is not None and area else None,
            "solid_pressure_at_screen_Pa": float(np.mean(np.array(wall["P_Pa"])[sel])) if sel.any() else None,
            "depth_m": [top, bot],
        }
    us = np.linalg.norm(data.fields["U.solid"], axis=1)
    v_in = cfg["ports"]["inlet"]["velocity"]
    slow = us < HANG_UP_FRACTION * v_in
    vol = data.volumes
    depths = H - data.centres[slow, 1]
    return {
        "screens": screens,
        "hang_up": {
            "criterion": f"|u_s| < {HANG_UP_FRACTION:g} x inflow speed {v_in:g} m/s",
            "volume_fraction": float(vol[slow].sum() / vol.sum()),
            "depth_range_m": [float(depths.min()), float(depths.max())] if slow.any() else None,
            "radius_range_m": ([float(data.radii[slow].min()), float(data.radii[slow].max())]
                               if slow.any() else None),
        },
    }


def kept_stages(case: Path, run: dict, height: float, zones: list[dict]) -> list[dict]:
    """The converged continuation stages before the last, each with its
    mid-radius profile, from the folders the solver keeps (keepStage.H): a
    stage that converged at iteration N is the one the next stage started
    from. On the finer grids it can be the only converged state of a run."""
    stages = run.get("stages") or []
    out = []
    for (d0, _), (_, end) in pairwise(stages):
        if (case / str(int(end)) / "P").is_file():
            out.append({"d0_1_s": float(d0), "converged_at": int(end),
                        "axial": axial_profile(read_time(case, float(end)), height, zones)})
    return out


def vessel_summary(case: Path, meta: dict, run: dict, data: CellData) -> dict:
    p = meta["parameters"]
    cfg = p["config"]
    ports = log_port_flows(case / run["log"])
    wall = wall_profile(data, cfg["height"])
    axis = column_profile(data, cfg["height"], outermost=False)
    mid = nearest_column(data, cfg["height"], cfg["zones"])
    return summary_header(meta, run, data.time) | {
        "axial": axial_profile(data, cfg["height"], cfg["zones"]),
        "wall": wall,
        "axis": axis,
        # issue 38: the cell-to-cell alternation of P down the mid-radius and axis columns
        "odd_even": odd_even_summary({name: (np.array(c["depth_m"]), np.array(c["P_Pa"]))
                                      for name, c in (("mid_radius", mid), ("axis", axis))}),
        "mass_balance": mass_balance(ports, log_continuity(case / run["log"])) if ports else None,
        "ports": ports,
        "operator": operator_view(data, meta, ports, wall),
        "stages": kept_stages(case, run, cfg["height"], cfg["zones"]),
    }


def _field_map(ax, data: CellData, values: np.ndarray, height: float, title: str, cmap: str, unit: str) -> None:
    c = data.centres
    tc = ax.tricontourf(data.radii, height - c[:, 1], values, levels=24, cmap=cmap)
    plt.colorbar(tc, ax=ax, label=unit, shrink=0.8)
    ax.set_ylim(height, 0)
    ax.set_xlabel("r (m)")
    ax.set_title(title, fontsize=9)


def vessel_figures(case: Path, s: dict, data: CellData) -> list[str]:
    out = case / "post"
    cfg = s["parameters"]["config"]
    H = cfg["height"]
    par = s["parameters"]
    label = f"{par['preset']}, {par['rheology']}" + (", coupled solver" if par.get("solver") == "coupled" else "")
    if par["rheology"] == "MohrCoulomb":
        # phi_w and d0 change the answer as much as phi does
        label += f"\n$\\phi$ = {par['phi']:g}°, $\\phi_w$ = {par['phi_wall']:g}°, $d_0$ = {par['d0']:g} 1/s"
    if not s.get("converged"):
        # a last iterate, not a solution: say so on every figure
        label += f"\n{status_label(s['status'], s['iterations'], s['time'])}"
    files = []
    c = data.centres

    # Fig. 6: velocity vectors of both phases
    fig, axes = plt.subplots(1, 2, figsize=(6.5, 8), sharey=True)
    ys, idx = rows(data)
    keep_rows = set(range(0, len(ys), max(1, len(ys) // 40)))
    sel = np.concatenate([ii[:: max(1, len(ii) // 8)] for k, ii in enumerate(idx) if k in keep_rows])
    # Arrows in screen units (the vessel is 60x taller than wide), length in
    # units of the inflow speed and clipped at 4x so the jets do not hide the plug
    v_in = cfg["ports"]["inlet"]["velocity"]
    for ax, name, col in ((axes[0], "U.solid", "tab:brown"), (axes[1], "U.liquid", "tab:blue")):
        U = data.fields[name][sel]
        mag = np.hypot(U[:, 0], U[:, 1])
        f = np.minimum(mag / v_in, 4.0) / np.maximum(mag, 1e-30)
        # angles="uv" is screen space: physical up is screen up on the depth axis
        ax.quiver(data.radii[sel], H - c[sel, 1], U[:, 0] * f, U[:, 1] * f, color=col,
                  angles="uv", scale_units="inches", scale=8.0, width=0.005)
        ax.set_ylim(H, 0)
        ax.set_xlim(0, max(z["radius"] for z in cfg["zones"]) * 1.05)
        ax.set_xlabel("r (m)")
        ax.set_title(f"{name}: arrow 1/8 in = inflow speed {v_in * 1e3:g} mm/s\n(clipped at 4x)", fontsize=8)
    axes[0].set_ylabel("depth (m)")
    fig.suptitle(f"Velocity vectors, {label}", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "fig06_velocity_vectors.png", dpi=110)
    plt.close(fig)
    files.append("fig06_velocity_vectors.png")

    # Fig. 7: maps of P, r_s and p
    fig, axes = plt.subplots(1, 3, figsize=(9, 8), sharey=True)
    _field_map(axes[0], data, data.fields["P"], H, "solid pressure P", "viridis", "Pa")
    _field_map(axes[1], data, data.fields["alpha.solid"], H, "solid fraction $r_s$", "cividis", "-")
    _field_map(axes[2], data, data.fields["p"], H, "pore pressure p", "plasma", "Pa")
    axes[0].set_ylabel("depth (m)")
    fig.suptitle(label, fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "fig07_fields.png", dpi=110)
    plt.close(fig)
    files.append("fig07_fields.png")

    # Fig. 8: P along mid-radius (and at the wall)
    a, w = s["axial"], s["wall"]
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.plot(np.array(a["P_Pa"]) / 1e3, a["depth_m"], "-", lw=2, label="P at mid-radius")
    ax.plot(np.array(w["P_Pa"]) / 1e3, w["depth_m"], ":", lw=1.5, label="P in the wall cells")
    # the converged continuation stages before the last (kept by the solver)
    for k in s.get("stages") or []:
        ax.plot(np.array(k["axial"]["P_Pa"]) / 1e3, k["axial"]["depth_m"], "--", lw=0.9,
                label=f"mid-radius, stage $d_0$ = {k['d0_1_s']:g} 1/s (converged, it. {k['converged_at']})")
    for z in cfg["zones"][1:]:
        ax.axhline(z["depth_top"], color="0.7", lw=0.8)
    files.append(finish_depth(fig, ax, "P (kPa)", f"Solid pressure, {label}",
                              out / "fig08_pressure_mid_radius.png", height=H))
    return files


_LIQUOR = re.compile(r"^Liquor path: (\S+) -> (\S+) fraction (\S+) flow (\S+)")
_CLOSURE = re.compile(r"^Liquor closure: (\S+) inflow (\S+) outflow (\S+)")


def liquor_path(case: Path, env: dict[str, str]) -> dict | None:
    """Run the liquorPath utility (tracer per inlet) and tabulate where each inlet's liquor leaves."""
    import subprocess

    log = case / "log.liquorPath"
    with open(log, "w") as fh:
        r = subprocess.run(["liquorPath"], cwd=case, env=env, stdout=fh, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        return None
    out: dict = {}
    for ln in log.read_text(errors="replace").splitlines():
        if m := _LIQUOR.match(ln):
            out.setdefault(m.group(1), {"to": {}})["to"][m.group(2)] = {
                "fraction": float(m.group(3)), "flow_m3_s": float(m.group(4))}
        elif m := _CLOSURE.match(ln):
            d = out.setdefault(m.group(1), {"to": {}})
            d["inflow_m3_s"], d["outflow_m3_s"] = float(m.group(2)), float(m.group(3))
    return out


def post_vessel(case: Path, meta: dict, run: dict, env: dict[str, str]) -> dict:
    from .vtk import export_vtk

    data = read_latest(case)
    (case / "post").mkdir(exist_ok=True)
    s = vessel_summary(case, meta, run, data)
    s["liquor_path"] = liquor_path(case, env)
    figs = vessel_figures(case, s, data)
    pattern = (COUPLED_CONVERGENCE if meta["solver"] == "coupled"
               else NEWTON_CONVERGENCE if meta["parameters"].get("algorithm") == "newton"
               else VESSEL_CONVERGENCE)
    conv = convergence_figure(case, case / run["log"], f"Convergence, {case.name}", pattern)
    s["figures"] = figs + ([conv] if conv else [])
    s["vtk"] = export_vtk(case, env, expect=("P", "p", "alpha.solid", "U.solid", "U.liquid"))
    write_summary(case, s)
    return s
