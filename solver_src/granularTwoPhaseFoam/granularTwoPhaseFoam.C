/*---------------------------------------------------------------------------*\
    foamgran

Application
    granularTwoPhaseFoam

Description
    Steady two-fluid solver for a compressible granular bed (solid, s)
    saturated with liquid (f), Djebbar, Beale & Sayed 2000, Eqs 11-17, on
    axisymmetric wedge (or planar) meshes. IPSA-like segregated iteration:
      1. drag k' from the closure,
      2. momentum matrices of both phases (optional predictor),
      3. shared pore pressure p_rgh from the summed volumetric continuity,
         drag coupling eliminated cell by cell (partial elimination),
      4. solid fraction from solid continuity with the bed stress r_s P(r_s)
         implicit (implicit phase pressure), bounded in [0, alphaMax],
      5. P from the EOS, eta from the rheology (frictional walls via eta's
         boundary conditions).
    One "time" step is one outer iteration.

    Convergence: for nConverged consecutive iterations
        max|dP|/max|P|, max|dp|/max|p|, max|d alpha|, max|dU_k|/U_ref
    are below the tolerances of SIMPLE.convergence AND the mass imbalance
    (in - out)/in of each phase over all boundaries and sources, and the
    local continuity error sum|div(flux)|V/inflow of each phase, are below
    SIMPLE.convergence.imbalance (default 1e-3); convergence.where yes
    prints the cells of the largest changes each iteration, and every
    convergence.driftWindow iterations (default 1000, 0 = off) the solver
    prints "Drift over N iterations: P x", x = max|P - P N iterations
    before|/max|P| (reported only: a slow mode can pass the per-iteration
    test while the state still moves). The run then writes and
    prints "CONVERGED in N iterations". NaN or |U| > divergenceFactor U_ref
    prints "DIVERGED: ..." and exits with code 3 without writing; the
    iteration cap prints "NOT CONVERGED: ...".

    Fields: alpha.solid, U.solid, U.liquid, p_rgh, P (boundary types:
    fixedValue = imposed, with the inflow r_s set to the EOS inverse),
    eta.solid are read; p, alpha.liquid, K, phi.solid, phi.liquid written.

    constant/twoPhaseProperties:
        hRef        (0 0 0);          // p_rgh = p - rho_f g.(x - hRef)
        solid
        {
            rho 1132.4;  alphaMax 0.8;
            rheology viscous|MohrCoulomb;  <rheology>Coeffs {...}
            solidPressureModel Harkonen;   HarkonenCoeffs {...}
            solidDischarge (outlet);  // optional: chips out at the inflow rate
            etaMin 0;                 // optional floor on eta [Pa s]
            transposeStress yes;      // explicit (grad U)^T part of the stress
        }
        liquid
        {
            rho 1000;  mu 1e-3;
            ports { screen1 1.7e-3; inlet3 -4.3e-3; }  // superficial, + out
        }
        drag DarcyForchheimer;  DarcyForchheimerCoeffs {...}
        liquidSources { inlet1 { cells inlet1; area 2.5e-4;
                                 velocity (0 -1.27 0); } }
    system/fvSolution SIMPLE: convergence {P p alpha U imbalance nConverged},
    divergenceFactor (1e3), maxDeltaAlpha (1 = off), bedStressCorrection
    (no), inletLoad (no; yes: after the start-up the level of the bed
    stress is set by the inflow load, createFields.H), thresholdContinuation
    ({from D; factor F; stageTolerance T; relaxU RU; relaxAlpha RA;}: d0
    lowered from D by F at each convergence down to the case's d0, the
    stages before the last with their own relaxation factors if given,
    createFields.H; each converged stage is kept in its iteration's folder,
    keepStage.H), stateAveraging ({window N; after M;}: once a stage has
    run M iterations, every N iterations go on from the mean of the last N
    iterates, createStateAveraging.H), anderson ({depth m; after M;}: once
    a stage has run M iterations, each next iteration starts from the
    combination of the last m+1 iterates that least changes,
    createAndersonMixing.H); relaxationFactors
    fields p_rgh, alpha.solid, eta.solid, K; equations U.solid, U.liquid.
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
#include "iterationMarkers.H"
#include "granularFrictionWallFvPatchScalarField.H"
#include "scalarMatrices.H"

#include <deque>
#include <functional>
#include <memory>

// SIMPLE.<key>: a coefficient that is off at 0 (the default) and must not
// be negative
static Foam::scalar readCoefficient
(
    const Foam::dictionary& simpleDict,
    const Foam::word& key
)
{
    const Foam::scalar c(simpleDict.getOrDefault<Foam::scalar>(key, 0));
    if (c < 0)
    {
        FatalIOErrorInFunction(simpleDict)
            << "SIMPLE." << key << " must be >= 0 (0 = off), not " << c
            << Foam::exit(Foam::FatalIOError);
    }
    return c;
}

// Relax a momentum matrix by factor if positive, else as fvSolution says
static void relaxMomentum(Foam::fvVectorMatrix& eqn, const Foam::scalar factor)
{
    if (factor > 0)
    {
        eqn.relax(factor);
    }
    else
    {
        eqn.relax();
    }
}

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
    #include "createStateAveraging.H"
    #include "createAndersonMixing.H"
    #include "createNewtonKrylov.H"
    #include "createCycleDamping.H"
    #include "createBedStressLevel.H"

    // Largest boundary speed of either phase at the first start: scale of
    // the velocity changes and of the divergence bound. Kept with the
    // fields (<time>/uniform/velocityScale): the solver sets some boundary
    // speeds itself (the discharge, the liquid ports), so recomputed at a
    // resumed start it would be another scale (2.3x larger in a case-3
    // restart, a looser criterion).
    IOdictionary velocityScale
    (
        IOobject
        (
            "velocityScale", runTime.timeName(), "uniform", runTime,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        )
    );
    scalar Uref = SMALL;
    if (velocityScale.found("Uref"))
    {
        Uref = velocityScale.get<scalar>("Uref");
        Info<< "Velocity scale U_ref = " << Uref << " m/s (kept from the"
            << " first start)" << nl << endl;
    }
    else
    {
        forAll(mesh.boundary(), patchi)
        {
            if (polyPatch::constraintType(mesh.boundary()[patchi].type()))
            {
                continue;
            }
            Uref = max(Uref, gMax(mag(Us.boundaryField()[patchi])()));
            Uref = max(Uref, gMax(mag(Uf.boundaryField()[patchi])()));
        }
        velocityScale.set("Uref", Uref);
        Info<< "Velocity scale U_ref = " << Uref << " m/s" << nl << endl;
    }

    const dictionary convDict(simple.dict().subOrEmptyDict("convergence"));
    const scalar tolP(convDict.getOrDefault<scalar>("P", 1e-5));
    const scalar tolp(convDict.getOrDefault<scalar>("p", 1e-5));
    const scalar tolAlpha(convDict.getOrDefault<scalar>("alpha", 1e-6));
    const scalar tolU(convDict.getOrDefault<scalar>("U", 1e-5));
    const scalar tolImb(convDict.getOrDefault<scalar>("imbalance", 1e-3));
    const label nConverged(convDict.getOrDefault<label>("nConverged", 10));
    label nInside = 0;
    // SIMPLE.convergence.where: print where the largest changes are
    const bool reportWhere(convDict.getOrDefault<bool>("where", false));
    // Drift: max|P - P(N iterations before)|/max|P| every N =
    // SIMPLE.convergence.driftWindow iterations (0 = off). A slow mode can
    // keep every iteration's change below the tolerances while the state
    // still moves; this says how far it moves. Reported, not tested.
    const label driftWindow(convDict.getOrDefault<label>("driftWindow", 1000));
    volScalarField PDrift("PDrift", P);
    bool haveDrift = false;

    if (d0Stage > 0)
    {
        #include "thresholdStage.H"
        // the first stage starts from its own eta, as a run at that d0; a
        // resumed run (createFields.H) from the relaxed eta it wrote
        if (!continuationResumed)
        {
            #include "solidViscosity.H"
        }
    }

    Info<< "\nStarting iteration loop\n" << endl;

    while (simple.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        const volScalarField Pprev("Pprev", P);
        const volScalarField pPrev("pPrev", p);
        const volScalarField alphaPrev("alphaPrev", alphaS);
        const volVectorField UsPrev("UsPrev", Us);
        const volVectorField UfPrev("UfPrev", Uf);

        // Start-up iterations of the bed-stress correction (SIMPLE.startup),
        // after which SIMPLE.inletLoad sets the level of the bed stress
        const bool startingUp = runTime.timeIndex() <= startupIterations;
        const bool levelByLoad =
            bedStressCorrection && inletLoad && !startingUp;
        // In an intermediate stage of the d0 continuation (thresholdStage.H)
        const bool intermediateStage = d0Stage > rheology->threshold();
        // ... whose relaxation factors it takes (relaxStages)
        const bool stageRelaxed =
            intermediateStage
         && (stageRelaxCount < 0 || stageIndex < stageRelaxCount);

        #include "outerMap.H"

        const scalar Umax =
            max(gMax(mag(Us)().primitiveField()), gMax(mag(Uf)().primitiveField()));
        const scalar pMaxAbs = gMax(mag(p)().primitiveField());
        if
        (
            !std::isfinite(Umax) || !std::isfinite(pMaxAbs)
         || !std::isfinite(gSum(alphaS.primitiveField()))
         || Umax > divergenceFactor*Uref
        )
        {
            Info<< nl << "DIVERGED: max|U| = " << Umax << " m/s (limit "
                << divergenceFactor << " x U_ref = " << divergenceFactor*Uref
                << "), max|p| = " << pMaxAbs << " Pa at iteration "
                << runTime.timeName() << "; last written time kept" << endl;
            return 3;
        }

        #include "massBalance.H"

        if (driftWindow > 0 && runTime.timeIndex() % driftWindow == 0)
        {
            if (haveDrift)
            {
                const scalar drift =
                    gMax(mag(P - PDrift)().primitiveField())
                   /max(gMax(mag(P)().primitiveField()), VSMALL);
                Info<< "Drift over " << driftWindow << " iterations: P "
                    << drift << endl;
            }
            PDrift = P;
            haveDrift = true;
        }

        const scalar dP =
            gMax(mag(P - Pprev)().primitiveField())
           /max(gMax(mag(P)().primitiveField()), VSMALL);
        const scalar dp =
            gMax(mag(p - pPrev)().primitiveField())/max(pMaxAbs, VSMALL);
        const scalarField dAlphaCells(mag(alphaS - alphaPrev)().primitiveField());
        const scalarField dUsCells(mag(Us - UsPrev)().primitiveField());
        const scalar dAlpha = gMax(dAlphaCells);
        const scalar dUs = gMax(dUsCells)/Uref;
        const scalar dUf = gMax(mag(Uf - UfPrev)().primitiveField())/Uref;

        if (reportWhere && mesh.nCells() > 0)
        {
            // Where the iteration is still moving: the cells of the largest
            // solid-velocity and solid-fraction changes (per processor)
            const label iU = findMax(dUsCells);
            const label iA = findMax(dAlphaCells);
            Info<< "Where: dUs " << dUsCells[iU] << " m/s at "
                << mesh.C()[iU] << " (U.solid " << Us[iU] << ", U.liquid "
                << Uf[iU] << ", alpha " << alphaS[iU] << "); dalpha "
                << dAlphaCells[iA] << " at " << mesh.C()[iA] << endl;
        }

        Info<< "Convergence: dP = " << dP << " dp = " << dp
            << " dalpha = " << dAlpha << " dUs = " << dUs
            << " dUf = " << dUf
            << " imbalance solid = " << imbalanceS
            << " liquid = " << imbalanceF
            << " continuity solid = " << contErrS
            << " liquid = " << contErrF
            << " (tolerances " << tolP << " " << tolp << " " << tolAlpha
            << " " << tolU << " " << tolImb << ")" << endl;

        // With SIMPLE.inletLoad the level of the bed stress is only set
        // after the start-up (inletLoadLevel.H, inletLoadShift.H): not
        // converged before that
        const bool levelSet = !(inletLoad && startingUp);

        // intermediate continuation stages: looser change tolerances
        const scalar f = intermediateStage ? stageTolFactor : 1;
        const bool inside =
            levelSet
         && dP < f*tolP && dp < f*tolp && dAlpha < f*tolAlpha
         && dUs < f*tolU && dUf < f*tolU
         && mag(imbalanceS) < tolImb && mag(imbalanceF) < tolImb
         && contErrS < tolImb && contErrF < tolImb;

        nInside = inside ? nInside + 1 : 0;

        // A continuation stage converged: kept, then the next, smaller d0
        bool stageKept = false;
        if (nInside >= nConverged && intermediateStage)
        {
            #include "keepStage.H"
            stageKept = true;
            d0Stage = max(d0Stage/d0Factor, rheology->threshold());
            ++stageIndex;
            #include "thresholdStage.H"
            nInside = 0;
        }
        #include "cycleDamping.H"

        // (written with the fields: createFields.H)
        if (d0Stage > 0)
        {
            continuationState.set("d0", d0Stage);
            continuationState.set("stage", stageIndex);
        }

        if (nInside >= nConverged || !runTime.run())
        {
            Info<< nl << "Mass balance solid: in = " << inS
                << " kg/s out = " << outS << " kg/s imbalance = "
                << imbalanceS << nl
                << "Mass balance liquid: in = " << inF
                << " kg/s out = " << outF << " kg/s imbalance = "
                << imbalanceF << nl
                << "Continuity error (sum |div| V / inflow): solid = "
                << contErrS << " liquid = " << contErrF << nl << endl;
            #include "portFlows.H"
        }

        if (nInside >= nConverged)
        {
            granularIteration::converged(runTime);
            break;
        }

        #include "stateAveraging.H"
        #include "andersonMixing.H"
        #include "newtonKrylov.H"

        // (a regular write of a kept stage's iteration would put its folder
        // on the purge list)
        if (!(stageKept && runTime.writeTime()))
        {
            runTime.write();
        }

        runTime.printExecutionTime(Info);
    }

    if (nInside < nConverged)
    {
        granularIteration::notConverged(runTime);
    }

    Info<< "End\n" << endl;

    return 0;
}
