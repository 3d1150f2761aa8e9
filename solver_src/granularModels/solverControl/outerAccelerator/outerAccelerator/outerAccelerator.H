/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::outerAccelerator

Description
    Acceleration of a segregated solver's outer iteration. One outer
    iteration maps the state x it starts from to the state G(x) it ends
    with; the steady solution is the fixed point x = G(x). An accelerator
    may move the state after an iteration, from the iterates so far.

    Selected at run time from SIMPLE.accelerator (default none); each
    member reads SIMPLE.<type>Coeffs:
    \verbatim
    SIMPLE
    {
        accelerator     anderson;       // none | anderson
        andersonCoeffs  { depth 5; after 100; }
    }
    \endverbatim

    The state is given as lists of fields: mixed linearly (velocities,
    fluxes, pressure, volume fraction), or within each cell's range over the
    history (coefficients that must stay positive). The solver makes what
    follows from them consistent afterwards (boundary values, bounds).

SourceFiles
    outerAccelerator.C
    outerAcceleratorNew.C

\*---------------------------------------------------------------------------*/

#ifndef outerAccelerator_H
#define outerAccelerator_H

#include "volFields.H"
#include "surfaceFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The state of an outer iteration, as the fields an accelerator may move
struct outerState
{
    //- Mixed linearly
    UPtrList<volVectorField> vectors;
    UPtrList<surfaceScalarField> fluxes;
    UPtrList<volScalarField> scalars;

    //- Mixed within each cell's range over the history
    UPtrList<volScalarField> positives;
};


/*---------------------------------------------------------------------------*\
                      Class outerAccelerator Declaration
\*---------------------------------------------------------------------------*/

class outerAccelerator
{
protected:

    // Protected Data

        //- Coefficients (SIMPLE.<type>Coeffs)
        dictionary coeffs_;

        //- The state it moves
        outerState& state_;


public:

    //- Runtime type information
    TypeName("outerAccelerator");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            outerAccelerator,
            dictionary,
            (
                const dictionary& simpleDict,
                outerState& state
            ),
            (simpleDict, state)
        );


    // Constructors

        outerAccelerator
        (
            const word& type,
            const dictionary& simpleDict,
            outerState& state
        );


    // Selectors

        //- Select from simpleDict.getOrDefault<word>("accelerator", "none")
        static autoPtr<outerAccelerator> New
        (
            const dictionary& simpleDict,
            outerState& state
        );


    //- Destructor
    virtual ~outerAccelerator() = default;


    // Member Functions

        //- After an iteration: whether it is to be accelerated (the solver
        //  then gives its change to accelerate()). newStage: the iteration
        //  ended a stage (a new fixed point follows), the history goes.
        virtual bool update(const bool newStage) = 0;

        //- Move the state from the iterates so far and this one, whose
        //  change G(x) - x is given in the norm of the convergence test
        virtual void accelerate(scalarField&& change) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
