#include "Harkonen.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace solidPressureModels
{
    defineTypeNameAndDebug(Harkonen, 0);
    addToRunTimeSelectionTable(solidPressureModel, Harkonen, dictionary);
}
}

Foam::solidPressureModels::Harkonen::Harkonen(const dictionary& dict)
:
    solidPressureModel(typeName, dict),
    A_(coeffs_.getOrDefault<scalar>("A", 1e4)),
    n_(coeffs_.getOrDefault<scalar>("n", 1.695)),
    alphaLoose_(coeffs_.getOrDefault<scalar>("alphaLoose", 0.356)),
    kappa_(coeffs_.getOrDefault<scalar>("kappa", 195)),
    a0_(coeffs_.getOrDefault<scalar>("a0", 0.831)),
    a1_(coeffs_.getOrDefault<scalar>("a1", 0.139)),
    C_(0)
{
    if (kappa_ <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Harkonen: kappa must be > 0, got " << kappa_
            << exit(FatalIOError);
    }

    const scalar denom = a0_ - a1_*Foam::log(kappa_);
    if (denom <= 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Harkonen: a0 - a1 ln(kappa) = " << denom << " <= 0 for kappa = "
            << kappa_ << "; use kappa < " << Foam::exp(a0_/a1_)
            << exit(FatalIOError);
    }
    if (A_ <= 0 || n_ < 1 || alphaLoose_ <= 0 || alphaLoose_ >= 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Harkonen: need A > 0, n >= 1 and 0 < alphaLoose < 1"
            << exit(FatalIOError);
    }

    C_ = A_/denom;
}

Foam::scalar Foam::solidPressureModels::Harkonen::P(const scalar a) const
{
    return a > alphaLoose_ ? C_*Foam::pow(a - alphaLoose_, n_) : 0;
}

Foam::scalar Foam::solidPressureModels::Harkonen::dPdAlpha
(
    const scalar a
) const
{
    return a > alphaLoose_ ? n_*C_*Foam::pow(a - alphaLoose_, n_ - 1) : 0;
}

Foam::scalar Foam::solidPressureModels::Harkonen::alphaS(const scalar P) const
{
    return P > 0 ? alphaLoose_ + Foam::pow(P/C_, 1/n_) : alphaLoose_;
}

void Foam::solidPressureModels::Harkonen::describe(Ostream& os) const
{
    os  << "Harkonen EOS: P = " << C_ << " (r_s - " << alphaLoose_ << ")^"
        << n_ << " Pa (A = " << A_ << ", kappa = " << kappa_ << ")"
        << "; P(0.42) = " << P(0.42) << ", P(0.5) = " << P(0.5)
        << ", P(0.525) = " << P(0.525) << ", P(0.7) = " << P(0.7)
        << " Pa" << endl;
}
