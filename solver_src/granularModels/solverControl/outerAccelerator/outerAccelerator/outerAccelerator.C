/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "outerAccelerator.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(outerAccelerator, 0);
    defineRunTimeSelectionTable(outerAccelerator, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::outerAccelerator::outerAccelerator
(
    const word& type,
    const dictionary& simpleDict,
    outerState& state
)
:
    coeffs_(simpleDict.subOrEmptyDict(type + "Coeffs")),
    state_(state)
{}


// ************************************************************************* //
