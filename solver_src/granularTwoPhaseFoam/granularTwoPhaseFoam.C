/*---------------------------------------------------------------------------*\
    foamgran

Application
    granularTwoPhaseFoam

Description
    Steady two-fluid solver for a compressible granular bed (solid, s)
    saturated with liquid (f), Djebbar, Beale & Sayed 2000, Eqs 11-17, on
    axisymmetric wedge (or planar) meshes. One "time" step is one outer
    iteration of a segregated (IPSA-like) scheme:
      1. drag k' from the closure,
      2. momentum matrices of both phases (optional predictor),
      3. shared pore pressure p_rgh from the summed volumetric continuity,
         the drag coupling eliminated cell by cell (partial elimination),
      4. solid fraction from solid continuity: r_s transport with implicit
         phase pressure, or a correction of the bed stress r_s P
         (SIMPLE.bedStressCorrection), bounded in [0, alphaMax],
      5. P from the EOS, eta from the rheology (frictional walls via eta's
         boundary conditions).
    The stopping rule, the accelerator and the damping of the outer
    iteration are classes of granularModels/solverControl. The dictionaries
    and log markers are described in templates/vessel/README.md.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "simpleControl.H"
#include "upwind.H"
#include "wedgePolyPatch.H"
#include "cellSet.H"
#include "unitConversion.H"
#include "granularRheology.H"
#include "solidPressureModel.H"
#include "interphaseDrag.H"
#include "granularFrictionWallFvPatchScalarField.H"
#include "granularConvergenceControl.H"
#include "outerAccelerator.H"
#include "outerDamping.H"
#include "iterationMarkers.H"
#include "vesselRules.H"
#include "vesselNewton.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Steady two-fluid liquid/granular-bed flow (wood chips in liquor)"
        " with equation of state, Darcy-Forchheimer drag and viscous or"
        " Mohr-Coulomb solid rheology"
    );

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "readGravitationalAcceleration.H"
    #include "createFields.H"
    #include "createSources.H"
    #include "createBedStressLevel.H"
    #include "createVelocityScale.H"

    // algorithm Newton (system/fvSolution): the steady problem by Newton
    // on PETSc (granularNewton's vesselNewtonSystem) instead of the loop
    const word algorithm
    (
        mesh.solutionDict().getOrDefault<word>("algorithm", "SIMPLE")
    );
    if (algorithm == "Newton")
    {
        const vesselFields fields
        {
            runTime, alphaS, alphaF, Us, Uf, phiS, phiF, p_rgh, p, P, Pi,
            eta, K, rheology(), eos(), drag(), rhoS, rhoF, muF, etaMin, g, gh,
            sF, UIn, solidTranspose, solidVolumeStress, dischargePatches,
            liquidPorts, alphaFixedPatch, inletLoad, Uref
        };
        const int rc = granularNewton::solveVessel(fields);
        // (a failed run has ended the process with its exit code)
        #include "faceFractions.H"
        #include "massBalance.H"
        #include "balanceReport.H"
        Info<< "End\n" << endl;
        return rc;
    }
    else if (algorithm != "SIMPLE")
    {
        FatalIOErrorInFunction(mesh.solutionDict())
            << "algorithm " << algorithm << " is unknown; give SIMPLE or"
            << " Newton" << exit(FatalIOError, 2);
    }
    #include "createOuterControls.H"
    #include "startContinuation.H"

    Info<< "\nStarting iteration loop\n" << endl;

    while (simple.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        convergence.storePrevIter();
        #include "iterationStage.H"

        K.storePrevIter();
        K = drag->K(alphaS, Uf, Us);
        K.relax();

        #include "faceFractions.H"
        #include "liquidPorts.H"
        #include "solidDischarge.H"
        #include "UEqns.H"
        #include "pEqn.H"
        if (bedStressCorrection)
        {
            #include "bedStressEqn.H"
        }
        else
        {
            #include "alphaEqn.H"
        }

        eta.storePrevIter();
        #include "solidViscosity.H"
        eta.relax();

        if (convergence.diverged(p, alphaS))
        {
            return 3;
        }

        #include "massBalance.H"
        #include "convergenceCheck.H"
        #include "continuationStage.H"

        if (convergence.converged() || !runTime.run())
        {
            #include "balanceReport.H"
        }

        if (convergence.converged())
        {
            granularIteration::converged(runTime);
            break;
        }

        #include "accelerate.H"

        // (a regular write of a kept stage's iteration would put its folder
        // on the purge list)
        if (!(stageKept && runTime.writeTime()))
        {
            runTime.write();
        }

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
