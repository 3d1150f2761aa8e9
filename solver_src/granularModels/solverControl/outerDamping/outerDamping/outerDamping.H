/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::outerDamping

Description
    Damping of a segregated solver's outer iteration through its momentum
    relaxation factor: a member watches the iteration's changes of the
    velocity and may lower the factor the momentum equations take.

    Selected at run time from SIMPLE.damping (default none); each member
    reads SIMPLE.<type>Coeffs:
    \verbatim
    SIMPLE
    {
        damping             cycleDamping;   // none | cycleDamping
        cycleDampingCoeffs  { window 200; }
    }
    \endverbatim

    What a member found goes with the fields (write(), into the dictionary
    the solver writes with each time), so that a resumed run goes on with it.

SourceFiles
    outerDamping.C
    outerDampingNew.C

\*---------------------------------------------------------------------------*/

#ifndef outerDamping_H
#define outerDamping_H

#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class outerDamping Declaration
\*---------------------------------------------------------------------------*/

class outerDamping
{
protected:

    // Protected Data

        //- Coefficients (SIMPLE.<type>Coeffs)
        dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("outerDamping");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            outerDamping,
            dictionary,
            (
                const dictionary& simpleDict,
                const dictionary& resumed
            ),
            (simpleDict, resumed)
        );


    // Constructors

        outerDamping(const word& type, const dictionary& simpleDict);


    // Selectors

        //- Select from simpleDict.getOrDefault<word>("damping", "none");
        //  resumed: what a previous run wrote (empty at a first start)
        static autoPtr<outerDamping> New
        (
            const dictionary& simpleDict,
            const dictionary& resumed
        );


    //- Destructor
    virtual ~outerDamping() = default;


    // Member Functions

        //- The momentum relaxation factor to use, given the one the solver
        //  would use (0: fvSolution's)
        virtual scalar relaxU(const scalar factor) const = 0;

        //- After an iteration: U and its start U0, and the largest change
        //  max|U - U0|/U_ref. idle: an iteration this damping leaves alone
        //  (it starts again afterwards)
        virtual void update
        (
            const bool idle,
            const volVectorField& U,
            const volVectorField& U0,
            const scalar dU
        ) = 0;

        //- Put what it found into the solver's state dictionary
        virtual void write(dictionary& state) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
