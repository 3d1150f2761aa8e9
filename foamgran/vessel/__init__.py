"""The digester vessel: case file (TOML) -> axisymmetric wedge mesh and port data."""

from .config import VesselConfig, load_vessel_config
from .mesh import vessel_mesh_context

__all__ = ["VesselConfig", "load_vessel_config", "vessel_mesh_context"]
