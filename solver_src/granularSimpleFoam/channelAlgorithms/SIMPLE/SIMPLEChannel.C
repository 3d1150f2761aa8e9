#include "SIMPLEChannel.H"
#include "fvCFD.H"
#include "granularConvergenceControl.H"
#include "granularMomentum.H"
#include "iterationMarkers.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace channelAlgorithms
{
    defineTypeNameAndDebug(SIMPLE, 0);
    addToRunTimeSelectionTable(channelAlgorithm, SIMPLE, fields);
}
}


Foam::channelAlgorithms::SIMPLE::SIMPLE(const channelFields& fields)
:
    channelAlgorithm(fields)
{}


int Foam::channelAlgorithms::SIMPLE::solve()
{
    // The names UEqn.H and PEqn.H use
    Time& runTime = fields_.runTime;
    fvMesh& mesh = fields_.mesh;
    simpleControl& simple = fields_.simple;
    volVectorField& U = fields_.U;
    volScalarField& P_rgh = fields_.P_rgh;
    volScalarField& P = fields_.P;
    volScalarField& eta = fields_.eta;
    surfaceScalarField& phi = fields_.phi;
    const dimensionedScalar& rho = fields_.rho;
    const volScalarField& gh = fields_.gh;
    const label PRefCell = fields_.PRefCell;
    const scalar PRefValue = fields_.PRefValue;

    #include "initContinuityErrs.H"

    granularConvergenceControl convergence
    (
        mesh, simple.dict(), fields_.Uref, {{"P", 1e-6}, {"U", 1e-6}}
    );
    convergence.watch(P);
    convergence.watch(U);

    Info<< "\nStarting iteration loop\n" << endl;

    while (simple.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        convergence.storePrevIter();

        #include "UEqn.H"
        #include "PEqn.H"

        eta.storePrevIter();
        eta = fields_.rheology.eta();
        eta.correctBoundaryConditions();
        eta.relax();

        if (convergence.diverged())
        {
            return 3;
        }

        convergence.check("dP", convergence.relativeChange(P), "P");
        convergence.check("dU", convergence.velocityChange(U), "U");
        convergence.update();

        if (convergence.converged())
        {
            granularIteration::converged(runTime);
            break;
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    if (!convergence.converged())
    {
        granularIteration::notConverged(runTime);
    }

    return 0;
}


// ************************************************************************* //
