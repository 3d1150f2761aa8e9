"""Convergence history from the solver log, parsed with PyFoam's log analyzers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PyFoam.LogAnalysis.BoundingLogAnalyzer import BoundingLogAnalyzer
from PyFoam.LogAnalysis.RegExpLineAnalyzer import RegExpLineAnalyzer

# The `Convergence:` line of each solver; %f% is PyFoam's float pattern
CHANNEL_CONVERGENCE = (r"^Convergence: dP = (%f%) dU = (%f%)", ("dP", "dU"))
VESSEL_CONVERGENCE = (
    r"^Convergence: dP = (%f%) dp = (%f%) dalpha = (%f%) dUs = (%f%) dUf = (%f%)"
    r" imbalance solid = (%f%) liquid = (%f%)",
    ("dP", "dp", "dalpha", "dUs", "dUf", "imbalance solid", "imbalance liquid"),
)

# foamgran's coupled solver (foamgran.coupled.case_run): the rms of the scaled
# residual after every Newton iteration
COUPLED_CONVERGENCE = (r"^Convergence: residual = (%f%)", ("residual",))

# granularSimpleFoam with `algorithm Newton` (solver_src/granularNewton): per
# Newton step the 2-norm of the scaled residual, its max norm per equation
# and the step's linear iterations
NEWTON_CONVERGENCE = (
    r"^Convergence: residual = (%f%) momentum = (%f%) continuity = (%f%) linear = (%f%)",
    ("residual", "momentum", "continuity", "linear iterations"),
)


def convergence_history(log: Path, line: tuple[str, tuple[str, ...]] = CHANNEL_CONVERGENCE) -> dict[str, np.ndarray]:
    """Iteration series of linear-solver initial residuals and our change measures."""
    pattern, titles = line
    an = BoundingLogAnalyzer(doTimelines=True, doFiles=False)
    an.addAnalyzer("conv", RegExpLineAnalyzer("conv", pattern, titles=list(titles), doTimelines=True, doFiles=False))
    with open(log, errors="replace") as fh:
        an.analyze(fh)
    out: dict[str, np.ndarray] = {}
    lin = an.getAnalyzer("Linear").lines
    for name in lin.getValueNames():
        if not name.endswith(("_final", "_iterations")):
            out[f"residual {name}"] = np.array(lin.getValues(name), dtype=float)
    conv = an.getAnalyzer("conv").lines
    for name in conv.getValueNames():
        out[name] = np.abs(np.array(conv.getValues(name), dtype=float))
    return out
