// Sector of the full revolution that the mesh holds, between its two sides
// through the axis (the wedge patches of an axisymmetric wedge, or the two
// symmetry planes of a 3-D sector): inlet areas and flow rates are given for
// the whole vessel
const scalar sectorFraction = vesselRules::sectorFraction(mesh);
if (sectorFraction < 1)
{
    Info<< "Sector of " << 360*sectorFraction << " deg, sector fraction "
        << sectorFraction << nl << endl;
}
else
{
    Info<< "No pair of sides (wedge or symmetry) found: inlet areas and"
        << " flow rates are taken as given for this mesh" << nl << endl;
}

// Liquid mass and momentum sources (paper: "fixed mass and momentum
// sources" for the tiny central-pipe inlets). Each entry of liquidSources
// names a cellZone (or a cellSet in constant/polyMesh/sets), the inlet area
// of the whole vessel [m^2] and the inflow velocity [m/s]:
//     inlet1 { cells inlet1; area 2.5e-4; velocity (0 -1.27 0); }
// Volume source sF [1/s] = |v| A sector/V_zone, momentum rho_f sF v.
volScalarField sF
(
    IOobject("sourceRate.liquid", runTime.timeName(), mesh,
             IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimless/dimTime, Zero)
);

volVectorField UIn
(
    IOobject("UIn.liquid", runTime.timeName(), mesh,
             IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector(dimVelocity, Zero)
);

{
    const dictionary& srcDict =
        twoPhaseProperties.subOrEmptyDict("liquidSources");

    for (const entry& e : srcDict)
    {
        if (!e.isDict()) continue;

        const dictionary& d = e.dict();
        const word cellsName(d.getOrDefault<word>("cells", e.keyword()));
        const scalar area(d.get<scalar>("area"));
        const vector velocity(d.get<vector>("velocity"));

        labelList cells;
        const label zoneID = mesh.cellZones().findZoneID(cellsName);
        if (zoneID >= 0)
        {
            cells = mesh.cellZones()[zoneID];
        }
        else
        {
            cells = cellSet(mesh, cellsName).sortedToc();
        }

        scalar V = 0;
        for (const label celli : cells)
        {
            V += mesh.V()[celli];
        }
        V = returnReduce(V, sumOp<scalar>());

        if (V <= 0 || area <= 0)
        {
            FatalIOErrorInFunction(d)
                << "liquid source " << e.keyword() << ": cell zone/set "
                << cellsName << " is empty or area <= 0" << exit(FatalIOError);
        }

        const scalar Q = mag(velocity)*area*sectorFraction;
        for (const label celli : cells)
        {
            sF[celli] += Q/V;
            UIn[celli] = velocity;
        }

        Info<< "Liquid source " << e.keyword() << ": "
            << returnReduce(cells.size(), sumOp<label>()) << " cells in "
            << cellsName << ", " << mag(velocity)*area << " m^3/s ("
            << rhoF.value()*mag(velocity)*area << " kg/s, momentum "
            << rhoF.value()*magSqr(velocity)*area << " N) in the vessel"
            << endl;
    }
    Info<< endl;
}
