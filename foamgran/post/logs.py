"""Convergence history from the solver log, parsed with PyFoam's log analyzers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PyFoam.LogAnalysis.BoundingLogAnalyzer import BoundingLogAnalyzer
from PyFoam.LogAnalysis.RegExpLineAnalyzer import RegExpLineAnalyzer


def convergence_history(log: Path, fields: tuple[str, ...] = ("dP", "dU")) -> dict[str, np.ndarray]:
    """Iteration series of linear-solver initial residuals and our change measures."""
    an = BoundingLogAnalyzer(doTimelines=True, doFiles=False)
    pattern = "^Convergence: " + " ".join(f"{f} = (%f%)" for f in fields)
    an.addAnalyzer("conv", RegExpLineAnalyzer("conv", pattern, titles=list(fields), doTimelines=True, doFiles=False))
    with open(log, errors="replace") as fh:
        an.analyze(fh)
    out: dict[str, np.ndarray] = {}
    lin = an.getAnalyzer("Linear").lines
    for name in lin.getValueNames():
        if not name.endswith(("_final", "_iterations")):
            out[f"residual {name}"] = np.array(lin.getValues(name), dtype=float)
    conv = an.getAnalyzer("conv").lines
    for name in conv.getValueNames():
        out[name] = np.array(conv.getValues(name), dtype=float)
    return out
