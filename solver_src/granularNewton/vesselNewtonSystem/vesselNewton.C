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
    // check residual: the residual's group norms of the fields read
    const word check
    (
        checkSettings
      ? word("settings")
      : newtonDict.getOrDefault<word>("check", "none")
    );
    if (check != "none" && check != "residual" && check != "settings")
    {
        FatalIOErrorInFunction(newtonDict)
            << "Newton.check must be none or residual, not " << check
            << exit(FatalIOError, 2);
    }

    newtonSolver::initialise();
    int rc = 0;
    {
        vesselNewtonSystem system(fields, newtonDict);
        if (check == "settings")
        {
            newtonSolver solver(system, newtonDict);
            solver.checkSetup();
        }
        else if (check == "residual")
        {
            scalarField x, F;
            system.getState(x);
            system.setState(x);
            system.residual(F);
            const label nv = system.nVar();
            scalarList norms(nv, Zero);
            forAll(F, k)
            {
                norms[k % nv] = max(norms[k % nv], mag(F[k]));
            }
            forAll(norms, i)
            {
                reduce(norms[i], maxOp<scalar>());
            }
            Info<< "Newton check residual: max|F| per unknown " << norms
                << endl;
        }
        else
        {
            newtonSolver solver(system, newtonDict);
            thresholdContinuation run(fields.runTime, system, solver, newtonDict);
            rc = run.run();
        }
    }
    newtonSolver::finalise();
    if (rc != 0)
    {
        UPstream::exit(rc);
    }
    return rc;
}


// ************************************************************************* //
