"""A coupled Newton solver of the vessel's two-fluid equations.

The whole discrete system (both phases' momentum and continuity, the EOS, the
rheology, the wall law, the discharge and inlet-load rules) is one residual on a
staggered grid of the OpenFOAM mesh's cells; Newton's method with a sparse
direct solve and a pseudo-time on the volume fractions solves it. Case 2
converges; case 3's d0 = 0.1 stage converges, and `arclength` follows its
steady branch from there to the paper's d0 = 1e-5 on 18x41 and 36x82 (README,
"A coupled Newton solver"); its first stage on 72x164 does not converge.
`case_run` is `foamgran run` for a case set up with `--solver coupled`, and
`foam_fields` writes its states as the case's OpenFOAM time folders.
"""
