"""foamgran: dense granular flow (wood chips, alone or in liquor) on OpenFOAM."""

__version__ = "0.1.0"
