/*---------------------------------------------------------------------------*\
    foamgran: granular flow models for OpenFOAM (v1912 API)

Class
    Foam::solidPressureModel

Description
    Abstract equation of state of a compressible granular bed: the solid
    (intergranular) pressure P [Pa] as an algebraic function of the solid
    volume fraction r_s. Selected at run time from the "solidPressureModel"
    entry of a dictionary; each model reads "<name>Coeffs".

    A model implements three point functions (P, dP/dr_s and the inverse
    r_s(P)); the field versions are built from them here, so adding a model
    is one folder with one class.

\*---------------------------------------------------------------------------*/

#ifndef solidPressureModel_H
#define solidPressureModel_H

#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class solidPressureModel
{
protected:

        //- Model coefficients ("<type>Coeffs" sub-dictionary)
        dictionary coeffs_;

        //- Apply a point function to every cell and boundary face value
        template<class Func>
        tmp<volScalarField> apply
        (
            const volScalarField& alphaS,
            const word& name,
            const dimensionSet& dims,
            Func f
        ) const;

public:

    TypeName("solidPressureModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        solidPressureModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    solidPressureModel(const word& type, const dictionary& dict);

    //- Select from dict.get<word>("solidPressureModel")
    static autoPtr<solidPressureModel> New(const dictionary& dict);

    virtual ~solidPressureModel() = default;

    // Point functions (implemented by each model)

        //- Solid pressure [Pa] at solid fraction alphaS
        virtual scalar P(const scalar alphaS) const = 0;

        //- dP/dalphaS [Pa]
        virtual scalar dPdAlpha(const scalar alphaS) const = 0;

        //- Inverse: the solid fraction at which the pressure is P (P > 0)
        virtual scalar alphaS(const scalar P) const = 0;

        //- Fraction below which the bed carries no load (P = 0)
        virtual scalar alphaLoose() const = 0;

    // Field functions

        //- P(alphaS) [Pa], boundary values from the boundary alphaS
        tmp<volScalarField> P(const volScalarField& alphaS) const;

        //- dP/dalphaS [Pa]
        tmp<volScalarField> dPdAlpha(const volScalarField& alphaS) const;

    //- One-line description for the log
    virtual void describe(Ostream& os) const = 0;
};

} // End namespace Foam

#endif
