/*---------------------------------------------------------------------------*\
    foamgran

Description
    What a solver application needs to offer the Newton algorithm: the
    algorithm's name from system/fvSolution, and the channel's Newton run.
    No PETSc here (the application includes fvCFD.H).

        algorithm   Newton;     // SIMPLE (default) | Newton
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

//- "SIMPLE" or "Newton" from system/fvSolution's `algorithm` entry
//  (default SIMPLE); any other word is a fatal error, exit code 2
word algorithm(const fvMesh& mesh);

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
