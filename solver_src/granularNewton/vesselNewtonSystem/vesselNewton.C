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

    // check jacobian: from the fields read, the coloured Jacobian on the
    // system's pattern against the one on the whole stencil, then one
    // Newton step with PETSc's -snes_test_jacobian
    // (newtonSolver::checkJacobian); check pattern: the first part only
    const word check(newtonDict.getOrDefault<word>("check", "none"));
    if (check != "none" && check != "jacobian" && check != "pattern")
    {
        FatalIOErrorInFunction(newtonDict)
            << "Newton.check must be none, jacobian or pattern, not "
            << check << exit(FatalIOError, 2);
    }

    newtonSolver::initialise();
    int rc = 0;
    {
        vesselNewtonSystem system(fields, newtonDict);
        if (checkSettings)
        {
            newtonSolver solver(system, newtonDict);
            solver.checkSetup();
        }
        else if (check != "none")
        {
            newtonSolver::checkJacobian
            (
                system, newtonDict, check == "jacobian"
            );
        }
        else
        {
            newtonSolver solver(system, newtonDict);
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
