#include "interphaseDrag.H"

namespace Foam
{
    defineTypeNameAndDebug(interphaseDrag, 0);
    defineRunTimeSelectionTable(interphaseDrag, dictionary);
}

Foam::interphaseDrag::interphaseDrag
(
    const word& type,
    const dictionary& dict,
    const dimensionedScalar& rhoF,
    const dimensionedScalar& muF
)
:
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    rhoF_(rhoF),
    muF_(muF)
{}
