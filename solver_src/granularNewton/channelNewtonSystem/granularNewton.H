/*---------------------------------------------------------------------------*\
    foamgran

Description
    What a solver application needs to offer the Newton algorithm: the
    channel's Newton run and the check of its settings. No PETSc here (the
    application includes fvCFD.H).

        algorithm   Newton;     // granularSimpleFoam's channelAlgorithm
        Newton { ... }          // see newtonSolver.H, thresholdContinuation.H,
                                // channelNewtonSystem.H
\*---------------------------------------------------------------------------*/

#ifndef granularNewton_H
#define granularNewton_H

#include "volFields.H"
#include "surfaceFields.H"
#include "granularRheology.H"

namespace Foam
{
namespace granularNewton
{

//- Check the channel's Newton settings without solving: build the PETSc
//  solver from the Newton dictionary, the Jacobian of the current fields
//  and its factorisation; returns 0, or ends the process with exit code 2
//  on bad input (an unknown PETSc option or solver name)
int checkChannel
(
    Time& runTime,
    volVectorField& U,
    volScalarField& P_rgh,
    volScalarField& P,
    volScalarField& eta,
    surfaceScalarField& phi,
    granularRheology& rheology,
    const dimensionedScalar& rho,
    const volScalarField& gh
);

//- The channel's steady problem by Newton (with the continuation in d0
//  for a regularised rheology); returns the exit code (0; 3 DIVERGED)
int solveChannel
(
    Time& runTime,
    volVectorField& U,
    volScalarField& P_rgh,
    volScalarField& P,
    volScalarField& eta,
    surfaceScalarField& phi,
    granularRheology& rheology,
    const dimensionedScalar& rho,
    const volScalarField& gh
);

} // End namespace granularNewton
} // End namespace Foam

#endif
