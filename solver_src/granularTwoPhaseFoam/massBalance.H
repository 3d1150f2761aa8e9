// Per-phase mass balance over all non-constraint boundaries and the liquid
// sources, for the whole vessel (sector values / sectorFraction) [kg/s].
// imbalance = (in - out)/in.
scalar inS = 0, outS = 0, inF = 0, outF = 0;
{
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& fvp = mesh.boundary()[patchi];
        if (polyPatch::constraintType(fvp.type())) continue;

        const scalarField fS
        (
            rhoS.value()*alphaS.boundaryField()[patchi]
           *phiS.boundaryField()[patchi]
        );
        const scalarField fF
        (
            rhoF.value()*alphaF.boundaryField()[patchi]
           *phiF.boundaryField()[patchi]
        );
        inS += gSum(max(-fS, scalar(0)));
        outS += gSum(max(fS, scalar(0)));
        inF += gSum(max(-fF, scalar(0)));
        outF += gSum(max(fF, scalar(0)));
    }
    inF += rhoF.value()*gSum(sF.primitiveField()*mesh.V().field());

    inS /= sectorFraction;
    outS /= sectorFraction;
    inF /= sectorFraction;
    outF /= sectorFraction;
}
const scalar imbalanceS = (inS - outS)/max(inS, VSMALL);
const scalar imbalanceF = (inF - outF)/max(inF, VSMALL);

// Local (cell-by-cell) continuity: the boundary balance above cannot see
// mass that bounding of alpha.solid removes or adds inside, and with a
// controlled discharge the solid's boundary balance holds by construction.
// Sum over cells of |div(flux)| relative to the phase's volume inflow, with
// the solid flux of the (upwind) solid continuity and the liquid flux the
// rest of the summed flux of the pore-pressure equation.
scalar contErrS = 0, contErrF = 0;
{
    const surfaceScalarField alphaPhiS
    (
        upwind<scalar>(mesh, phiS).interpolate(alphaS)*phiS
    );
    const surfaceScalarField phiTotal(alphaFf*phiF + alphaSf*phiS);

    const scalarField& V = mesh.V().field();
    contErrS = gSum(mag(fvc::div(alphaPhiS)().primitiveField())*V)
       /max(inS*sectorFraction/rhoS.value(), VSMALL);
    contErrF =
        gSum
        (
            mag
            (
                fvc::div(phiTotal - alphaPhiS)().primitiveField()
              - sF.primitiveField()
            )*V
        )/max(inF*sectorFraction/rhoF.value(), VSMALL);
}
