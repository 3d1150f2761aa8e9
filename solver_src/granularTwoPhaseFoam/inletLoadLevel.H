// Level of the bed-stress correction Pi' (SIMPLE.inletLoad yes): shift Pi'
// so that, after the relaxed update Pi + omega Pi', the cells next to the
// faces where r_s is imposed (alphaFixedPatch, createFields.H: the inflow,
// and the outlet's inletOutlet) carry on average (weighted by face area)
// the bed stress r_s P of their faces. A uniform shift moves no
// flux; it sets how much solid the vessel holds.
{
    scalar sumArea = 0, sumDeficit = 0;
    forAll(mesh.boundary(), patchi)
    {
        if (!alphaFixedPatch[patchi])
        {
            continue;
        }
        const fvPatchScalarField& alphaB = alphaS.boundaryField()[patchi];
        const labelUList& faceCells = mesh.boundary()[patchi].faceCells();
        const scalarField& area = mesh.magSf().boundaryField()[patchi];
        const scalarField& PB = P.boundaryField()[patchi];
        forAll(faceCells, facei)
        {
            const label celli = faceCells[facei];
            sumArea += area[facei];
            sumDeficit +=
                area[facei]
               *(alphaB[facei]*PB[facei] - Pi[celli] - omega*PiCorr[celli]);
        }
    }
    reduce(sumArea, sumOp<scalar>());
    reduce(sumDeficit, sumOp<scalar>());
    if (sumArea > 0)
    {
        PiCorr.primitiveFieldRef() += sumDeficit/sumArea/max(omega, SMALL);
    }
}
