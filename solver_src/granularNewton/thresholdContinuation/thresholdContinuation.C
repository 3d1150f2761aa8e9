#include "thresholdContinuation.H"
#include "iterationMarkers.H"
#include "clockTime.H"
#include "pseudoArclength.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::thresholdContinuation::thresholdContinuation
(
    Time& runTime,
    newtonSystem& system,
    newtonSolver& solver,
    const dictionary& newtonDict
)
:
    runTime_(runTime),
    system_(system),
    solver_(solver),
    dict_(newtonDict.subOrEmptyDict("continuation")),
    steps_(0),
    linearIts_(0),
    evaluations_(0),
    lastWritten_(runTime.value())
{
    // Newton steps go on from the time started from
    steps_ = label(runTime.value() + 0.5);

    solver_.setStopCheck([this]() { return stopRequested(); });
    solver_.setMonitor
    (
        [this]
        (
            label it, scalar fnorm, const scalarList& norms, label lits
        )
        {
            if (it > 0)
            {
                Info<< "Time = " << steps_ + it << nl;
            }
            logConvergence(fnorm, norms, lits);
        }
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::thresholdContinuation::logConvergence
(
    const scalar fnorm,
    const scalarList& norms,
    const label linearIts
) const
{
    Info<< "Convergence: residual = " << fnorm;
    forAll(norms, g)
    {
        Info<< ' ' << system_.groupNames()[g] << " = " << norms[g];
    }
    Info<< " linear = " << linearIts << endl;
}


Foam::newtonSolver::result Foam::thresholdContinuation::solveAt
(
    const scalar d0
)
{
    if (d0 > 0)
    {
        Info<< nl << "Threshold continuation: d0 = " << d0 << endl;
    }
    const newtonSolver::result res = solver_.solve();
    steps_ += res.iterations;
    linearIts_ += res.linearIterations;
    evaluations_ += res.residualEvaluations;
    Info<< "Newton: " << (res.converged ? "converged" : "failed")
        << " in " << res.iterations << " steps (" << res.reason.c_str()
        << "), " << res.linearIterations << " linear iterations, "
        << res.residualEvaluations << " residual evaluations; "
        << steps_ << " Newton steps in all" << nl;
    runTime_.printExecutionTime(Info);
    return res;
}


void Foam::thresholdContinuation::writeStep()
{
    const scalar t = stepTime();
    runTime_.setTime(t, label(t));
    system_.prepareWrite();
    runTime_.writeNow();
    lastWritten_ = t;
}


bool Foam::thresholdContinuation::stopRequested()
{
    runTime_.functionObjects().execute();
    const Time::stopAtControls at = runTime_.stopAt();
    const bool stop =
        at == Time::saWriteNow || at == Time::saNoWriteNow
     || at == Time::saNextWrite;
    return returnReduce(stop, orOp<bool>());
}


int Foam::thresholdContinuation::stop()
{
    const scalar t = stepTime();
    runTime_.setTime(t, label(t));
    system_.prepareWrite();
    granularIteration::stopped(runTime_);
    // (the abort function object removes its stop file)
    runTime_.functionObjects().end();
    return 0;
}


int Foam::thresholdContinuation::followBranch
(
    pseudoArclength::lastPoints& points,
    const scalar sTarget,
    const scalar target,
    const scalar sStart,
    const label maxSteps
)
{
    pseudoArclength branch(system_, solver_, dict_.subOrEmptyDict("arclength"));
    const scalarField& x1 = points.x1;
    const scalarField& x0 = points.x0;
    const scalar& s1 = points.s1;
    const scalar& s0 = points.s0;
    bool stopRequest = false;
    const pseudoArclength::outcome how = branch.follow
    (
        points, sTarget, sStart,
        [&](scalar, label)
        {
            writeStep();
            stopRequest = stopRequested();
            return !stopRequest && steps_ < maxSteps;
        },
        [&](scalar fnorm, const scalarList& norms)
        {
            ++steps_;
            Info<< "Time = " << steps_ << nl;
            logConvergence(fnorm, norms, 1);
        }
    );
    Info<< "Pseudo-arclength: " << branch.iterations() << " corrector"
        << " iterations, " << branch.factorisations() << " LUs, "
        << branch.folds().size() << " turning points" << endl;
    runTime_.printExecutionTime(Info);

    if (stopRequest)
    {
        return stop();
    }
    if (how == pseudoArclength::outcome::reachedTarget)
    {
        // Newton at the target from the interpolation of the two points
        // around it, else from the nearer one
        const scalar w = (sTarget - s0)/(s1 - s0);
        const scalarField interpolated(x0 + w*(x1 - x0));
        const scalarField& nearer = (w < 0.5 ? x0 : x1);
        system_.setThresholdFloor(target);
        solver_.setLooseTolerance(0);
        solver_.checkStall(false);
        for (const scalarField* start : {&interpolated, &nearer})
        {
            system_.setState(*start);
            const newtonSolver::result res = solveAt(target);
            if (res.stopped)
            {
                return stop();
            }
            if (res.converged)
            {
                writeStep();
                granularIteration::converged(runTime_);
                return 0;
            }
        }
        system_.setThresholdFloor(Foam::exp(s1));
        system_.setState(x1);
        Info<< nl << "DIVERGED: the branch passed d0 = " << target
            << " but Newton did not converge at it; last point d0 = "
            << Foam::exp(s1) << " kept at time " << lastWritten_ << endl;
        return 3;
    }
    runTime_.setTime(lastWritten_, label(lastWritten_));
    if (how == pseudoArclength::outcome::turnedBack)
    {
        Info<< nl << "DIVERGED: the branch turned back above the"
            << " continuation's start (d0 = " << Foam::exp(s1) << ") after "
            << branch.folds().size() << " turning points; last point kept"
            << " at time " << lastWritten_ << endl;
        return 3;
    }
    if (how == pseudoArclength::outcome::failed)
    {
        Info<< nl << "DIVERGED: the pseudo-arclength corrector failed below"
            << " its smallest step; last point d0 = " << Foam::exp(s1)
            << " kept at time " << lastWritten_ << endl;
        return 3;
    }
    Info<< nl << "NOT CONVERGED: the branch was followed to d0 = "
        << Foam::exp(s1) << " (target " << target << ") within the step"
        << " limit; last point kept at time " << lastWritten_ << nl << endl;
    return 0;
}


int Foam::thresholdContinuation::run()
{
    const scalar target = system_.threshold();
    const label maxSteps(dict_.getOrDefault<label>("maxSteps", 1000));


    if (!(target > 0))
    {
        // Plain Newton (nothing to back off to)
        solver_.checkStall(false);
        const newtonSolver::result res = solveAt(0);
        if (res.stopped)
        {
            return stop();
        }
        runTime_.setTime(stepTime(), steps_);
        if (res.converged)
        {
            system_.prepareWrite();
            granularIteration::converged(runTime_);
            Info<< "Newton steps " << steps_ << ", linear iterations "
                << linearIts_ << endl;
            return 0;
        }
        Info<< nl << "DIVERGED: Newton failed (" << res.reason.c_str()
            << ") after " << res.iterations << " steps; last written time"
            << " kept" << endl;
        return 3;
    }

    const word startWord
    (
        dict_.found("d0Start") && dict_.lookup("d0Start")[0].isWord()
      ? dict_.get<word>("d0Start")
      : word("value")
    );
    scalar d0Start = system_.viscousThreshold();
    if (startWord == "value")
    {
        d0Start = dict_.getOrDefault<scalar>("d0Start", d0Start);
    }
    else if (startWord != "auto")
    {
        FatalIOErrorInFunction(dict_)
            << "Newton.continuation.d0Start must be auto or a rate in 1/s,"
            << " not " << startWord << exit(FatalIOError, 2);
    }
    d0Start = max(d0Start, target);
    const scalar initialStep
    (
        dict_.getOrDefault<scalar>("initialStep", 1.0)
    );
    const scalar minStep(dict_.getOrDefault<scalar>("minStep", 0.02));
    // the steps before the target need not be converged as tightly as the
    // target: only well enough to start the next one from
    const scalar looseTol(dict_.getOrDefault<scalar>("tolerance", 1e-3));
    const scalar targetSteps
    (
        dict_.getOrDefault<scalar>("targetSteps", 4)
    );
    const scalar maxGrowth(dict_.getOrDefault<scalar>("maxGrowth", 1.5));
    if
    (
        !(initialStep > 0) || !(minStep > 0) || looseTol < 0
     || !(targetSteps > 0) || !(maxGrowth >= 1)
    )
    {
        FatalIOErrorInFunction(dict_)
            << "Newton.continuation: initialStep, minStep and targetSteps"
            << " must be > 0, tolerance >= 0, maxGrowth >= 1"
            << exit(FatalIOError, 2);
    }

    const bool arclength = pseudoArclength::enabled(dict_);

    Info<< "Newton continuation in ln d0 from " << d0Start << " to "
        << target << " 1/s"
        << (arclength ? ", by arclength where the steps in d0 fail" : "")
        << endl;

    const scalar lnTarget = Foam::log(target);
    scalar lnDone = GREAT;          // ln d0 of the last converged step
    scalar lnBefore = GREAT;        // and of the one before
    scalar lnNext = Foam::log(d0Start);
    scalar step = initialStep;
    scalarField saved;              // state of the last converged step
    scalarField savedBefore;        // and of the one before
    label nSolves = 0;
    scalarField initial;            // the fields started from
    system_.getState(initial);
    label startRetries = 0;
    bool lastConverged = true;

    while (true)
    {
        const scalar d0 = (lnNext <= lnTarget) ? target : Foam::exp(lnNext);
        system_.setThresholdFloor(d0);
        if (savedBefore.size())
        {
            // secant predictor along the branch x(ln d0), extrapolating no
            // further than the last step; kept only if it lowers the
            // residual of the last converged state (it can overshoot into
            // P <= 0, where the stabilisation's weight blows up)
            scalarField F;
            solver_.evaluate(F);
            const scalar r0 = sqrt(gSumSqr(F));
            const scalar s =
                min((Foam::log(d0) - lnDone)/(lnDone - lnBefore), 1.0);
            system_.setState(saved + s*(saved - savedBefore));
            solver_.evaluate(F);
            const scalar r1 = sqrt(gSumSqr(F));
            if (!(r1 < r0))
            {
                Info<< "Newton continuation: secant predictor residual "
                    << r1 << " > " << r0 << ", not used" << endl;
                system_.setState(saved);
            }
        }
        solver_.setLooseTolerance(d0 == target ? 0 : looseTol);
        // the stall test cuts a crawling solve short, but a retry after a
        // failure runs to maxIter: near a hard d0 even small steps crawl
        // at first and then converge (192x576 at d0 ~ 3e-3)
        solver_.checkStall(saved.empty() || lastConverged);
        const newtonSolver::result res = solveAt(d0);
        ++nSolves;
        if (res.stopped)
        {
            return stop();
        }
        lastConverged = res.converged;

        if (res.converged)
        {
            if (saved.size())
            {
                savedBefore = saved;
                lnBefore = lnDone;
            }
            system_.getState(saved);
            lnDone = Foam::log(d0);
            writeStep();
            if (d0 == target)
            {
                Info<< "Newton continuation: " << nSolves << " solves, "
                    << steps_ << " Newton steps, " << linearIts_
                    << " linear iterations, " << evaluations_
                    << " residual evaluations" << endl;
                granularIteration::converged(runTime_);
                return 0;
            }
            // aim at targetSteps Newton steps per solve
            step *=
                min
                (
                    max(targetSteps/max(res.iterations, 1), 0.5),
                    maxGrowth
                );
            lnNext = max(lnDone - step, lnTarget);
        }
        else
        {
            if (saved.empty())
            {
                if (startRetries < 3)
                {
                    // not viscous enough for Newton from the initial
                    // fields: start again ten times higher
                    ++startRetries;
                    system_.setState(initial);
                    lnNext = Foam::log(d0) + Foam::log(10.0);
                    Info<< "Newton continuation: restarting from the"
                        << " initial fields at d0 = " << Foam::exp(lnNext)
                        << endl;
                    continue;
                }
                Info<< nl << "DIVERGED: Newton failed at the continuation's"
                    << " start d0 = " << d0 << " (" << res.reason.c_str()
                    << "); nothing written" << endl;
                return 3;
            }
            system_.setState(saved);
            if (res.stalled && 0.5*step < minStep)
            {
                // cut short by the stall test: the same step once more,
                // to maxIter (a failure gives up only after a full solve)
                Info<< "Newton continuation: retrying d0 = " << d0
                    << " without the stall test" << endl;
                continue;
            }
            step *= 0.5;
            if (step < minStep && savedBefore.size() && arclength)
            {
                // the branch turns (or bends too sharply for steps in d0):
                // follow it by its arclength from the last two points
                pseudoArclength::lastPoints points
                {
                    saved, lnDone, savedBefore, lnBefore
                };
                return followBranch
                (
                    points, lnTarget, target, Foam::log(d0Start), maxSteps
                );
            }
            if (step < minStep)
            {
                Info<< nl << "DIVERGED: Newton failed at d0 = " << d0
                    << " (" << res.reason.c_str() << ") with the step in"
                    << " ln d0 down to " << step << "; last converged"
                    << " continuation step d0 = " << Foam::exp(lnDone)
                    << " kept at time " << lastWritten_ << endl;
                return 3;
            }
            lnNext = max(lnDone - step, lnTarget);
            Info<< "Newton continuation: backing off to d0 = "
                << Foam::exp(lnDone) << ", step in ln d0 " << step << endl;
        }

        if (steps_ >= maxSteps)
        {
            runTime_.setTime(lastWritten_, label(lastWritten_));
            Info<< nl << "NOT CONVERGED: Newton step limit " << maxSteps
                << " reached at d0 = " << Foam::exp(lnDone) << " (target "
                << target << "); last converged continuation step kept at"
                << " time " << lastWritten_ << nl << endl;
            return 0;
        }
    }
}


// ************************************************************************* //
