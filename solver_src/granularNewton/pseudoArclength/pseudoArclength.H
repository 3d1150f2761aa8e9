/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::pseudoArclength

Description
    Keller's pseudo-arclength continuation of a newtonSystem's steady branch
    x(s), s = ln d0, towards smaller d0: it passes the turning points
    (folds) where the continuation in d0 alone must stop.

    - Unknowns (x, s) together; the step is a length ds along the branch in
      the scaled unknowns (plain 2-norm: x is scaled to order one by the
      system, s is ln d0);
    - predictor: the last secant (x1 - x0, s1 - s0), normalised;
    - corrector: Newton on F(x, s) = 0 and v.((x, s) - (x1, s1)) = ds,
      the arclength row eliminated by bordering: two solves with the MUMPS
      LU of the coloured Jacobian dF/dx (newtonSolver::factorJacobian),
      dF/ds by a one-sided difference in s, a round of iterative
      refinement; a chord method (the LU is kept while the residual falls
      by at least chordRate per iteration), each update halved until the
      residual falls;
    - step control: a point reached in at most growIterations iterations
      lets the next step grow by 1.5 (up to maxStep); a failed corrector
      halves the step, down to minStep; a point farther than 2 ds from its
      predictor is refused (it jumped to another branch);
    - a sign change of ds/dsigma is logged as a turning point; a branch
      that turns back above the continuation's start ends the run.

    Where the branch passes the target s, the state at the target is
    solved by the caller (Newton at fixed d0 from the interpolation of the
    two points around it).

    Dictionary (Newton.continuation.arclength):
    \verbatim
        arclength
        {
            enabled         yes;    // after the d0 steps fall below minStep
            minStep         1e-3;   // of ds
            maxStep         3;
            maxIterations   20;     // corrector iterations per attempt
            chordRate       0.5;
            growIterations  5;
            maxPoints       2000;
        }
    \endverbatim
\*---------------------------------------------------------------------------*/

#ifndef pseudoArclength_H
#define pseudoArclength_H

#include "newtonSolver.H"
#include <functional>

namespace Foam
{

class pseudoArclength
{
public:

    //- A converged point: (s, corrector iterations); returns false to stop
    typedef std::function<bool(scalar, label)> pointFunction;

    //- A corrector iteration: the max norm of each group, |F|_2
    typedef std::function<void(scalar, const scalarList&)> iterationFunction;

    //- The last two converged points of the branch, s = ln d0: (x1, s1)
    //  the last, (x0, s0) the one before
    struct lastPoints
    {
        scalarField x1;
        scalar s1;
        scalarField x0;
        scalar s0;
    };

    //- How following the branch ended
    enum class outcome { reachedTarget, failed, turnedBack, stopped, pointLimit };

private:

    newtonSystem& system_;
    newtonSolver& solver_;

    scalar minStep_;
    scalar maxStep_;
    label maxIterations_;
    scalar chordRate_;
    label growIterations_;
    label maxPoints_;
    bool debug_;

    //- Corrector iterations and LUs so far
    label iterations_;
    label factorisations_;

    //- Turning points passed (their d0)
    DynamicList<scalar> folds_;

    //- F at (x, s) (sets the threshold floor, then the state)
    void residualAt(const scalarField& x, const scalar s, scalarField& F);

    //- Global dot product
    static scalar dot(const scalarField& a, const scalarField& b)
    {
        return gSum(a*b);
    }

public:

    pseudoArclength
    (
        newtonSystem& system,
        newtonSolver& solver,
        const dictionary& dict
    );

    //- Whether the dictionary asks for it
    static bool enabled(const dictionary& continuationDict);

    //- Follow the branch from its last two points until s falls below
    //  sTarget (or rises above sMax: the branch has turned back to where
    //  the continuation started); on return they are the last two points
    //  (the system is at x1)
    outcome follow
    (
        lastPoints& points,
        const scalar sTarget,
        const scalar sMax,
        const pointFunction& onPoint,
        const iterationFunction& onIteration
    );

    label iterations() const
    {
        return iterations_;
    }

    label factorisations() const
    {
        return factorisations_;
    }

    const DynamicList<scalar>& folds() const
    {
        return folds_;
    }
};

} // End namespace Foam

#endif
