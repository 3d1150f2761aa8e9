#include "solidPressureModel.H"

namespace Foam
{
    defineTypeNameAndDebug(solidPressureModel, 0);
    defineRunTimeSelectionTable(solidPressureModel, dictionary);
}

Foam::solidPressureModel::solidPressureModel
(
    const word& type,
    const dictionary& dict
)
:
    coeffs_(dict.optionalSubDict(type + "Coeffs"))
{}

template<class Func>
Foam::tmp<Foam::volScalarField> Foam::solidPressureModel::apply
(
    const volScalarField& alphaS,
    const word& name,
    const dimensionSet& dims,
    Func f
) const
{
    auto tres = tmp<volScalarField>::New
    (
        IOobject(name, alphaS.time().timeName(), alphaS.mesh()),
        alphaS.mesh(),
        dimensionedScalar(dims, Zero),
        calculatedFvPatchScalarField::typeName
    );
    volScalarField& res = tres.ref();

    forAll(alphaS, celli)
    {
        res[celli] = f(alphaS[celli]);
    }

    volScalarField::Boundary& resBf = res.boundaryFieldRef();
    forAll(resBf, patchi)
    {
        const fvPatchScalarField& ap = alphaS.boundaryField()[patchi];
        forAll(ap, facei)
        {
            resBf[patchi][facei] = f(ap[facei]);
        }
    }

    return tres;
}

Foam::tmp<Foam::volScalarField>
Foam::solidPressureModel::P(const volScalarField& alphaS) const
{
    return apply
    (
        alphaS, "P.eos", dimPressure,
        [this](const scalar a) { return this->P(a); }
    );
}

Foam::tmp<Foam::volScalarField>
Foam::solidPressureModel::dPdAlpha(const volScalarField& alphaS) const
{
    return apply
    (
        alphaS, "dPdAlpha.eos", dimPressure,
        [this](const scalar a) { return this->dPdAlpha(a); }
    );
}
