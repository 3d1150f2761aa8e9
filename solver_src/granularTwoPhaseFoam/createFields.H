// Phase properties and closures: constant/twoPhaseProperties
IOdictionary twoPhaseProperties
(
    IOobject("twoPhaseProperties", runTime.constant(), mesh,
             IOobject::MUST_READ, IOobject::NO_WRITE)
);

const dictionary& solidDict = twoPhaseProperties.subDict("solid");
const dictionary& liquidDict = twoPhaseProperties.subDict("liquid");

const dimensionedScalar rhoS("rho", dimDensity, solidDict);
const dimensionedScalar rhoF("rho", dimDensity, liquidDict);
const dimensionedScalar muF("mu", dimDynamicViscosity, liquidDict);

// Upper bound of the solid fraction (r_f >= 1 - alphaMax keeps 1/r_f finite)
const scalar alphaMax(solidDict.getOrDefault<scalar>("alphaMax", 0.8));

Info<< "Reading field alpha.solid\n" << endl;
volScalarField alphaS
(
    IOobject("alpha.solid", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

volScalarField alphaF
(
    IOobject("alpha.liquid", runTime.timeName(), mesh,
             IOobject::NO_READ, IOobject::AUTO_WRITE),
    1 - alphaS
);

Info<< "Reading field U.solid\n" << endl;
volVectorField Us
(
    IOobject("U.solid", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U.liquid\n" << endl;
volVectorField Uf
(
    IOobject("U.liquid", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// Phase velocity fluxes U_k.Sf (not multiplied by the volume fraction)
surfaceScalarField phiS
(
    IOobject("phi.solid", runTime.timeName(), mesh,
             IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(Us)
);

surfaceScalarField phiF
(
    IOobject("phi.liquid", runTime.timeName(), mesh,
             IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(Uf)
);

// The solved pore pressure is p less the liquid's hydrostatic part,
// p_rgh = p - rho_f g.(x - hRef); hRef defaults to the origin (put it on
// the outlet so that p = 0 there means p_rgh = 0)
Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject("p_rgh", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

const dimensionedVector hRef
(
    "hRef", dimLength,
    twoPhaseProperties.getOrDefault<vector>("hRef", Zero)
);
const volScalarField gh("gh", g & (mesh.C() - hRef));

volScalarField p
(
    IOobject("p", runTime.timeName(), mesh,
             IOobject::NO_READ, IOobject::AUTO_WRITE),
    p_rgh + rhoF*gh
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p_rgh, simple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p_rgh.name());

// Equation of state P(r_s)
autoPtr<solidPressureModel> eos(solidPressureModel::New(solidDict));
eos->describe(Info);

// Solid pressure [Pa]: algebraic from alpha.solid. Its boundary types come
// from 0/P: a fixedValue patch imposes P there (the load of the column
// above an inlet), every other patch follows the EOS of alpha.solid.
Info<< "Reading field P\n" << endl;
volScalarField P
(
    IOobject("P", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// An imposed P must be consistent with the EOS at that boundary: the
// inflow solid fraction there is set to the EOS inverse r_s(P)
forAll(P.boundaryField(), patchi)
{
    const fvPatchScalarField& Pp = P.boundaryField()[patchi];
    if (!isA<fixedValueFvPatchScalarField>(Pp)) continue;

    fvPatchScalarField& ap = alphaS.boundaryFieldRef()[patchi];
    if (!ap.fixesValue())
    {
        FatalErrorInFunction
            << "patch " << Pp.patch().name() << ": P is imposed but"
            << " alpha.solid is not fixed there" << exit(FatalError);
    }
    const scalar alphaOld = gAverage(ap);
    forAll(ap, facei)
    {
        if (Pp[facei] <= 0)
        {
            FatalErrorInFunction
                << "patch " << Pp.patch().name() << ": imposed P must be"
                << " > 0 (got " << Pp[facei] << ")" << exit(FatalError);
        }
        ap[facei] = eos->alphaS(Pp[facei]);
    }
    Info<< "Imposed solid pressure on " << Pp.patch().name() << ": P = "
        << gAverage(Pp) << " Pa; inflow alpha.solid set from "
        << alphaOld << " to the EOS inverse " << gAverage(ap) << nl << endl;
}

alphaS.correctBoundaryConditions();
alphaF = 1 - alphaS;

// Patches where alpha.solid is imposed: the anchor of the bed-stress level
// (bedStressEqn.H, inletLoadLevel.H). fixesValue() is also true for
// inletOutlet (mixed), so the outlet counts as well as the inlet.
boolList alphaFixedPatch(mesh.boundary().size(), false);
forAll(alphaFixedPatch, patchi)
{
    alphaFixedPatch[patchi] =
        !polyPatch::constraintType(mesh.boundary()[patchi].type())
     && alphaS.boundaryField()[patchi].fixesValue();
}

// Fill P from the EOS (internal and non-imposed boundary values)
#include "updateP.H"

// Solid normal stress carried by the bed, Pi = r_s P (paper Eq. 15 uses
// div(r_s sigma)); its gradient is the phase-pressure force
volScalarField Pi
(
    IOobject("Pi.solid", runTime.timeName(), mesh),
    alphaS*P
);

// Solid rheology (eta from the solid P and U.solid)
autoPtr<granularRheology> rheology
(
    granularRheology::New(solidDict, Us, P, rhoS)
);
rheology->describe(Info);

// Solid shear viscosity [Pa s]; its wall patches may carry the friction
// law (granularFrictionWall with "U U.solid;")
Info<< "Reading field eta.solid\n" << endl;
volScalarField eta
(
    IOobject("eta.solid", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
// Optional floor on the bulk solid viscosity (solid.etaMin, Pa s, default
// 0): where the bed is loose (P = 0) Mohr-Coulomb gives eta = 0 and the
// suspension there has only the liquid's viscosity; a floor such as the
// viscous model's rho_s nu_s keeps that region from convecting wildly.
// It is a regularisation: it is logged, and results must be checked
// against it.
const dimensionedScalar etaMin
(
    "etaMin", dimDynamicViscosity, solidDict.getOrDefault<scalar>("etaMin", 0)
);
if (etaMin.value() > 0)
{
    Info<< "Solid viscosity floor etaMin = " << etaMin.value() << " Pa s"
        << nl << endl;
}

// eta from the rheology at a first start; a resumed run goes on from the
// relaxed eta it wrote (computed here it would also take the case's d0, not
// the continuation stage's, thresholdStage.H: a kick of up to d0 stage/case
// d0 in the plug's eta at the first resumed iteration)
if (runTime.value() == 0)
{
    #include "solidViscosity.H"
}

// Interphase drag
autoPtr<interphaseDrag> drag(interphaseDrag::New(twoPhaseProperties, rhoF, muF));
drag->describe(Info);

volScalarField K
(
    IOobject("K", runTime.timeName(), mesh,
             IOobject::NO_READ, IOobject::AUTO_WRITE),
    drag->K(alphaS, Uf, Us)
);

// Explicit transpose part of the solid stress, div(r_s eta (grad U)^T -
// 2/3 r_s eta div U I) (solid.transposeStress, default yes)
const bool solidTranspose(solidDict.getOrDefault<bool>("transposeStress", true));

// The volume-change part of the paper's stress (Eq. 8: sigma = -P I +
// 2 eta d with the whole rate d, so the mean stress gains (2/3) eta div U):
// solid.volumeStress yes keeps it (the transpose part is then div(r_s eta
// (grad U)^T)); no (the default so far) drops it, 2 eta dev(d) as in
// incompressible flow. In a Mohr-Coulomb bed it is the bed's resistance to
// a rate of compaction, of plug size where eta = P sin(phi)/d0.
const bool solidVolumeStress
(
    solidDict.getOrDefault<bool>("volumeStress", false)
);
if (solidVolumeStress && !solidTranspose)
{
    FatalIOErrorInFunction(solidDict)
        << "solid.volumeStress yes needs solid.transposeStress yes (the"
        << " volume part is carried with the transpose part)"
        << exit(FatalIOError);
}
Info<< "Solid stress: "
    << (solidVolumeStress ? "2 eta d (with its volume part)" : "2 eta dev(d)")
    << nl << endl;

// Largest change of alpha.solid per iteration (SIMPLE.maxDeltaAlpha)
const scalar maxDeltaAlpha
(
    simple.dict().getOrDefault<scalar>("maxDeltaAlpha", 1)
);

// Solid continuity as a bed-stress correction (bedStressEqn.H) instead of
// the r_s transport of alphaEqn.H (SIMPLE.bedStressCorrection, default no)
const bool bedStressCorrection
(
    simple.dict().getOrDefault<bool>("bedStressCorrection", false)
);

// Level of the bed stress (SIMPLE.inletLoad, default no). With
// the solid velocity fixed on every boundary and the discharge set to the
// inflow, steady solid continuity fixes the solid flux but not how much
// solid the vessel holds: the level of r_s P is free, like the pressure
// level of an incompressible fluid in a closed box, and the answer depends
// on the initial r_s. yes: after the start-up iterations the level is set
// each iteration so that the cells on the inflow boundaries carry the
// inflow bed stress r_s P of the face (the column is fed under the imposed
// load), and the run cannot converge before; during the start-up, and with
// no, Pi' is zero on the inflow faces, which leaves the level to the start.
// With the bed-stress correction the level is that of the correction
// (inletLoadLevel.H); with the r_s transport every cell's r_s P is shifted
// (inletLoadShift.H), whose fixed points are otherwise a family as well.
// (Set from the first iteration, the level's all-Neumann correction
// diverged in the start-up for phi_w = 20 deg and for d0 = 0.01 1/s.)
const bool inletLoad
(
    simple.dict().getOrDefault<bool>("inletLoad", false)
);

// Start-up of the bed-stress correction (SIMPLE.startup {iterations N;
// alpha RELAX; maxDeltaAlpha STEP;}): the first N iterations use these
// smaller r_s relaxation and step, the packing of the initial field being
// far from the answer; then relaxationFactors and maxDeltaAlpha apply
const dictionary startupDict(simple.dict().subOrEmptyDict("startup"));
const label startupIterations(startupDict.getOrDefault<label>("iterations", 0));
const scalar startupRelax(startupDict.getOrDefault<scalar>("alpha", 0.1));
const scalar startupMaxDeltaAlpha
(
    startupDict.getOrDefault<scalar>("maxDeltaAlpha", 0.01)
);

// Continuation in the threshold rate d0 of a viscous-plastic rheology
// (SIMPLE.thresholdContinuation {from D; factor F;}, optional): the run
// starts with d0 = D (rheology and frictional walls) and, each time it
// meets the convergence criteria, divides d0 by F, down to the d0 of the
// case; only the last stage's convergence ends the run. From the start, a
// small d0 (mostly plastic bed) does not converge: the frictional walls and
// the loose cells keep flipping. From the solution at a larger d0 it does
// (18x41 case 3, factor 100, intermediate stages unrelaxed: 4005 iterations
// at 0.1, 11677 at 1e-3, 9337 at 1e-5).
const dictionary continuationDict
(
    simple.dict().subOrEmptyDict("thresholdContinuation")
);
scalar d0Stage(continuationDict.getOrDefault<scalar>("from", 0));
const scalar d0Factor(continuationDict.getOrDefault<scalar>("factor", 10));
// Relaxation factors of the stages before the last (relaxU: both momentum
// equations, relaxAlpha: the bed-stress update; 0 = those of fvSolution).
// The final stage keeps fvSolution's. On 18x41 case 3, d0 = 0.1 converges
// in 4005 iterations with 1 and 1 against 33610 with 0.7 and 0.3, but the
// mostly plastic d0 = 1e-5 stage circles without momentum relaxation.
const scalar stageRelaxU(continuationDict.getOrDefault<scalar>("relaxU", 0));
const scalar stageRelaxAlpha
(
    continuationDict.getOrDefault<scalar>("relaxAlpha", 0)
);
if (d0Stage > 0 && (rheology->threshold() <= 0 || d0Factor <= 1))
{
    FatalIOErrorInFunction(continuationDict)
        << "thresholdContinuation needs a rheology with a threshold rate d0"
        << " (MohrCoulomb) and factor > 1" << exit(FatalIOError);
}

// The continuation's state goes with every written time
// (<time>/uniform/continuation): a run continued from its last written time
// (controlDict startFrom latestTime) goes on in the stage it had reached,
// instead of starting the continuation again at "from" on a bed already
// converged at a smaller d0
IOdictionary continuationState
(
    IOobject
    (
        "continuation", runTime.timeName(), "uniform", runTime,
        IOobject::READ_IF_PRESENT,
        d0Stage > 0 ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    )
);
// Index of the current continuation stage (0 = the first)
label stageIndex = 0;
const bool continuationResumed(d0Stage > 0 && continuationState.found("d0"));
if (continuationResumed)
{
    d0Stage = max(continuationState.get<scalar>("d0"), rheology->threshold());
    stageIndex = continuationState.get<label>("stage");
    Info<< "Continuation resumed at iteration " << runTime.timeName()
        << ": stage " << stageIndex << nl << endl;
}

// Controlled solid discharge: on these patches (which must fix p_rgh and
// U.solid) the solid leaves with a uniform normal velocity set each
// iteration so that its volume outflow equals the solid inflow through all
// other boundaries (the digester's discharge device sets the chip rate).
// Without it the bed drains freely through the outlet.
labelList dischargePatches;
{
    const wordRes names
    (
        solidDict.getOrDefault<wordRes>("solidDischarge", wordRes())
    );
    dischargePatches = mesh.boundaryMesh().patchSet(names).sortedToc();
    for (const label patchi : dischargePatches)
    {
        if
        (
            !p_rgh.boundaryField()[patchi].fixesValue()
         || !isA<fixedValueFvPatchVectorField>(Us.boundaryField()[patchi])
        )
        {
            FatalErrorInFunction
                << "solidDischarge patch " << mesh.boundary()[patchi].name()
                << " needs fixedValue p_rgh and fixedValue U.solid"
                << exit(FatalError);
        }
        Info<< "Controlled solid discharge through "
            << mesh.boundary()[patchi].name() << endl;
    }
}

// Liquid ports given by their superficial velocity (volume flux per area,
// Table 1's v with v A the flow rate), positive out of the vessel:
//     liquidPorts { screen1 1.7e-3; inlet3 -4.3e-3; }
// The liquid phase velocity there is v n/r_f, updated every iteration so
// the port takes its flow rate whatever the local packing (U.liquid must be
// fixedValue on these patches).
List<Tuple2<label, scalar>> liquidPorts;
{
    const dictionary& portDict = liquidDict.subOrEmptyDict("ports");
    for (const entry& e : portDict)
    {
        const label patchi = mesh.boundaryMesh().findPatchID(e.keyword());
        if (patchi < 0)
        {
            FatalIOErrorInFunction(portDict)
                << "liquid port " << e.keyword() << " is not a patch"
                << exit(FatalIOError);
        }
        if (!isA<fixedValueFvPatchVectorField>(Uf.boundaryField()[patchi]))
        {
            FatalIOErrorInFunction(portDict)
                << "liquid port " << e.keyword() << " needs a fixedValue"
                << " U.liquid" << exit(FatalIOError);
        }
        liquidPorts.append
        (
            Tuple2<label, scalar>(patchi, readScalar(e.stream()))
        );
        Info<< "Liquid port " << e.keyword() << ": superficial velocity "
            << liquidPorts.last().second() << " m/s (positive out)" << endl;
    }
}
#include "liquidPorts.H"
