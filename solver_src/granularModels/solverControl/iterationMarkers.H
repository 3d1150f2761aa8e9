/*---------------------------------------------------------------------------*\
Description
    The end-of-run protocol shared by the foamgran solvers: the log markers
    that foamgran's runner parses (CONVERGED / NOT CONVERGED / STOPPED) and what is
    written with each. Both write the final iterate, so a capped run keeps
    its last state for inspection.
\*---------------------------------------------------------------------------*/

#ifndef granularIterationMarkers_H
#define granularIterationMarkers_H

#include "Time.H"
#include "error.H"
#include "UPstream.H"

namespace Foam
{
namespace granularIteration
{

//- The convergence criterion held: write the result and say so
inline void converged(Time& runTime)
{
    Info<< nl << "CONVERGED in " << runTime.timeName()
        << " iterations" << nl << endl;
    runTime.writeNow();
    runTime.printExecutionTime(Info);
}

//- A stop request (foamgran run's stop file through the abort function
//  object, or the stop signal) ended the run between iterations: write the
//  last iterate and say so
inline void stopped(Time& runTime)
{
    Info<< nl << "STOPPED at iteration " << runTime.timeName()
        << " on request; last iterate written" << nl << endl;
    runTime.writeNow();
}

//- The iteration cap was reached first, or a stop request ended the loop
//  early (foamgran run's stop file through controlDict's abort function
//  object, or OptimisationSwitches stopAtWriteNowSignal): write the last
//  iterate and say which
inline void notConverged(Time& runTime)
{
    // (a stop request sets endTime to the current time: compare with the cap)
    const scalar cap(runTime.controlDict().get<scalar>("endTime"));
    if (runTime.value() < cap - 0.5*runTime.deltaTValue())
    {
        stopped(runTime);
        return;
    }
    Info<< nl << "NOT CONVERGED: iteration limit "
        << runTime.timeName() << " reached" << nl << endl;
    runTime.writeNow();
}

//- Bad input in the case's dictionaries, the message already in
//  FatalIOError: write it as FatalIOError writes it and end with exit
//  code 2 (IOerror::exit ignores the code it is given: v1912 ends with
//  ::exit(1)). A solver that started PETSc finalises it first.
inline void exitBadInput()
{
    Perr<< nl << FatalIOError << nl << "FOAM exiting" << nl << endl;
    UPstream::exit(2);
}

} // End namespace granularIteration
} // End namespace Foam

#endif
