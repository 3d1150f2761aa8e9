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
//  the process with its own, 3 for DIVERGED).
//  checkSettings: only build the PETSc solver from the Newton dictionary
//  and take one step from the current fields, writing nothing; returns 0,
//  or ends the process with exit code 2 on bad input (a PETSc option
//  unused or rejected, e.g. an unknown solver name)
int solveVessel(const vesselFields& fields, const bool checkSettings = false);

} // End namespace granularNewton
} // End namespace Foam

#endif
