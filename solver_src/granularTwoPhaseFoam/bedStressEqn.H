// Solid continuity as a correction of the bed stress Pi = r_s P
// (SIMPLE.bedStressCorrection yes), in place of the r_s transport of
// alphaEqn.H.
//
// Why: where the wall friction and the Mohr-Coulomb stress grow with P, the
// solid speed falls as the bed packs, so r_s transported with the current
// velocity packs it further (friction ~ P, the weight does not grow): the
// flowing column is a saddle of that fixed-point map and no relaxation makes
// it converge. Here, as in SIMPLE for an incompressible fluid, the solid
// flux is made to satisfy continuity at the current r_s by a correction Pi'
// of the bed stress (mobility below); r_s then follows from the corrected
// stress by the inverse of the equation of state. With the solid velocity
// fixed on every boundary the level of Pi' is free: either the inflow
// faces anchor it at zero, or (SIMPLE.inletLoad yes, after the start-up)
// it is chosen so that the inflow cells carry the imposed inflow bed stress.
{
    // Solid velocity flux per unit bed-stress gradient: the consolidation
    // mobility r_f^2/k' of the solid relative to the liquid through the
    // drag alone. The mobility of alphaEqn.H also holds the solid's own
    // viscous resistance, which in a Mohr-Coulomb plug is orders of
    // magnitude larger; with it the corrections Pi' become so large that the
    // steep EOS throws r_s between its bounds. The drag mobility gives a
    // smaller, SIMPLE-like approximate correction that the outer iterations
    // complete.
    const surfaceScalarField mobility
    (
        "mobility.solid",
        sqr(alphaFf)
       /fvc::interpolate(K + dimensionedScalar("small", K.dimensions(), SMALL))
    );

    // The boundary fluxes are imposed: corrections act on internal faces
    auto zeroUncoupled = [](surfaceScalarField& f)
    {
        forAll(f.boundaryField(), patchi)
        {
            if (!f.boundaryField()[patchi].coupled())
            {
                f.boundaryFieldRef()[patchi] = 0;
            }
        }
    };

    // Upwind solid fraction of the continuity flux (as in alphaEqn.H), as
    // the continuity check takes it
    const surfaceScalarField alphaUp
    (
        "alphaUp", upwind<scalar>(mesh, phiS).interpolate(alphaS)
    );

    const surfaceScalarField Dpi("Dpi.solid", alphaUp*mobility);

    // Pi' is anchored (zero) where r_s is imposed, free elsewhere
    wordList piTypes(mesh.boundary().size(), zeroGradientFvPatchScalarField::typeName);
    forAll(piTypes, patchi)
    {
        const fvPatch& fvp = mesh.boundary()[patchi];
        if (polyPatch::constraintType(fvp.type()))
        {
            piTypes[patchi] = fvp.type();
        }
        else if (!levelByLoad && alphaFixedPatch[patchi])
        {
            piTypes[patchi] = fixedValueFvPatchScalarField::typeName;
        }
    }
    volScalarField PiCorr
    (
        IOobject("PiCorr", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        piTypes
    );

    // solid continuity error of the momentum's flux
    const volScalarField divS("divS", fvc::div(alphaUp*phiS));

    fvScalarMatrix PiEqn
    (
        fvm::laplacian(Dpi, PiCorr, "laplacian(Dalpha.solid,alpha.solid)")
     == divS
    );
    if (levelByLoad)
    {
        // all-Neumann: one reference cell (on the master), the level is
        // set in inletLoadLevel.H
        PiEqn.setReference(Pstream::master() ? 0 : -1, 0);
    }
    PiEqn.solve(mesh.solverDict(PiCorr.name()));

    // Corrected fluxes on the internal faces (boundary fluxes are imposed):
    // the solid moves relative to the liquid, the mixture flux is kept
    surfaceScalarField dPhi(mobility*fvc::snGrad(PiCorr)*mesh.magSf());
    zeroUncoupled(dPhi);
    phiS -= dPhi;
    phiF += alphaSf/alphaFf*dPhi;
    Us -= fvc::reconstruct(dPhi);
    Uf += fvc::reconstruct(alphaSf/alphaFf*dPhi);
    Us.correctBoundaryConditions();
    Uf.correctBoundaryConditions();

    // New bed stress, relaxed (relaxationFactors.fields.alpha.solid), and
    // r_s from it by Newton on r_s P(r_s) = Pi
    alphaS.storePrevIter();
    // During the start-up iterations (SIMPLE.startup) the gentler values,
    // in the intermediate continuation stages their own factor if given
    const scalar omega
    (
        startingUp ? startupRelax
      : intermediateStage && stageRelaxAlpha > 0 ? stageRelaxAlpha
      : mesh.relaxField("alpha.solid")
      ? mesh.fieldRelaxationFactor("alpha.solid") : 1
    );
    const scalar maxStepAlpha(startingUp ? startupMaxDeltaAlpha : maxDeltaAlpha);
    if (levelByLoad)
    {
        #include "inletLoadLevel.H"
    }
    const scalar aLoose = eos->alphaLoose();
    scalarField& a = alphaS.primitiveFieldRef();
    const scalarField& Pi0 = Pi.primitiveField();
    const scalarField& dPi = PiCorr.primitiveField();
    forAll(a, celli)
    {
        const scalar target = Pi0[celli] + omega*dPi[celli];
        if (target <= 0)
        {
            // loose: no bed stress; keep the packing below the loose limit
            a[celli] = min(a[celli], aLoose);
            continue;
        }
        a[celli] = alphaForBedStress(target, a[celli]);
    }

    #include "finishAlpha.H"
}
