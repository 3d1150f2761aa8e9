/*---------------------------------------------------------------------------*\
    foamgran

Application
    granularTwoPhaseFoam

Description
    Steady two-fluid solver for a compressible granular bed (solid, s)
    saturated with liquid (f), Djebbar, Beale & Sayed 2000, Eqs 11-17, on
    axisymmetric wedge (or planar) meshes, with the equation of state, the
    interphase drag and the solid rheology of granularModels (frictional
    walls via eta's boundary conditions).

    The steady algorithm is selected at run time (vesselAlgorithm, in
    vesselAlgorithms/):
        algorithm   SIMPLE;     // SIMPLE (default) | Newton
    in system/fvSolution. SIMPLE is the segregated (IPSA-like) outer
    iteration, one "time" step per iteration, whose stopping rule,
    accelerator and damping are classes of granularModels/solverControl;
    Newton solves the steady problem on PETSc (granularNewton's
    vesselNewtonSystem). An unknown algorithm is bad input: exit code 2.
    With -checkSettings the solver reads the case and checks the
    algorithm's settings (for Newton: its PETSc options and solver names,
    through a Jacobian and a factorisation of the initial fields) without
    solving or writing; exit code 2 on bad input.
    The dictionaries and log markers are described in
    templates/vessel/README.md.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "simpleControl.H"
#include "cellSet.H"
#include "unitConversion.H"
#include "granularRheology.H"
#include "solidPressureModel.H"
#include "interphaseDrag.H"
#include "vesselRules.H"
#include "vesselAlgorithm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Steady two-fluid liquid/granular-bed flow (wood chips in liquor)"
        " with equation of state, Darcy-Forchheimer drag and viscous or"
        " Mohr-Coulomb solid rheology"
    );
    #include "addCheckSettingsOption.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "readGravitationalAcceleration.H"
    #include "createFields.H"
    #include "createSources.H"
    #include "createVelocityScale.H"

    const vesselAlgorithmFields fields
    {
        {
            runTime, alphaS, alphaF, Us, Uf, phiS, phiF, p_rgh, p, P, Pi,
            eta, K, rheology(), eos(), drag(), rhoS, rhoF, muF, etaMin, g, gh,
            sF, UIn, solidTranspose, solidVolumeStress, dischargePatches,
            liquidPorts, alphaFixedPatch, inletLoad, Uref
        },
        mesh, simple, rheology, eos, drag, pRefCell, pRefValue, alphaMax,
        sectorFraction, maxDeltaAlpha, bedStressCorrection, startupIterations,
        startupRelax, startupMaxDeltaAlpha, d0Stage, d0Factor, stageRelaxU,
        stageRelaxAlpha, continuationState, stageIndex, continuationResumed,
        velocityScale
    };
    autoPtr<vesselAlgorithm> algorithm(vesselAlgorithm::New(fields));

    #include "runAlgorithm.H"
}


// ************************************************************************* //
