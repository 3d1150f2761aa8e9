// Face volume fractions of the momentum and pressure equations
// (interpolate(alpha.solid) in fvSchemes, linear by default): an upwind
// value would flip with the sign of the solid flux where the bed
// recirculates and lock the iteration in a two-cycle. The solid continuity
// itself stays upwind (bounded); both agree on every boundary face, so the
// per-phase balances are exact at convergence.
const surfaceScalarField alphaSf
(
    "alphaSf", fvc::interpolate(alphaS, "interpolate(alpha.solid)")
);
const surfaceScalarField alphaFf("alphaFf", 1 - alphaSf);
