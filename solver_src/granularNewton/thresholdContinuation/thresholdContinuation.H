/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::thresholdContinuation

Description
    The steady Newton run of a newtonSystem: plain Newton for a problem
    without a threshold; for a regularised (Mohr-Coulomb) rheology a
    continuation in its threshold rate d0, in steps of ln d0 from a
    viscous-enough start down to the case's d0:
      - each step is one Newton solve from the last converged state, or
        from the secant predictor through the last two when that lowers
        the residual; the steps before the case's d0 are converged to the
        looser continuation tolerance, the last to Newton's tolerances;
      - the step in ln d0 is scaled by targetSteps over the Newton steps
        the solve took (within [0.5, maxGrowth]); a failed solve backs off
        to the last converged state and retries with half the step;
      - each converged step is written as a time folder, named by the
        Newton steps taken so far, so a run that fails keeps the last
        converged step on disk.

    Logs, per Newton step, "Time = <Newton steps so far>" and
        Convergence: residual = |F|_2 momentum = .. continuity = ..
            linear = <iterations> (tolerances ..)
    and per continuation step "Threshold continuation: d0 = <d0>"; ends
    with the markers of iterationMarkers.H: CONVERGED (exit 0), NOT
    CONVERGED (the Newton step budget; exit 0), DIVERGED (exit 3) or
    STOPPED (a stop request, looked for after every Newton step: the last
    iterate is written as the time of the Newton steps so far; exit 0).

    Where the steps in ln d0 fall below minStep (the branch turns back, or
    bends too sharply) and continuation.arclength.enabled is set, the branch
    is followed on by pseudoArclength from the last two converged steps;
    each point is written as a time folder, and where it passes the case's
    d0, Newton solves at it. (The channel's branch does not turn.)

    Dictionary (system/fvSolution, Newton):
    \verbatim
        continuation
        {
            d0Start     auto;   // or a rate [1/s]; auto = the system's
                                // viscousThreshold
            initialStep 1;      // in ln d0
            minStep     0.02;   // give up below this step
            tolerance   1e-3;   // every group's max norm, the steps
                                // before the case's d0
            targetSteps 4;      // Newton steps per solve aimed at
            maxGrowth   1.5;    // largest growth of the step
            maxSteps    1000;   // Newton steps in all
            arclength   { enabled no; }  // see pseudoArclength.H
        }
    \endverbatim
\*---------------------------------------------------------------------------*/

#ifndef thresholdContinuation_H
#define thresholdContinuation_H

#include "newtonSolver.H"
#include "pseudoArclength.H"
#include "Time.H"

namespace Foam
{

class thresholdContinuation
{
    Time& runTime_;
    newtonSystem& system_;
    newtonSolver& solver_;
    const dictionary dict_;

    //- Newton steps so far (all solves, failed ones too)
    label steps_;
    label linearIts_;
    label evaluations_;

    //- Time value of the last written step
    scalar lastWritten_;

    //- The time a step is written at: the Newton steps so far, after the
    //  last written time
    scalar stepTime() const
    {
        return max(scalar(steps_), lastWritten_ + 1);
    }

    //- Write the current state as a time folder named by steps_
    void writeStep();

    //- A stop request: controlDict's abort function object (foamgran
    //  run's stop file; the master looks, every rank is told) or the stop
    //  signal (stopAtWriteNowSignal), either of which sets Time's stopAt
    bool stopRequested();

    //- End a run stopped on request: write the last iterate; exit code 0
    int stop();

    //- One Newton solve at the current threshold floor d0 (0: none) from
    //  the system's state, counted and logged
    newtonSolver::result solveAt(const scalar d0);

    //- The log line of one Newton (or corrector) step, which foamgran
    //  run's progress line reads
    void logConvergence
    (
        const scalar fnorm,
        const scalarList& norms,
        const label linearIts
    ) const;

    //- Past a failure of the steps in d0: the branch by pseudo-arclength
    //  from the last two converged steps to the target (or back above
    //  sStart = ln d0Start); the exit code
    int followBranch
    (
        pseudoArclength::lastPoints& points,
        const scalar sTarget,
        const scalar target,
        const scalar sStart,
        const label maxSteps
    );

public:

    thresholdContinuation
    (
        Time& runTime,
        newtonSystem& system,
        newtonSolver& solver,
        const dictionary& newtonDict
    );

    //- Run to the end; the exit code (0, or 3 for DIVERGED)
    int run();
};

} // End namespace Foam

#endif
