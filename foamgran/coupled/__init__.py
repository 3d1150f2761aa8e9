"""A coupled Newton solver of the vessel's two-fluid equations.

The whole discrete system (both phases' momentum and continuity, the EOS, the
rheology, the wall law, the discharge and inlet-load rules) is one residual on a
staggered grid of the OpenFOAM mesh's cells; Newton's method with a sparse
direct solve and a pseudo-time on the volume fractions solves it. Case 2
converges; case 3's d0 = 0.1 stage converges, and `arclength` follows its
steady branch from there to the paper's d0 = 1e-5, on grids up to 72x164 with
the default case file's fixed source zones for inlets 1 and 2 (since commit
b907cf4; README, "A coupled Newton solver").
`case_run` is `foamgran run` for a case set up with `--solver coupled`, and
`foam_fields` writes its states as the case's OpenFOAM time folders.
"""
