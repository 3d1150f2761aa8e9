/*---------------------------------------------------------------------------*\
Class
    Foam::granularRheologies::MohrCoulomb

Description
    Mohr-Coulomb viscous-plastic solid (Djebbar, Beale & Sayed 2000, Eqs 9-10):
        eta   = P sin(phi)/Delta,
        Delta = max(sqrt(2)|dev(symm(grad U))|, d0)        (regularisation max)
        Delta = sqrt(2|dev(symm(grad U))|^2 + d0^2)        (regularisation smooth)
    Above the threshold rate d0 the shear stress is P sin(phi), independent
    of the rate (plastic); below it the material is a stiff viscous solid.
    Negative P (numerical undershoot) is clipped to zero.

    The smooth form has no kink at the threshold; at rate = d0 its eta is
    1/sqrt(2) of the max form's, and both agree far from it.

    MohrCoulombCoeffs { phi 30; d0 1e-5; regularisation max; }
        // phi in degrees, d0 in 1/s, regularisation max (default) | smooth
\*---------------------------------------------------------------------------*/

#ifndef granularRheologies_MohrCoulomb_H
#define granularRheologies_MohrCoulomb_H

#include "granularRheology.H"

namespace Foam
{
namespace granularRheologies
{

class MohrCoulomb
:
    public granularRheology
{
    //- Angle of internal friction [rad]
    scalar phi_;

    //- Threshold deformation rate [1/s]
    dimensionedScalar d0_;

    //- Continuation floor on d0 (setThresholdFloor) [1/s]
    scalar d0Floor_;

    //- Smooth regularisation instead of the paper's max
    bool smooth_;

public:

    TypeName("MohrCoulomb");

    MohrCoulomb
    (
        const dictionary& dict,
        const volVectorField& U,
        const volScalarField& P,
        const dimensionedScalar& rho
    );

    virtual tmp<volScalarField> eta() const;

    virtual void describe(Ostream& os) const;

    virtual scalar threshold() const
    {
        return d0_.value();
    }

    virtual void setThresholdFloor(const scalar d0Floor)
    {
        d0Floor_ = d0Floor;
    }
};

} // End namespace granularRheologies
} // End namespace Foam

#endif
