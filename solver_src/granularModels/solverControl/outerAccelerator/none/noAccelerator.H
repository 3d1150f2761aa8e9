/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::outerAccelerators::none

Description
    No acceleration: the plain outer iteration.

SourceFiles
    noAccelerator.C

\*---------------------------------------------------------------------------*/

#ifndef outerAcceleratorsNone_H
#define outerAcceleratorsNone_H

#include "outerAccelerator.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace outerAccelerators
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public outerAccelerator
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        none(const dictionary& simpleDict, outerState& state)
        :
            outerAccelerator(typeName, simpleDict, state)
        {}


    // Member Functions

        virtual bool update(const bool newStage)
        {
            return false;
        }

        virtual void accelerate(scalarField&& change)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace outerAccelerators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
