"""Shared figure finishing for profiles plotted against depth (depth down on y)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path: Path, dpi: int = 110) -> str:
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path.name


def finish_depth(fig, ax, xlabel: str, title: str, path: Path, height: float = 12.0, dpi: int = 110) -> str:
    """Depth downward on y, labelled axes, legend, light grid; saves and closes."""
    ax.set_ylim(height, 0)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("depth (m)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return save(fig, path, dpi)
