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

//- The channel's steady problem by Newton (with the continuation in d0
//  for a regularised rheology); returns the exit code (0; 3 DIVERGED).
//  checkSettings: only build the PETSc solver from the Newton dictionary
//  and take one step from the current fields, writing nothing; returns 0,
//  or ends the process with exit code 2 on bad input (a PETSc option
//  unused or rejected, e.g. an unknown solver name)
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
    const volScalarField& gh,
    const bool checkSettings = false
);

} // End namespace granularNewton
} // End namespace Foam

#endif
