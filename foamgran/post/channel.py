"""`foamgran post` for a channel case: summary.json (the contract) and figures."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .foamdata import CellData, column_average, read_latest  # noqa: E402
from .janssen import G, janssen_pressure, janssen_saturation  # noqa: E402
from .logs import CHANNEL_CONVERGENCE, NEWTON_CONVERGENCE, convergence_history  # noqa: E402
from .plotting import finish_depth  # noqa: E402
from .summary import status_label, summary_header, write_summary  # noqa: E402


def channel_summary(case: Path, meta: dict, run: dict, data: CellData) -> dict:
    p = meta["parameters"]
    W, H = p["width"], p["height"]
    c = data.centres
    P = data.fields["P"]
    v = -data.fields["U"][:, 1]  # positive downward
    y, Pc = column_average(c, P, W / 2, axis=0)
    _, vc = column_average(c, v, W / 2, axis=0)
    order = np.argsort(H - y)
    depth = (H - y)[order]
    x, vx = column_average(c, v, H / 2, axis=1)
    bulk = None
    if "bottom" in data.patches:
        a = data.patch_areas["bottom"]
        bulk = float(np.sum(-data.patches["bottom"]["U"][:, 1] * a) / np.sum(a))
    # Plug measure: spread of the velocity over the core (middle half of the width)
    core = np.abs(x - W / 2) <= W / 4
    sat = janssen_saturation(W, p["phi_wall"], p["rho"])
    return summary_header(meta, run, data.time) | {
        "algorithm": p.get("algorithm", "simple"),
        "centerline": {
            "depth_m": depth.tolist(),
            "P_Pa": Pc[order].tolist(),
            "v_m_s": vc[order].tolist(),
        },
        "cross_section": {"depth_m": H / 2, "x_m": x.tolist(), "v_m_s": vx.tolist()},
        "derived": {
            "outflow_bulk_velocity_m_s": bulk,
            "P_max_centerline_Pa": float(np.max(Pc)),
            "profile_min_over_max": float(np.min(vx) / np.max(vx)),
            "core_min_over_max": float(np.min(vx[core]) / np.max(vx[core])),
            "janssen_saturation_Pa": None if not np.isfinite(sat) else sat,
            "hydrostatic_bottom_Pa": p["rho"] * G * H,
        },
    }


def channel_figures(case: Path, s: dict, data: CellData) -> list[str]:
    out = case / "post"
    p = s["parameters"]
    W, H = p["width"], p["height"]
    label = f"D = {W:g} m, H = {H:g} m, $\\phi$ = {p['phi']:g}°, $\\phi_w$ = {p['phi_wall']:g}°"
    if not s.get("converged"):
        label += f"\n{status_label(s['status'], s['iterations'], s['time'])}"
    files = []

    # Fig. 2: velocity vectors
    c, U = data.centres, data.fields["U"]
    nx, ny = p["nx"], p["ny"]
    step_x, step_y = max(1, nx // 12), max(1, ny // 36)
    ix = np.round(c[:, 0] / (W / nx) - 0.5).astype(int)
    iy = np.round(c[:, 1] / (H / ny) - 0.5).astype(int)
    sel = (ix % step_x == step_x // 2) & (iy % step_y == step_y // 2)
    fig, ax = plt.subplots(figsize=(3.2, 8))
    ax.quiver(c[sel, 0], H - c[sel, 1], U[sel, 0] * 1e3, -U[sel, 1] * 1e3, scale_units="xy",
              angles="xy", scale=1.0 / (0.9 * H * step_y / ny), width=0.006)
    ax.set_xlim(0, W)
    ax.set_ylim(H, 0)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("depth (m)")
    ax.set_title(f"Velocity vectors\n{label}", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig02_velocity_vectors.png", dpi=120)
    plt.close(fig)
    files.append("fig02_velocity_vectors.png")

    # Fig. 3: fully developed profile at mid-height
    cs = s["cross_section"]
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(cs["x_m"], np.array(cs["v_m_s"]) * 1e3, "o-", ms=3)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("v (mm/s, downward)")
    ax.set_ylim(0, 1.15 * max(cs["v_m_s"]) * 1e3)
    ax.set_title(f"Velocity across the channel at depth {cs['depth_m']:g} m\n{label}", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "fig03_velocity_profile.png", dpi=120)
    plt.close(fig)
    files.append("fig03_velocity_profile.png")

    # Figs. 4/5: P on the centreline with hydrostatic and Janssen lines
    cl = s["centerline"]
    z = np.array(cl["depth_m"])
    zz = np.linspace(0, H, 200)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(np.array(cl["P_Pa"]) / 1e3, z, "-", lw=2, label="foamgran (centreline)")
    ax.plot(p["rho"] * G * zz / 1e3, zz, "k--", lw=1, label=r"hydrostatic $\rho g z$")
    ax.plot(janssen_pressure(zz, W, p["phi_wall"], p["rho"]) / 1e3, zz, "r:", lw=1.5,
            label=r"Janssen, K = 1, $\mu_w = \sin\phi_w$")
    files.append(finish_depth(fig, ax, "P (kPa)", f"Solid pressure on the centreline\n{label}",
                              out / "fig04_pressure_depth.png", height=H, dpi=120))
    return files


def convergence_figure(case: Path, log: Path, title: str, line=CHANNEL_CONVERGENCE) -> str | None:
    if not log.is_file():
        return None
    h = convergence_history(log, line)
    fig, ax = plt.subplots(figsize=(5.5, 3.5))
    plotted = False
    for name, vals in h.items():
        if len(vals):
            ax.semilogy(np.arange(1, len(vals) + 1), np.maximum(vals, 1e-16), lw=1, label=name)
            plotted = True
    ax.set_xlabel("iteration")
    ax.set_ylabel("residual / relative change")
    ax.set_title(title, fontsize=8)
    if plotted:
        ax.legend(fontsize=7)
    else:  # e.g. a hydrostatic channel, converged at its start
        ax.text(0.5, 0.5, "no residual history in the log", transform=ax.transAxes, ha="center", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(case / "post" / "convergence.png", dpi=120)
    plt.close(fig)
    return "convergence.png"


def post_channel(case: Path, meta: dict, run: dict, env: dict[str, str]) -> dict:
    from .vtk import export_vtk

    data = read_latest(case)
    (case / "post").mkdir(exist_ok=True)
    s = channel_summary(case, meta, run, data)
    figs = channel_figures(case, s, data)
    newton = meta["parameters"].get("algorithm") == "newton"
    conv = convergence_figure(case, case / run["log"], f"Convergence, {case.name}",
                              NEWTON_CONVERGENCE if newton else CHANNEL_CONVERGENCE)
    s["figures"] = figs + ([conv] if conv else [])
    s["vtk"] = export_vtk(case, env, expect=("P", "U", "eta"))
    write_summary(case, s)
    return s
