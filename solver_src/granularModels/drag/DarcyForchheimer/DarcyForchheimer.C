#include "DarcyForchheimer.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace interphaseDrags
{
    defineTypeNameAndDebug(DarcyForchheimer, 0);
    addToRunTimeSelectionTable(interphaseDrag, DarcyForchheimer, dictionary);
}
}

Foam::interphaseDrags::DarcyForchheimer::DarcyForchheimer
(
    const dictionary& dict,
    const dimensionedScalar& rhoF,
    const dimensionedScalar& muF
)
:
    interphaseDrag(typeName, dict, rhoF, muF),
    cK_("cK", dimDensity/dimTime, coeffs_.getOrDefault<scalar>("cK", 4.6e3)),
    cB_("cB", dimDensity/dimLength, coeffs_.getOrDefault<scalar>("cB", 3.9e6)),
    alphaFMin_(coeffs_.getOrDefault<scalar>("alphaFMin", 1e-3))
{
    if (cK_.value() < 0 || cB_.value() < 0 || alphaFMin_ <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "DarcyForchheimer: need cK >= 0, cB >= 0, alphaFMin > 0"
            << exit(FatalIOError);
    }
    if (muF_.value() <= 0 || rhoF_.value() <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "DarcyForchheimer: liquid mu and rho must be > 0"
            << exit(FatalIOError);
    }
}

Foam::tmp<Foam::volScalarField>
Foam::interphaseDrags::DarcyForchheimer::K
(
    const volScalarField& alphaS,
    const volVectorField& Uf,
    const volVectorField& Us
) const
{
    const volScalarField alphaF(max(1 - alphaS, alphaFMin_));
    const volScalarField alphaSp(max(alphaS, scalar(0)));

    // Written through k and b, as in the paper, so a user who replaces
    // either law sees where it enters
    const volScalarField k
    (
        muF_*sqr(alphaF)/(cK_*max(sqr(alphaSp), SMALL))
    );
    const volScalarField b(cB_*alphaSp/(rhoF_*sqr(alphaF)));

    tmp<volScalarField> tK
    (
        alphaF*muF_/k + rhoF_*sqr(alphaF)*b*mag(Uf - Us)
    );
    tK.ref().rename("K.DarcyForchheimer");
    return tK;
}

void Foam::interphaseDrags::DarcyForchheimer::describe(Ostream& os) const
{
    os  << "DarcyForchheimer drag: k' = " << cK_.value() << " r_s^2/r_f + "
        << cB_.value() << " r_s |U_f - U_s| kg/m^3/s (mu = "
        << muF_.value() << " Pa s cancels)" << endl;
}
