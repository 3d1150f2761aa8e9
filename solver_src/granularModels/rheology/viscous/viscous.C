#include "viscous.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace granularRheologies
{
    defineTypeNameAndDebug(viscous, 0);
    addToRunTimeSelectionTable(granularRheology, viscous, dictionary);
}
}

Foam::granularRheologies::viscous::viscous
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& P,
    const dimensionedScalar& rho
)
:
    granularRheology(typeName, dict, U, P, rho),
    nu_("nu", dimViscosity, coeffs_.getOrDefault<scalar>("nu", 1e-3))
{
    if (nu_.value() <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "viscous rheology: nu must be > 0, got " << nu_.value()
            << exit(FatalIOError);
    }
}

Foam::tmp<Foam::volScalarField>
Foam::granularRheologies::viscous::eta() const
{
    return tmp<volScalarField>::New
    (
        IOobject
        (
            "eta.viscous",
            U_.time().timeName(),
            U_.mesh()
        ),
        U_.mesh(),
        rho_*nu_
    );
}

void Foam::granularRheologies::viscous::describe(Ostream& os) const
{
    os  << "viscous: nu = " << nu_.value() << " m^2/s, eta = "
        << (rho_*nu_).value() << " Pa s" << endl;
}
