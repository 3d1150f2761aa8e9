/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::outerAccelerators::anderson

Description
    Anderson mixing of the outer iteration (SIMPLE.andersonCoeffs { depth m;
    after M; }). Where the plain iteration creeps towards its fixed point
    (paper-case2: the slow r_s and p modes), the last m+1 iterates tell how
    the change f = G(x) - x responds to the state: once a stage has run M
    iterations, each next iteration starts from the affine combination
    sum a_i G(x_i), sum a_i = 1, whose weights make sum a_i f_i least in the
    norm of the convergence test (each change in units of its tolerance).
    An affine combination keeps every linear constraint the iterates share
    (the imposed boundary fluxes, the balance of the summed continuity). The
    convergence test is unchanged: it measures G(x) - x of the iterate the
    mixing made. The weights solve the normal equations of the least-squares
    problem, with a small Tikhonov term for near-dependent columns.

SourceFiles
    anderson.C

\*---------------------------------------------------------------------------*/

#ifndef outerAcceleratorsAnderson_H
#define outerAcceleratorsAnderson_H

#include "outerAccelerator.H"
#include <deque>
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace outerAccelerators
{

/*---------------------------------------------------------------------------*\
                          Class anderson Declaration
\*---------------------------------------------------------------------------*/

class anderson
:
    public outerAccelerator
{
    // Private Data

        //- One iterate's end state G(x_i) and its change f_i
        struct iterate
        {
            PtrList<volVectorField> vectors;
            PtrList<surfaceScalarField> fluxes;
            PtrList<volScalarField> scalars;
            PtrList<volScalarField> positives;
            scalarField f;
        };

        //- Iterates in the mixing (depth + 1)
        const label depth_;

        //- Iterations of a stage before the mixing starts
        const label after_;

        //- Iterations of the current stage (of this start)
        label stageIterations_;

        //- The last depth + 1 iterates
        std::deque<std::unique_ptr<iterate>> history_;


public:

    //- Runtime type information
    TypeName("anderson");


    // Constructors

        anderson(const dictionary& simpleDict, outerState& state);


    // Member Functions

        virtual bool update(const bool newStage);

        virtual void accelerate(scalarField&& change);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace outerAccelerators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
