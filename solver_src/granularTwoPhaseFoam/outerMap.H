// One outer iteration, the map x -> G(x) of the state (U and phi of both
// phases, p_rgh, r_s, eta, K) whose fixed point is the steady solution:
// drag, momentum, pore pressure, solid continuity, viscosity. Included in
// the iteration loop (granularTwoPhaseFoam.C) and, for the Newton-Krylov
// step, in a scope of its own (newtonKrylov.H).
// Drag coefficient
K.storePrevIter();
K = drag->K(alphaS, Uf, Us);
K.relax();

// Face volume fractions of the momentum and pressure equations
// (interpolate(alpha.solid) in fvSchemes, linear by default): an
// upwind value would flip with the sign of the solid flux where the
// bed recirculates and lock the iteration in a two-cycle. The solid
// continuity itself stays upwind (bounded); both agree on every
// boundary face, so the per-phase balances are exact at convergence.
const surfaceScalarField alphaSf
(
    "alphaSf", fvc::interpolate(alphaS, "interpolate(alpha.solid)")
);
const surfaceScalarField alphaFf("alphaFf", 1 - alphaSf);

#include "liquidPorts.H"
#include "solidDischarge.H"
#include "UEqns.H"
#include "pEqn.H"
if (bedStressCorrection)
{
    #include "bedStressEqn.H"
}
else
{
    #include "alphaEqn.H"
}

eta.storePrevIter();
#include "solidViscosity.H"
eta.relax();
