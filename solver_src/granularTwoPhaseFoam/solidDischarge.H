// Set the discharge velocity: solid volume in through the other boundaries
// divided by the r_s-weighted discharge area
if (dischargePatches.size())
{
    scalar qIn = 0, aOut = 0;
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& fvp = mesh.boundary()[patchi];
        if (polyPatch::constraintType(fvp.type())) continue;

        if (dischargePatches.found(patchi))
        {
            aOut += gSum(alphaS.boundaryField()[patchi]*fvp.magSf());
        }
        else
        {
            qIn -= gSum
            (
                alphaS.boundaryField()[patchi]*phiS.boundaryField()[patchi]
            );
        }
    }
    const scalar uOut = max(qIn, scalar(0))/max(aOut, VSMALL);
    for (const label patchi : dischargePatches)
    {
        Us.boundaryFieldRef()[patchi] ==
            uOut*mesh.boundary()[patchi].nf();
    }
}
