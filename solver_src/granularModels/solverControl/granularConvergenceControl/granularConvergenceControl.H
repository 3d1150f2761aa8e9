/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::granularConvergenceControl

Description
    The stopping rule of the foamgran solvers, read from SIMPLE.convergence.
    OpenFOAM's normalised residuals say little when the exact answer is
    zero somewhere (a frictionless column has P_rgh = 0), so convergence is
    judged on the change of each watched field over one outer iteration:

        relativeChange(f) = max|f - f_prev|/max|f|
        change(f)         = max|f - f_prev|
        velocityChange(U) = max|U - U_prev|/U_ref

    plus any other measure the solver checks (the per-phase mass imbalance
    and continuity error of granularTwoPhaseFoam). The run has converged
    when every check held for nConverged iterations in a row. Every
    iteration prints one line that foamgran's runner and post parse:

        Convergence: dP = a dU = b (tolerances tP tU)

    The control also holds the divergence guard (NaN, or a speed above
    SIMPLE.divergenceFactor x U_ref: "DIVERGED: ...") and the drift report
    ("Drift over N iterations: P x", every SIMPLE.convergence.driftWindow
    iterations, x = max|P - P N iterations before|/max|P|; reported, not
    tested: a slow mode can pass the per-iteration test while the state
    still moves).

    Usage:
    \verbatim
    granularConvergenceControl convergence
    (
        mesh, simple.dict(), Uref, {{"P", 1e-6}, {"U", 1e-6}}
    );
    convergence.watch(P);
    convergence.watch(U);

    while (simple.loop())
    {
        convergence.storePrevIter();
        // ... equations
        if (convergence.diverged()) return 3;
        convergence.check("dP", convergence.relativeChange(P), "P");
        convergence.check("dU", convergence.velocityChange(U), "U");
        convergence.update();
        if (convergence.converged()) { ...; break; }
    }
    \endverbatim

SourceFiles
    granularConvergenceControl.C

\*---------------------------------------------------------------------------*/

#ifndef granularConvergenceControl_H
#define granularConvergenceControl_H

#include "volFields.H"
#include "Tuple2.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class granularConvergenceControl Declaration
\*---------------------------------------------------------------------------*/

class granularConvergenceControl
{
    // Private Data

        const fvMesh& mesh_;

        //- Velocity scale of the velocity changes and of the divergence bound
        const scalar Uref_;

        //- SIMPLE.divergenceFactor (default 1e3)
        const scalar divergenceFactor_;

        //- Tolerances, in the order the Convergence line prints them
        List<Tuple2<word, scalar>> tolerances_;

        //- Iterations in a row that must pass (default 10)
        const label nConverged_;

        //- Iterations between drift reports (default 1000, 0 = off)
        const label driftWindow_;

        //- Iterations in a row that passed
        label nInside_;

        //- The watched fields and their previous iterates
        UPtrList<const volScalarField> scalars_;
        UPtrList<const volVectorField> vectors_;
        PtrList<volScalarField> prevScalars_;
        PtrList<volVectorField> prevVectors_;

        //- This iteration's checks
        DynamicList<Tuple2<string, scalar>> checks_;
        bool inside_;

        //- P at the last drift report
        autoPtr<volScalarField> driftRef_;


    // Private Member Functions

        scalar maxSpeed() const;

        //- No copy construct
        granularConvergenceControl(const granularConvergenceControl&) = delete;

        //- No copy assignment
        void operator=(const granularConvergenceControl&) = delete;


public:

    // Constructors

        //- Construct from the SIMPLE dictionary, the velocity scale and the
        //  tolerances of SIMPLE.convergence with their defaults
        granularConvergenceControl
        (
            const fvMesh& mesh,
            const dictionary& simpleDict,
            const scalar Uref,
            const List<Tuple2<word, scalar>>& tolerances
        );


    // Member Functions

        // Access

            scalar Uref() const
            {
                return Uref_;
            }

            //- The tolerance of SIMPLE.convergence.<key>
            scalar tolerance(const word& key) const;

            //- Previous iterate of a watched field
            const volScalarField& prevIter(const volScalarField& f) const;
            const volVectorField& prevIter(const volVectorField& U) const;


        // Fields

            //- Watch a field: its previous iterate is kept each iteration
            void watch(const volScalarField& f);
            void watch(const volVectorField& U);

            //- Keep the watched fields as the iteration's start
            void storePrevIter();


        // Changes over the iteration

            //- max|f - f_prev|/max|f|
            scalar relativeChange(const volScalarField& f) const;

            //- max|f - f_prev|
            scalar change(const volScalarField& f) const;

            //- max|U - U_prev|/U_ref
            scalar velocityChange(const volVectorField& U) const;


        // The test

            //- NaN, or a watched speed above divergenceFactor x U_ref: say so
            //  (single-phase form of the DIVERGED line)
            bool diverged() const;

            //- As above, also NaN in the pore pressure p or the solid
            //  fraction alpha (two-phase form, with max|p|)
            bool diverged
            (
                const volScalarField& p,
                const volScalarField& alpha
            ) const;

            //- Every driftWindow iterations: print how far P moved since the
            //  last report
            void drift(const volScalarField& P);

            //- One check of this iteration: |value| < tolerance(key)
            void check(const string& name, const scalar value, const word& key);

            //- Print the iteration's Convergence line and count it as passed
            //  if every check held and the solver allows it (a level not yet
            //  set: not converged); starts the next iteration's checks
            void update(const bool allowed = true);

            //- Every check held for nConverged iterations in a row
            bool converged() const
            {
                return nInside_ >= nConverged_;
            }

            //- Start counting again (a new continuation stage)
            void reset()
            {
                nInside_ = 0;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
