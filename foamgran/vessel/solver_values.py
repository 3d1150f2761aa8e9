"""Flat template values for the solver templates of templates/vessel (0/, constant/).

The solver templates name their inputs with flat keys (`inlet_velocity`,
`inlet1_area`, ...); this maps a VesselConfig and its vessel_mesh_context() onto
them, so the case builder can render the whole tree with
``ctx | solver_template_values(cfg, ctx) | numerics``. Patch velocities are the
imposed ones (Table 1's v A over the meshed area); the axis sources keep the
whole-vessel area and jet velocity, which the solver scales to the wedge itself.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .model import VesselConfig


def solver_template_values(cfg: VesselConfig, ctx: Mapping[str, Any]) -> dict[str, Any]:
    ports = ctx["ports"]
    inlet = ports["inlet"]
    imposed = cfg.ports.inlet.solid_pressure
    return {
        "inlet_velocity": inlet["velocity_m_s"],
        "inlet_r_s": cfg.ports.inlet.r_s,
        # The bed starts packed as the chips enter. With every solid boundary
        # velocity fixed, steady solid continuity fixes the flux but not the
        # inventory: where the walls do not carry the column, its P level is
        # the one it started from (two starts, two answers:
        # docs/notebook/2026-12-13-case3-bed-stress-continuation.md; docs/design.md
        # 3.6, decision 7). With an imposed inlet P the chips enter at the EOS
        # inverse r_s(P), so a bed started there carries that load.
        "initial_r_s": cfg.eos.r_s(imposed) if imposed is not None else cfg.ports.inlet.r_s,
        "inlet_P_mode": inlet["solid_pressure_mode"],
        # Only read in "fixed" mode; in "eos" mode the EOS value, for the record.
        "inlet_P": imposed if imposed is not None else inlet["solid_pressure_eos_Pa"],
        "inlet1_area": ports["inlet1"]["area_m2"],
        "inlet1_velocity": ports["inlet1"]["velocity_m_s"],
        "inlet2_area": ports["inlet2"]["area_m2"],
        "inlet2_velocity": ports["inlet2"]["velocity_m_s"],
        "inlet3_velocity": ports["inlet3"]["velocity_m_s"],
        "screen1_velocity": ports["screen1"]["velocity_m_s"],
        "screen2_velocity": ports["screen2"]["velocity_m_s"],
        "outlet_pressure": ports["outlet"]["pressure_Pa"],
        "outlet_y": 0.0,  # the bottom of the vessel is y = 0
        "rho_s": cfg.rho_s,
        "rho_f": cfg.rho_f,
        "mu_f": cfg.mu,
        "eos_A": cfg.eos.A,
        "eos_n": cfg.eos.exponent,
        "eos_kappa": cfg.eos.kappa,
        "eos_r_loose": cfg.eos.r_loose,
        "drag_darcy": cfg.drag.darcy,
        "drag_forchheimer": cfg.drag.forchheimer,
    }
