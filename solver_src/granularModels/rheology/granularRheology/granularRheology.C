#include "granularRheology.H"
#include "fvcGrad.H"

namespace Foam
{
    defineTypeNameAndDebug(granularRheology, 0);
    defineRunTimeSelectionTable(granularRheology, dictionary);
}

Foam::granularRheology::granularRheology
(
    const word& type,
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& P,
    const dimensionedScalar& rho
)
:
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    U_(U),
    P_(P),
    rho_(rho)
{}

Foam::tmp<Foam::volScalarField> Foam::granularRheology::strainRate() const
{
    return sqrt(2.0)*mag(dev(symm(fvc::grad(U_))));
}
