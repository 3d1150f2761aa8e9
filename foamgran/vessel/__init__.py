"""The digester vessel: case file (TOML) -> axisymmetric wedge mesh and port data."""

from .config import load_vessel_config, parse_vessel_config, with_inlet_solid_pressure
from .mesh import minimum_grid, vessel_mesh_context
from .model import VesselConfig
from .render import render_mesh_dicts
from .solver_values import solver_template_values

__all__ = [
    "VesselConfig",
    "load_vessel_config",
    "minimum_grid",
    "parse_vessel_config",
    "render_mesh_dicts",
    "solver_template_values",
    "vessel_mesh_context",
    "with_inlet_solid_pressure",
]
