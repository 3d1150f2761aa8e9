/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "noAccelerator.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace outerAccelerators
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(outerAccelerator, none, dictionary);
}
}


// ************************************************************************* //
