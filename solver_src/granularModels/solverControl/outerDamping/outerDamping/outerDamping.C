/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "outerDamping.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(outerDamping, 0);
    defineRunTimeSelectionTable(outerDamping, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::outerDamping::outerDamping
(
    const word& type,
    const dictionary& simpleDict
)
:
    coeffs_(simpleDict.subOrEmptyDict(type + "Coeffs"))
{}


// ************************************************************************* //
