/*---------------------------------------------------------------------------*\
    foamgran

Application
    granularSimpleFoam

Description
    Steady solver for incompressible single-phase dense granular flow
    (Djebbar, Beale & Sayed 2000, Eqs 6-10) with a runtime-selectable
    solid rheology and the frictional wall law on eta's wall patches.
    SIMPLE pressure-velocity coupling; P is the solved granular pressure.

    The stopping rule (granularConvergenceControl) judges the changes over
    an iteration, since OpenFOAM's normalised residuals say little when the
    exact answer is P_rgh = 0 (a frictionless column): the run ends, writing
    the result, when
        max|P - P_prev| / max|P| < SIMPLE.convergence.P  and
        max|U - U_prev| / U_ref   < SIMPLE.convergence.U
    hold for nConverged consecutive iterations. A NaN or a velocity above
    divergenceFactor x U_ref stops the run with exit code 3 without writing,
    so the last written time is the last good one.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "simpleControl.H"
#include "granularRheology.H"
#include "granularConvergenceControl.H"
#include "granularMomentum.H"
#include "iterationMarkers.H"
#include "granularNewton.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Steady incompressible granular flow with Mohr-Coulomb or viscous"
        " solid rheology"
    );

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "readGravitationalAcceleration.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    // system/fvSolution `algorithm Newton;`: the steady problem by Newton
    if (granularNewton::algorithm(mesh) == "Newton")
    {
        return granularNewton::solveChannel
        (
            runTime, U, P_rgh, P, eta, phi, rheology(), rho, gh
        );
    }

    granularConvergenceControl convergence
    (
        mesh, simple.dict(), Uref, {{"P", 1e-6}, {"U", 1e-6}}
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
        eta = rheology->eta();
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

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
