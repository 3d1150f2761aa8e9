#include "vesselNewton.H"
#include "vesselNewtonSystem.H"
#include "thresholdContinuation.H"

int Foam::granularNewton::solveVessel
(
    const vesselFields& fields,
    const bool checkSettings
)
{
    const dictionary newtonDict
    (
        fields.Us.mesh().solutionDict().subOrEmptyDict("Newton")
    );

    newtonSolver::initialise();
    int rc = 0;
    {
        vesselNewtonSystem system(fields, newtonDict);
        newtonSolver solver(system, newtonDict);
        if (checkSettings)
        {
            solver.checkSetup();
        }
        else
        {
            thresholdContinuation run
            (
                fields.runTime, system, solver, newtonDict
            );
            rc = run.run();
        }
    }
    newtonSolver::finalise();
    if (rc != 0)
    {
        // argList's destructor ends with UPstream::exit(0), which would
        // replace the code returned from main once MPI has been finalised
        // (by PETSc in a serial run)
        UPstream::exit(rc);
    }
    return rc;
}


// ************************************************************************* //
