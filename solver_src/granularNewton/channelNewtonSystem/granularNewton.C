#include "granularNewton.H"
#include "channelNewtonSystem.H"
#include "thresholdContinuation.H"

Foam::word Foam::granularNewton::algorithm(const fvMesh& mesh)
{
    const dictionary& dict = mesh.solutionDict();
    const word name(dict.getOrDefault<word>("algorithm", "SIMPLE"));
    if (name != "SIMPLE" && name != "Newton")
    {
        FatalIOErrorInFunction(dict)
            << "algorithm " << name << " is unknown; give SIMPLE or Newton"
            << " in system/fvSolution" << exit(FatalIOError, 2);
    }
    return name;
}


int Foam::granularNewton::solveChannel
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
)
{
    const dictionary newtonDict
    (
        U.mesh().solutionDict().subOrEmptyDict("Newton")
    );

    newtonSolver::initialise();
    int rc = 0;
    {
        channelNewtonSystem system
        (
            U, P_rgh, P, eta, phi, rheology, rho, gh, newtonDict
        );
        newtonSolver solver(system, newtonDict);
        thresholdContinuation run(runTime, system, solver, newtonDict);
        rc = run.run();
    }
    newtonSolver::finalise();
    return rc;
}


// ************************************************************************* //
