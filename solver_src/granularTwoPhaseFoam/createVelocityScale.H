// Largest boundary speed of either phase at the first start: scale of the
// velocity changes and of the divergence bound. Kept with the fields
// (<time>/uniform/velocityScale): the solver sets some boundary speeds
// itself (the discharge, the liquid ports), so recomputed at a resumed start
// it would be another scale (2.3x larger in a case-3 restart, a looser
// criterion).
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
