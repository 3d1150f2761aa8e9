/*---------------------------------------------------------------------------*\
    foamgran: granular flow models for OpenFOAM (v1912 API)

Class
    Foam::interphaseDrag

Description
    Abstract liquid-solid momentum exchange: returns the slip coefficient
    k' [kg m^-3 s^-1] such that the drag on the solid per unit volume is
    k' (U_f - U_s) and on the liquid k' (U_s - U_f).
    Selected at run time from the "drag" entry of a dictionary; each model
    reads "<name>Coeffs".

\*---------------------------------------------------------------------------*/

#ifndef interphaseDrag_H
#define interphaseDrag_H

#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class interphaseDrag
{
protected:

        //- Model coefficients ("<type>Coeffs" sub-dictionary)
        dictionary coeffs_;

        //- Liquid density [kg/m^3]
        dimensionedScalar rhoF_;

        //- Liquid dynamic viscosity [Pa s]
        dimensionedScalar muF_;

public:

    TypeName("interphaseDrag");

    declareRunTimeSelectionTable
    (
        autoPtr,
        interphaseDrag,
        dictionary,
        (
            const dictionary& dict,
            const dimensionedScalar& rhoF,
            const dimensionedScalar& muF
        ),
        (dict, rhoF, muF)
    );

    interphaseDrag
    (
        const word& type,
        const dictionary& dict,
        const dimensionedScalar& rhoF,
        const dimensionedScalar& muF
    );

    //- Select from dict.get<word>("drag")
    static autoPtr<interphaseDrag> New
    (
        const dictionary& dict,
        const dimensionedScalar& rhoF,
        const dimensionedScalar& muF
    );

    virtual ~interphaseDrag() = default;

    //- Slip coefficient k' [kg m^-3 s^-1] from the solid fraction and
    //  the two phase velocities
    virtual tmp<volScalarField> K
    (
        const volScalarField& alphaS,
        const volVectorField& Uf,
        const volVectorField& Us
    ) const = 0;

    //- One-line description for the log
    virtual void describe(Ostream& os) const = 0;
};

} // End namespace Foam

#endif
