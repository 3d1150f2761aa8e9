/*---------------------------------------------------------------------------*\
Class
    Foam::solidPressureModels::Harkonen

Description
    Compressibility of a wood-chip bed (Harkonen; Djebbar et al. 2000,
    Eq. 17):
        P = C (r_s - alphaLoose)^n   for r_s > alphaLoose, else 0,
        C = A/(a0 - a1 ln kappa),
    with kappa the kappa number of the pulp. Defaults (Table 1 of the paper):

    HarkonenCoeffs
    {
        A           1e4;     // [Pa]
        n           1.695;
        alphaLoose  0.356;   // loosest packing that carries load
        kappa       195;
        a0          0.831;   // Harkonen's fit, rarely changed
        a1          0.139;
    }

    The denominator vanishes near kappa = 395 (defaults); kappa values that
    make it <= 0 are refused.
\*---------------------------------------------------------------------------*/

#ifndef solidPressureModels_Harkonen_H
#define solidPressureModels_Harkonen_H

#include "solidPressureModel.H"

namespace Foam
{
namespace solidPressureModels
{

class Harkonen
:
    public solidPressureModel
{
    scalar A_;
    scalar n_;
    scalar alphaLoose_;
    scalar kappa_;
    scalar a0_;
    scalar a1_;

    //- Prefactor C = A/(a0 - a1 ln kappa) [Pa]
    scalar C_;

public:

    TypeName("Harkonen");

    explicit Harkonen(const dictionary& dict);

    virtual scalar P(const scalar alphaS) const;
    virtual scalar dPdAlpha(const scalar alphaS) const;
    virtual scalar alphaS(const scalar P) const;
    virtual scalar alphaLoose() const { return alphaLoose_; }

    using solidPressureModel::P;
    using solidPressureModel::dPdAlpha;

    virtual void describe(Ostream& os) const;
};

} // End namespace solidPressureModels
} // End namespace Foam

#endif
