#include "MohrCoulomb.H"
#include "thresholdRegularisation.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "unitConversion.H"

namespace Foam
{
namespace granularRheologies
{
    defineTypeNameAndDebug(MohrCoulomb, 0);
    addToRunTimeSelectionTable(granularRheology, MohrCoulomb, dictionary);
}
}

Foam::granularRheologies::MohrCoulomb::MohrCoulomb
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& P,
    const dimensionedScalar& rho
)
:
    granularRheology(typeName, dict, U, P, rho),
    phi_(degToRad(coeffs_.get<scalar>("phi"))),
    d0_("d0", dimless/dimTime, coeffs_.getOrDefault<scalar>("d0", 1e-5)),
    d0Floor_(0),
    smooth_(readSmoothRegularisation(coeffs_, "MohrCoulomb"))
{
    if (phi_ < 0 || phi_ >= constant::mathematical::piByTwo)
    {
        FatalIOErrorInFunction(coeffs_)
            << "MohrCoulomb: phi must be in [0, 90) degrees"
            << exit(FatalIOError);
    }
    if (d0_.value() <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "MohrCoulomb: d0 must be > 0" << exit(FatalIOError);
    }
}

Foam::tmp<Foam::volScalarField>
Foam::granularRheologies::MohrCoulomb::eta() const
{
    const dimensionedScalar Pmin("Pmin", dimPressure, 0);
    const dimensionedScalar d
    (
        "d", d0_.dimensions(), max(d0_.value(), d0Floor_)
    );
    tmp<volScalarField> tEta
    (
        max(P_, Pmin)*Foam::sin(phi_)
       /regularisedRate<volScalarField>(strainRate()(), d, smooth_)
    );
    tEta.ref().rename("eta.MohrCoulomb");
    return tEta;
}

void Foam::granularRheologies::MohrCoulomb::describe(Ostream& os) const
{
    os  << "MohrCoulomb: phi = " << radToDeg(phi_) << " deg, d0 = "
        << d0_.value() << " 1/s, regularisation "
        << (smooth_ ? "smooth" : "max") << endl;
}
