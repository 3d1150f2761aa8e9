"""Studies: the paper's full set of cases, generic sweeps, grid convergence, the report."""
