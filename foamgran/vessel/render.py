"""Rendering of the vessel mesh dictionaries (blockMeshDict, topoSetDict).

Returns text; writing is left to the caller (the case builder writes into a
temporary folder and renames it into place).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import jinja2

from ..paths import TEMPLATES_DIR

VESSEL_TEMPLATES = TEMPLATES_DIR / "vessel"
MESH_DICTS = ("system/blockMeshDict", "system/topoSetDict")


def render_mesh_dicts(context: Mapping[str, Any], template_dir: Path = VESSEL_TEMPLATES) -> dict[str, str]:
    """{relative path: text} of the two mesh dictionaries for a vessel_mesh_context()."""
    # Same environment as casefiles.render_tree, so both render identically.
    env = jinja2.Environment(undefined=jinja2.StrictUndefined, keep_trailing_newline=True)
    return {rel: env.from_string((template_dir / rel).read_text()).render(**context) for rel in MESH_DICTS}
