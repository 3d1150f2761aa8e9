"""Where foamgran finds its own files and keeps per-user state."""

from __future__ import annotations

import os
from pathlib import Path

# The package is installed editable from the repository: templates/ and
# solver_src/ live beside the package folder.
REPO_ROOT = Path(__file__).resolve().parent.parent
TEMPLATES_DIR = REPO_ROOT / "templates"
# FOAMGRAN_SOLVER_SRC builds another copy of the C++ sources (e.g. a branch)
SOLVER_SRC_DIR = Path(os.environ.get("FOAMGRAN_SOLVER_SRC", REPO_ROOT / "solver_src"))


def cache_dir() -> Path:
    """Downloaded sources (the OpenFOAM source package)."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(os.environ.get("FOAMGRAN_CACHE", Path(base) / "foamgran"))


def data_dir() -> Path:
    """Per-user build output (never /usr)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(os.environ.get("FOAMGRAN_DATA", Path(base) / "foamgran"))
