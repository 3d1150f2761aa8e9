"""A coupled Newton solver of the vessel's two-fluid equations (prototype).

The whole discrete system (both phases' momentum and continuity, the EOS, the
rheology, the wall law, the discharge and inlet-load rules) is one residual on a
staggered grid of the OpenFOAM mesh's cells; Newton's method with a sparse
direct solve and a pseudo-time on the volume fractions solves it. Case 2
converges; case 3 does not yet (README, "A coupled Newton prototype").
`arclength` follows case 3's steady branch past where the d0 continuation stops.
"""
