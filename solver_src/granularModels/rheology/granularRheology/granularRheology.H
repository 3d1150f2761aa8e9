/*---------------------------------------------------------------------------*\
    foamgran: granular flow models for OpenFOAM (v1912 API)

Class
    Foam::granularRheology

Description
    Abstract solid-phase shear rheology: returns the dynamic shear viscosity
    eta [Pa s] of the granular phase, so that the solid stress is
        sigma = -P I + 2 eta symm(grad U).
    Concrete models are selected at run time by name from the
    "rheology" entry of a dictionary; each reads "<name>Coeffs".

\*---------------------------------------------------------------------------*/

#ifndef granularRheology_H
#define granularRheology_H

#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class granularRheology
{
protected:

        //- Model coefficients ("<type>Coeffs" sub-dictionary)
        dictionary coeffs_;

        //- Solid velocity
        const volVectorField& U_;

        //- Solid (granular) pressure [Pa]
        const volScalarField& P_;

        //- Material density of the solid [kg/m^3]
        dimensionedScalar rho_;

        //- Second invariant measure sqrt(2)|dev(symm(grad U))| [1/s];
        //  for planar incompressible flow this equals |d_I - d_II|.
        tmp<volScalarField> strainRate() const;

public:

    TypeName("granularRheology");

    declareRunTimeSelectionTable
    (
        autoPtr,
        granularRheology,
        dictionary,
        (
            const dictionary& dict,
            const volVectorField& U,
            const volScalarField& P,
            const dimensionedScalar& rho
        ),
        (dict, U, P, rho)
    );

    granularRheology
    (
        const word& type,
        const dictionary& dict,
        const volVectorField& U,
        const volScalarField& P,
        const dimensionedScalar& rho
    );

    //- Select from dict.get<word>("rheology")
    static autoPtr<granularRheology> New
    (
        const dictionary& dict,
        const volVectorField& U,
        const volScalarField& P,
        const dimensionedScalar& rho
    );

    virtual ~granularRheology() = default;

    //- Dynamic shear viscosity [Pa s]
    virtual tmp<volScalarField> eta() const = 0;

    //- One-line description for the log
    virtual void describe(Ostream& os) const = 0;

    //- Threshold rate of a viscous-plastic regularisation [1/s], 0 = none
    virtual scalar threshold() const
    {
        return 0;
    }

    //- Lower bound on the threshold rate for a continuation in it (the
    //  model uses max(own d0, floor)); 0 = off. Models without a threshold
    //  ignore it.
    virtual void setThresholdFloor(const scalar)
    {}
};

} // End namespace Foam

#endif
