// The solved pressure is the granular pressure less its hydrostatic part,
// P_rgh = P - rho g.(x - x_top): gravity then leaves the momentum
// equation, which keeps SIMPLE stable when inertia is tiny (mm/s flows).
Info<< "Reading field P_rgh\n" << endl;
volScalarField P_rgh
(
    IOobject("P_rgh", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// Volumetric flux (rho is uniform in this incompressible model)
#include "createPhi.H"

label PRefCell = 0;
scalar PRefValue = 0.0;
setRefCell(P_rgh, simple.dict(), PRefCell, PRefValue);
mesh.setFluxRequired(P_rgh.name());

IOdictionary granularProperties
(
    IOobject("granularProperties", runTime.constant(), mesh,
             IOobject::MUST_READ_IF_MODIFIED, IOobject::NO_WRITE)
);

const dimensionedScalar rho("rho", dimDensity, granularProperties);

// Reference level: the open top of the column (hRef in granularProperties)
const dimensionedVector hRef("hRef", dimLength, granularProperties);
const volScalarField gh("gh", g & (mesh.C() - hRef));

// Granular pressure [Pa], derived from P_rgh each iteration
volScalarField P
(
    IOobject("P", runTime.timeName(), mesh,
             IOobject::NO_READ, IOobject::AUTO_WRITE),
    P_rgh + rho*gh
);

autoPtr<granularRheology> rheology
(
    granularRheology::New(granularProperties, U, P, rho)
);
rheology->describe(Info);

// Shear viscosity eta [Pa s]; its wall patches carry the friction law
Info<< "Reading field eta\n" << endl;
volScalarField eta
(
    IOobject("eta", runTime.timeName(), mesh,
             IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
eta = rheology->eta();
eta.correctBoundaryConditions();

// Largest imposed boundary speed: the scale of the velocity changes and of
// the divergence bound
scalar Uref = SMALL;
forAll(U.boundaryField(), patchi)
{
    Uref = max(Uref, gMax(mag(U.boundaryField()[patchi])()));
}
