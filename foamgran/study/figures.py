"""Study-level figures named after the paper's (fig02 ... fig10)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..post.janssen import G, janssen_pressure  # noqa: E402
from ..post.plotting import finish_depth as _finish_depth  # noqa: E402
from ..post.plotting import save as _save  # noqa: E402


def fig03_profiles(out: Path, runs: dict[str, dict]) -> str | None:
    sel = {k: s for k, s in runs.items() if k in ("channel_D2_phi0", "channel_D2_phi20")}
    if not sel:
        return None
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for s in sel.values():
        cs = s["cross_section"]
        ax.plot(cs["x_m"], np.array(cs["v_m_s"]) * 1e3, "o-", ms=3,
                label=f"$\\phi$ = {s['parameters']['phi']:g}°")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("v (mm/s, downward)")
    ax.set_ylim(0, 1.2)
    ax.set_title("Fig. 3: fully developed velocity, D = 2 m, mid-height", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, out / "fig03_velocity_profiles.png")


def _p_depth(ax, s: dict, label: str, janssen: bool = True) -> None:
    cl = s["centerline"]
    p = s["parameters"]
    (line,) = ax.plot(np.array(cl["P_Pa"]) / 1e3, cl["depth_m"], lw=2, label=label)
    if janssen and p["phi_wall"] > 0:
        zz = np.linspace(0, p["height"], 100)
        ax.plot(janssen_pressure(zz, p["width"], p["phi_wall"], p["rho"]) / 1e3, zz, ":", color=line.get_color(), lw=1)


def fig04_width(out: Path, runs: dict[str, dict]) -> str | None:
    keys = [k for k in ("channel_D1_phi30", "channel_D2_phi30", "channel_D3_phi30") if k in runs]
    if not keys:
        return None
    fig, ax = plt.subplots(figsize=(5, 4.5))
    for k in keys:
        _p_depth(ax, runs[k], f"D = {runs[k]['parameters']['width']:g} m")
    return _finish_depth(fig, ax, "P (kPa)",
                         "Fig. 4: effect of width, $\\phi = \\phi_w$ = 30° (dotted: Janssen, K = 1)",
                         out / "fig04_pressure_width.png")


def fig05_phi(out: Path, runs: dict[str, dict]) -> str | None:
    keys = [k for k in runs if k.startswith("channel_D2_phi")]
    if not keys:
        return None
    keys.sort(key=lambda k: runs[k]["parameters"]["phi"])
    fig, ax = plt.subplots(figsize=(5, 4.5))
    for k in keys:
        _p_depth(ax, runs[k], f"$\\phi$ = {runs[k]['parameters']['phi']:g}°")
    zz = np.linspace(0, 12, 50)
    ax.plot(1132.4 * G * zz / 1e3, zz, "k--", lw=0.8, label="hydrostatic")
    return _finish_depth(fig, ax, "P (kPa)", "Fig. 5: effect of $\\phi$, D = 2 m (dotted: Janssen, K = 1)",
                         out / "fig05_pressure_phi.png")


def _mid(ax, s: dict, key: str, label: str) -> None:
    a = s["axial"]
    ax.plot(np.array(a[key]) / 1e3, a["depth_m"], lw=2, label=label)


def fig08_cases(out: Path, runs: dict[str, dict]) -> str | None:
    keys = [k for k in ("vessel_case2", "vessel_case3") if k in runs]
    if not keys:
        return None
    fig, ax = plt.subplots(figsize=(5, 4.5))
    for k in keys:
        _mid(ax, runs[k], "P_Pa", f"{runs[k]['parameters']['preset']} ({runs[k]['parameters']['rheology']})")
    return _finish_depth(fig, ax, "P (kPa)", "Fig. 8: solid pressure at mid-radius, viscous vs Mohr-Coulomb",
                         out / "fig08_pressure_cases.png")


def fig09_phi(out: Path, runs: dict[str, dict]) -> str | None:
    keys = [k for k in runs if k.startswith("vessel_case3_phi")] + (["vessel_case3"] if "vessel_case3" in runs else [])
    if not keys:
        return None
    keys.sort(key=lambda k: runs[k]["parameters"]["phi"])
    fig, ax = plt.subplots(figsize=(5, 4.5))
    for k in keys:
        _mid(ax, runs[k], "P_Pa", f"$\\phi$ = {runs[k]['parameters']['phi']:g}°")
    return _finish_depth(fig, ax, "P (kPa)", "Fig. 9: effect of $\\phi$ on P at mid-radius (Mohr-Coulomb)",
                         out / "fig09_pressure_phi.png")


def fig10_grid(out: Path, runs: dict[str, dict], grid_cases: list[tuple[str, tuple[int, int]]]) -> str | None:
    keys = [(k, g) for k, g in grid_cases if k in runs]
    if not keys:
        return None
    fig, ax = plt.subplots(figsize=(5, 4.5))
    for k, (nr, nz) in keys:
        _mid(ax, runs[k], "p_Pa", f"{nr}x{nz}")
    return _finish_depth(fig, ax, "pore pressure p (kPa)", "Fig. 10: effect of grid size on p at mid-radius (case 2)",
                         out / "fig10_grid.png")


def fig_wall_load(out: Path, runs: dict[str, dict]) -> str | None:
    """Operator: solid pressure on the shell (outermost cells) along the height."""
    keys = sorted(k for k, s in runs.items() if s.get("kind") == "vessel" and s.get("wall") and "_grid" not in k)
    if not keys:
        return None
    fig, ax = plt.subplots(figsize=(5, 4.5))
    for k in keys:
        w = runs[k]["wall"]
        ax.plot(np.array(w["P_Pa"]) / 1e3, w["depth_m"], lw=1.5, label=k.replace("vessel_", ""))
    return _finish_depth(fig, ax, "P on the wall (kPa)", "Load on the shell: solid pressure in the wall cells",
                         out / "operator_wall_load.png")


def fig_hang_up(out: Path, runs: dict[str, dict]) -> str | None:
    """Operator: volume fraction of slow-moving chips per vessel case."""
    keys = sorted(k for k, s in runs.items() if s.get("kind") == "vessel" and s.get("operator") and "_grid" not in k)
    if not keys:
        return None
    vals = [100 * runs[k]["operator"]["hang_up"]["volume_fraction"] for k in keys]
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.barh([k.replace("vessel_", "") for k in keys], vals)
    ax.set_xlabel("vessel volume where |u_s| < 10 % of the inflow speed (%)")
    ax.set_title("Hang-up risk", fontsize=9)
    ax.grid(alpha=0.3, axis="x")
    return _save(fig, out / "operator_hang_up.png")
