// Face forces on the solid other than the pore pressure: buoyant weight
// and the gradient of the bed stress r_s P, at the faces, so that a bed in
// hydrostatic balance has no spurious flux
const surfaceScalarField forceSf
(
    "forceS",
    alphaSf*(rhoS - rhoF)*(g & mesh.Sf()) - fvc::snGrad(Pi)*mesh.magSf()
);

// Zero a face-flux field on the boundaries where the velocities are fixed
// (p_rgh not fixed there): the wall or port carries the normal force
auto fixedFluxZero = [&](const surfaceScalarField& f)
{
    tmp<surfaceScalarField> tres(new surfaceScalarField(f));
    surfaceScalarField::Boundary& bf = tres.ref().boundaryFieldRef();
    forAll(bf, patchi)
    {
        if
        (
            !p_rgh.boundaryField()[patchi].fixesValue()
         && !polyPatch::constraintType(mesh.boundary()[patchi].type())
        )
        {
            bf[patchi] = 0;
        }
    }
    return tres;
};
