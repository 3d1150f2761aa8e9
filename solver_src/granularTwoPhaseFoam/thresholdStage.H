// Apply the continuation stage d0Stage (thresholdContinuation in
// createFields.H) as a floor on the d0 of the rheology and of the
// frictional walls; 0 lifts the floor. eta follows in the next iteration.
{
    const scalar floor = d0Stage > rheology->threshold() ? d0Stage : 0;
    rheology->setThresholdFloor(floor);
    volScalarField::Boundary& etaBf = eta.boundaryFieldRef();
    forAll(etaBf, patchi)
    {
        if (isA<granularFrictionWallFvPatchScalarField>(etaBf[patchi]))
        {
            refCast<granularFrictionWallFvPatchScalarField>(etaBf[patchi])
                .setThresholdFloor(floor);
        }
    }
    Info<< "Threshold continuation: d0 = "
        << max(floor, rheology->threshold()) << " 1/s" << nl << endl;
}
