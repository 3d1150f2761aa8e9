// Mass flow through every port of the whole vessel [kg/s], positive out
Info<< "Port flows (whole vessel, kg/s, positive = out of the vessel):"
    << nl;
forAll(mesh.boundary(), patchi)
{
    const fvPatch& fvp = mesh.boundary()[patchi];
    if (polyPatch::constraintType(fvp.type())) continue;

    const scalar mS = gSum
    (
        rhoS.value()*alphaS.boundaryField()[patchi]
       *phiS.boundaryField()[patchi]
    )/sectorFraction;
    const scalar mF = gSum
    (
        rhoF.value()*alphaF.boundaryField()[patchi]
       *phiF.boundaryField()[patchi]
    )/sectorFraction;

    Info<< "Port " << fvp.name() << ": solid " << mS << " liquid " << mF
        << nl;
}
Info<< "Port sources: solid 0 liquid "
    << -rhoF.value()*gSum(sF.primitiveField()*mesh.V().field())
      /sectorFraction
    << nl << endl;
