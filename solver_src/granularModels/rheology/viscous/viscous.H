/*---------------------------------------------------------------------------*\
Class
    Foam::granularRheologies::viscous

Description
    Newtonian solid phase: eta = rho nu (paper case 2, nu = 1e-3 m^2/s).

    viscousCoeffs { nu 1e-3; }
\*---------------------------------------------------------------------------*/

#ifndef granularRheologies_viscous_H
#define granularRheologies_viscous_H

#include "granularRheology.H"

namespace Foam
{
namespace granularRheologies
{

class viscous
:
    public granularRheology
{
    //- Kinematic viscosity [m^2/s]
    dimensionedScalar nu_;

public:

    TypeName("viscous");

    viscous
    (
        const dictionary& dict,
        const volVectorField& U,
        const volScalarField& P,
        const dimensionedScalar& rho
    );

    virtual tmp<volScalarField> eta() const;

    virtual void describe(Ostream& os) const;
};

} // End namespace granularRheologies
} // End namespace Foam

#endif
