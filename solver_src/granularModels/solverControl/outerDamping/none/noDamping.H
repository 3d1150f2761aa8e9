/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::outerDampings::none

Description
    No damping: the momentum relaxation factor the solver gives.

SourceFiles
    noDamping.C

\*---------------------------------------------------------------------------*/

#ifndef outerDampingsNone_H
#define outerDampingsNone_H

#include "outerDamping.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace outerDampings
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public outerDamping
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        none(const dictionary& simpleDict, const dictionary& resumed)
        :
            outerDamping(typeName, simpleDict)
        {}


    // Member Functions

        virtual scalar relaxU(const scalar factor) const
        {
            return factor;
        }

        virtual void update
        (
            const bool idle,
            const volVectorField& U,
            const volVectorField& U0,
            const scalar dU
        )
        {}

        virtual void write(dictionary& state) const
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace outerDampings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
