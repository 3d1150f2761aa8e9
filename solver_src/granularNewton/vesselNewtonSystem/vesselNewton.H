/*---------------------------------------------------------------------------*\
    foamgran

Description
    The vessel's Newton algorithm as granularTwoPhaseFoam calls it. No
    PETSc here (the application includes fvCFD.H).

        algorithm   Newton;     // system/fvSolution; default SIMPLE
        Newton { ... }          // see newtonSolver.H, thresholdContinuation.H,
                                // vesselNewtonSystem.H
\*---------------------------------------------------------------------------*/

#ifndef vesselNewton_H
#define vesselNewton_H

#include "vesselFields.H"

namespace Foam
{
namespace granularNewton
{

//- The vessel's steady two-fluid problem by Newton (with the continuation
//  in d0 for a regularised rheology); the exit code (0; a failed run ends
//  the process with its own, 3 for DIVERGED)
int solveVessel(const vesselFields& fields);

} // End namespace granularNewton
} // End namespace Foam

#endif
