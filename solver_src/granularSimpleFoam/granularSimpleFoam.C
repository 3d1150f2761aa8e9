/*---------------------------------------------------------------------------*\
    foamgran

Application
    granularSimpleFoam

Description
    Steady solver for incompressible single-phase dense granular flow
    (Djebbar, Beale & Sayed 2000, Eqs 6-10) with a runtime-selectable
    solid rheology and the frictional wall law on eta's wall patches.
    SIMPLE pressure-velocity coupling; P is the solved granular pressure.

    Convergence is judged on scale-aware per-iteration changes (OpenFOAM's
    normalised residuals are meaningless when the exact answer is P_rgh = 0,
    as for a frictionless column): the run ends, writing the result, when
        max|P - P_prev| / max|P| < SIMPLE.convergence.P  and
        max|U - U_prev| / U_ref   < SIMPLE.convergence.U
    hold for nConverged consecutive iterations. A NaN or a velocity above
    divergenceFactor x U_ref stops the run with exit code 3 without writing,
    so the last written time is the last good one.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "simpleControl.H"
#include "granularRheology.H"
#include "iterationMarkers.H"
#include "granularNewton.H"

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

    // Largest imposed boundary speed sets the divergence bound
    scalar Uref = SMALL;
    forAll(U.boundaryField(), patchi)
    {
        Uref = max(Uref, gMax(mag(U.boundaryField()[patchi])()));
    }

    const dictionary convDict(simple.dict().subOrEmptyDict("convergence"));
    const scalar tolP(convDict.getOrDefault<scalar>("P", 1e-6));
    const scalar tolU(convDict.getOrDefault<scalar>("U", 1e-6));
    const label nConverged(convDict.getOrDefault<label>("nConverged", 10));
    label nInside = 0;

    Info<< "\nStarting iteration loop\n" << endl;

    while (simple.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        const volScalarField Pprev("Pprev", P);
        const volVectorField Uprev("Uprev", U);

        #include "UEqn.H"
        #include "PEqn.H"

        eta.storePrevIter();
        eta = rheology->eta();
        eta.correctBoundaryConditions();
        eta.relax();

        const scalar Umax = gMax(mag(U)());
        if (!std::isfinite(Umax) || Umax > divergenceFactor*Uref)
        {
            Info<< nl << "DIVERGED: max|U| = " << Umax
                << " m/s exceeds " << divergenceFactor << " x the boundary"
                << " speed " << Uref << " m/s at iteration "
                << runTime.timeName() << "; last written time kept" << endl;
            return 3;
        }

        const scalar dP =
            gMax(mag(P - Pprev)().primitiveField())
           /max(gMax(mag(P)().primitiveField()), VSMALL);
        const scalar dU =
            gMax(mag(U - Uprev)().primitiveField())/Uref;

        Info<< "Convergence: dP = " << dP << " dU = " << dU
            << " (tolerances " << tolP << " " << tolU << ")" << endl;

        nInside = (dP < tolP && dU < tolU) ? nInside + 1 : 0;

        if (nInside >= nConverged)
        {
            granularIteration::converged(runTime);
            break;
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    if (nInside < nConverged)
    {
        granularIteration::notConverged(runTime);
    }

    Info<< "End\n" << endl;

    return 0;
}
