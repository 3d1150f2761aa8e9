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
//  in d0 for a regularised rheology); the exit code (0; 3 DIVERGED).
//  checkSettings: build the PETSc solver and take one step, writing
//  nothing (bad PETSc input ends the process with exit code 2)
int solveVessel(const vesselFields& fields, const bool checkSettings = false);

} // End namespace granularNewton
} // End namespace Foam

#endif
