/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::outerDampings::cycleDamping

Description
    Damping of a two-iteration cycle (SIMPLE.cycleDampingCoeffs { window W;
    windows N; threshold c; decay r; factor f; minRelaxU m; }).

    Where the momentum relaxation is too weak, the iteration can settle into
    a cycle of period two: the solid velocity of a few cells flips between
    two states and never reaches the criterion (paper-case3 at phi = 20 deg
    on 18x41, the bottom row over the outlet's edge). Successive changes of
    U then point in opposite directions, and they do not shrink. Every W
    iterations the mean cosine of the angle between successive changes is
    taken; the window shows the cycle if it is below c and the largest
    change of U summed over the second half of the window is at least r
    times that of the first half. After N such windows in a row the
    momentum relaxation factor is multiplied by f, down to m. Idle
    iterations (the solver's intermediate continuation stages, which
    converge with alternating changes too) start it again with the
    solver's factor. Without a cycle nothing changes, not even the last bit.

    Defaults: W none (required), N 5, c -0.8, r 0.9, f 0.7, m 0.3 (from the
    18x41 phi sweep of paper-case3: the cycle at phi = 20 deg has a cosine
    of -0.9999; phi = 10 and 40 deg have single windows near -0.66, and
    damping those slowed them).

SourceFiles
    cycleDamping.C

\*---------------------------------------------------------------------------*/

#ifndef outerDampingsCycleDamping_H
#define outerDampingsCycleDamping_H

#include "outerDamping.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace outerDampings
{

/*---------------------------------------------------------------------------*\
                        Class cycleDamping Declaration
\*---------------------------------------------------------------------------*/

class cycleDamping
:
    public outerDamping
{
    // Private Data

        //- Iterations of a window
        const label window_;

        //- Windows in a row that must show the cycle
        const label windows_;

        //- Mean cosine below which a window shows the cycle
        const scalar threshold_;

        //- Second over first half of the window's largest changes, at least
        const scalar decay_;

        //- Factor on the momentum relaxation, and its floor
        const scalar factor_;
        const scalar minRelaxU_;

        //- The damped momentum relaxation factor (0: not damped)
        scalar relaxU_;

        //- The last iteration's change of U (zero: none yet)
        vectorField DU_;

        //- The window's sums
        scalar cosSum_;
        label count_;

        //- Sums of the largest change over the two halves of the window
        scalar firstHalf_;
        scalar secondHalf_;

        //- Windows in a row that showed the cycle
        label inARow_;


public:

    //- Runtime type information
    TypeName("cycleDamping");


    // Constructors

        cycleDamping(const dictionary& simpleDict, const dictionary& resumed);


    // Member Functions

        virtual scalar relaxU(const scalar factor) const
        {
            return relaxU_ > 0 ? relaxU_ : factor;
        }

        virtual void update
        (
            const bool idle,
            const volVectorField& U,
            const volVectorField& U0,
            const scalar dU
        );

        virtual void write(dictionary& state) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace outerDampings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
