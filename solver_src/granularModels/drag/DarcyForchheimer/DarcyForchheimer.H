/*---------------------------------------------------------------------------*\
Class
    Foam::interphaseDrags::DarcyForchheimer

Description
    Darcy + Forchheimer slip coefficient of a liquid through a chip bed
    (Djebbar et al. 2000, Eq. 13 and Table 1):
        k' = r_f mu/k + rho_f r_f^2 b |U_f - U_s|,
        k  = mu r_f^2/(cK r_s^2)        permeability [m^2]
        b  = cB r_s/(rho_f r_f^2)       Forchheimer constant [1/m]
    so k' = cK r_s^2/r_f + cB r_s |U_f - U_s|; mu cancels.

    DarcyForchheimerCoeffs
    {
        cK          4.6e3;   // [kg m^-3 s^-1]
        cB          3.9e6;   // [kg m^-4]
        alphaFMin   1e-3;    // floor on r_f in 1/r_f
    }
\*---------------------------------------------------------------------------*/

#ifndef interphaseDrags_DarcyForchheimer_H
#define interphaseDrags_DarcyForchheimer_H

#include "interphaseDrag.H"

namespace Foam
{
namespace interphaseDrags
{

class DarcyForchheimer
:
    public interphaseDrag
{
    dimensionedScalar cK_;
    dimensionedScalar cB_;
    scalar alphaFMin_;

public:

    TypeName("DarcyForchheimer");

    DarcyForchheimer
    (
        const dictionary& dict,
        const dimensionedScalar& rhoF,
        const dimensionedScalar& muF
    );

    virtual tmp<volScalarField> K
    (
        const volScalarField& alphaS,
        const volVectorField& Uf,
        const volVectorField& Us
    ) const;

    virtual void describe(Ostream& os) const;
};

} // End namespace interphaseDrags
} // End namespace Foam

#endif
