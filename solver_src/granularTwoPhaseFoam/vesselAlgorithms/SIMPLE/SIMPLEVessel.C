#include "SIMPLEVessel.H"
#include "fvCFD.H"
#include "upwind.H"
#include "granularFrictionWallFvPatchScalarField.H"
#include "granularConvergenceControl.H"
#include "outerAccelerator.H"
#include "outerDamping.H"
#include "iterationMarkers.H"
#include "vesselRules.H"
#include "addToRunTimeSelectionTable.H"

#include <functional>

namespace Foam
{
namespace vesselAlgorithms
{
    defineTypeNameAndDebug(SIMPLE, 0);
    addToRunTimeSelectionTable(vesselAlgorithm, SIMPLE, fields);
}
}


Foam::vesselAlgorithms::SIMPLE::SIMPLE(const vesselAlgorithmFields& fields)
:
    vesselAlgorithm(fields)
{}


int Foam::vesselAlgorithms::SIMPLE::solve()
{
    // (the snippets' solve(eqn, dict) is Foam's, not this member)
    using Foam::solve;

    const vesselAlgorithmFields& f = fields_;
    const vesselFields& v = f.vessel;

    // The names of createFields.H, createSources.H and createVelocityScale.H
    // that the include snippets use
    Time& runTime = v.runTime;
    fvMesh& mesh = f.mesh;
    simpleControl& simple = f.simple;

    volScalarField& alphaS = v.alphaS;
    volScalarField& alphaF = v.alphaF;
    volVectorField& Us = v.Us;
    volVectorField& Uf = v.Uf;
    surfaceScalarField& phiS = v.phiS;
    surfaceScalarField& phiF = v.phiF;
    volScalarField& p_rgh = v.p_rgh;
    volScalarField& p = v.p;
    volScalarField& P = v.P;
    volScalarField& Pi = v.Pi;
    volScalarField& eta = v.eta;
    volScalarField& K = v.K;

    autoPtr<granularRheology>& rheology = f.rheology;
    autoPtr<solidPressureModel>& eos = f.eos;
    autoPtr<interphaseDrag>& drag = f.drag;

    const dimensionedScalar& rhoS = v.rhoS;
    const dimensionedScalar& rhoF = v.rhoF;
    const dimensionedScalar& muF = v.muF;
    const dimensionedScalar& etaMin = v.etaMin;
    const uniformDimensionedVectorField& g = v.g;
    const volScalarField& gh = v.gh;
    const volScalarField& sF = v.sF;
    const volVectorField& UIn = v.UIn;

    const bool solidTranspose = v.transposeStress;
    const bool solidVolumeStress = v.volumeStress;
    const labelList& dischargePatches = v.dischargePatches;
    const List<Tuple2<label, scalar>>& liquidPorts = v.liquidPorts;
    const boolList& alphaFixedPatch = v.alphaFixedPatch;
    const bool inletLoad = v.inletLoad;
    const scalar Uref = v.Uref;

    const label pRefCell = f.pRefCell;
    const scalar pRefValue = f.pRefValue;
    const scalar alphaMax = f.alphaMax;
    const scalar sectorFraction = f.sectorFraction;

    const scalar maxDeltaAlpha = f.maxDeltaAlpha;
    const bool bedStressCorrection = f.bedStressCorrection;
    const label startupIterations = f.startupIterations;
    const scalar startupRelax = f.startupRelax;
    const scalar startupMaxDeltaAlpha = f.startupMaxDeltaAlpha;

    scalar& d0Stage = f.d0Stage;
    const scalar d0Factor = f.d0Factor;
    const scalar stageRelaxU = f.stageRelaxU;
    const scalar stageRelaxAlpha = f.stageRelaxAlpha;
    IOdictionary& continuationState = f.continuationState;
    label& stageIndex = f.stageIndex;
    const bool continuationResumed = f.continuationResumed;
    IOdictionary& velocityScale = f.velocityScale;

    #include "createBedStressLevel.H"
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

    return 0;
}


// ************************************************************************* //
