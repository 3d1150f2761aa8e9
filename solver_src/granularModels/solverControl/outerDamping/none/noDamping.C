/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "noDamping.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace outerDampings
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(outerDamping, none, dictionary);
}
}


// ************************************************************************* //
