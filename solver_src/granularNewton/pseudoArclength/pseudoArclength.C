#include "pseudoArclength.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::pseudoArclength::pseudoArclength
(
    newtonSystem& system,
    newtonSolver& solver,
    const dictionary& dict
)
:
    system_(system),
    solver_(solver),
    minStep_(dict.getOrDefault<scalar>("minStep", 1e-3)),
    maxStep_(dict.getOrDefault<scalar>("maxStep", 3)),
    maxIterations_(dict.getOrDefault<label>("maxIterations", 20)),
    chordRate_(dict.getOrDefault<scalar>("chordRate", 0.5)),
    growIterations_(dict.getOrDefault<label>("growIterations", 5)),
    maxPoints_(dict.getOrDefault<label>("maxPoints", 2000)),
    debug_(dict.getOrDefault<bool>("debug", false)),
    iterations_(0),
    factorisations_(0),
    folds_()
{
    if
    (
        !(minStep_ > 0) || !(maxStep_ >= minStep_) || maxIterations_ < 1
     || !(chordRate_ > 0 && chordRate_ <= 1) || maxPoints_ < 1
    )
    {
        FatalIOErrorInFunction(dict)
            << "Newton.continuation.arclength: need 0 < minStep <= maxStep,"
            << " maxIterations >= 1, 0 < chordRate <= 1, maxPoints >= 1"
            << exit(FatalIOError, 2);
    }
}


bool Foam::pseudoArclength::enabled(const dictionary& continuationDict)
{
    return continuationDict.subOrEmptyDict("arclength")
       .getOrDefault<bool>("enabled", false);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::pseudoArclength::residualAt
(
    const scalarField& x,
    const scalar s,
    scalarField& F
)
{
    system_.setThresholdFloor(Foam::exp(s));
    system_.setState(x);
    system_.residual(F);
}


Foam::pseudoArclength::outcome Foam::pseudoArclength::follow
(
    lastPoints& points,
    const scalar sTarget,
    const scalar sMax,
    const pointFunction& onPoint,
    const iterationFunction& onIteration
)
{
    // (a trial state may put a cell where F is not finite: a failed
    // attempt, not a trapped exception)
    const newtonSolver::untrappedFpe untrapped;

    scalarField& x1 = points.x1;
    scalar& s1 = points.s1;
    scalarField& x0 = points.x0;
    scalar& s0 = points.s0;

    // Unit secant (vx, vs) of the last two points; its length the first ds
    scalarField vx(x1 - x0);
    scalar vs = s1 - s0;
    scalar ds = Foam::sqrt(dot(vx, vx) + vs*vs);
    vx /= ds;
    vs /= ds;
    ds = min(max(ds, minStep_), maxStep_);
    const scalar h = 1e-5;

    Info<< nl << "Pseudo-arclength continuation from d0 = " << Foam::exp(s1)
        << ", step " << ds << endl;

    outcome result = outcome::pointLimit;
    scalarField F, Ft, Fs, a, b, z, zt;
    for (label point = 0; point < maxPoints_; ++point)
    {
        bool ok = false;
        scalar s = s1;
        label its = 0;
        while (!ok)
        {
            z = x1 + ds*vx;
            s = s1 + ds*vs;
            const scalarField zPred(z);
            const scalar sPred = s;
            residualAt(z, s, F);
            scalar norm = Foam::sqrt(dot(F, F));
            scalar prevNorm = GREAT;
            bool haveLU = false;
            label age = 0;
            for (its = 1; its <= maxIterations_; ++its)
            {
                const scalar c = dot(vx, z - x1) + vs*(s - s1) - ds;
                const scalarList norms(solver_.groupNorms(F));
                if (solver_.converged(norms) && mag(c) < 1e-8*max(ds, 1))
                {
                    ok = true;
                    break;
                }
                if (!std::isfinite(norm))
                {
                    break;
                }
                // dF/ds at (z, s), then the system back at (z, s)
                residualAt(z, s + h, Fs);
                Fs = (Fs - F)/h;
                system_.setThresholdFloor(Foam::exp(s));
                system_.setState(z);
                if (!haveLU || norm > chordRate_*prevNorm)
                {
                    if (haveLU && age == 1 && norm >= prevNorm)
                    {
                        // the step of a fresh LU made it worse
                        break;
                    }
                    solver_.factorJacobian();
                    ++factorisations_;
                    haveLU = true;
                    age = 0;
                }
                // the bordered step: J dz + Fs dss = -F, v.(dz, dss) = -c,
                // by two solves with J at (z, s)
                solver_.linearise(F);
                label lits = solver_.solveJacobian(Fs, b);
                lits += solver_.solveJacobian(-F, a);
                const scalar den = vs - dot(vx, b);
                const scalar dss = (-c - dot(vx, a))/den;
                const scalarField dz(a - dss*b);
                if (debug_)
                {
                    Info<< "    bordered step: ds " << dss << ", |dz| "
                        << Foam::sqrt(dot(dz, dz)) << ", " << lits
                        << " GMRES iterations" << endl;
                }
                ++age;
                ++iterations_;

                // halved until the residual falls
                bool fell = false;
                scalar lambda = 1;
                scalar st = s;
                scalar nt = GREAT;
                for (label k = 0; k < 6; ++k)
                {
                    zt = z + lambda*dz;
                    st = s + lambda*dss;
                    residualAt(zt, st, Ft);
                    nt = Foam::sqrt(dot(Ft, Ft));
                    if (std::isfinite(nt) && nt < norm)
                    {
                        fell = true;
                        break;
                    }
                    lambda *= 0.5;
                }
                if (!fell || mag(st - s1) > 0.5)
                {
                    break;
                }
                z = zt;
                s = st;
                F = Ft;
                prevNorm = norm;
                norm = nt;
                if (onIteration)
                {
                    onIteration(norm, solver_.groupNorms(F));
                }
            }
            if (ok)
            {
                // a point far from its predictor has left the branch
                const scalarField dzp(z - zPred);
                const scalar jump =
                    Foam::sqrt(dot(dzp, dzp) + sqr(s - sPred));
                if (jump > max(2*ds, 1.0))
                {
                    Info<< "Pseudo-arclength: the corrector went " << jump
                        << " from its predictor (step " << ds
                        << "): refused" << endl;
                    ok = false;
                }
            }
            if (!ok && debug_ && F.size())
            {
                // where the residual that did not fall is largest
                const label nv = system_.nVar();
                label worst = 0;
                forAll(F, i)
                {
                    if (mag(F[i]) > mag(F[worst]))
                    {
                        worst = i;
                    }
                }
                Pout<< "    largest |F| " << F[worst] << " in cell "
                    << worst/nv << " at " << system_.mesh().C()[worst/nv]
                    << ", unknown " << worst % nv << endl;
            }
            if (!ok)
            {
                ds *= 0.5;
                Info<< "Pseudo-arclength: corrector failed at d0 = "
                    << Foam::exp(s) << ", step halved to " << ds << endl;
                if (ds < minStep_)
                {
                    result = outcome::failed;
                    break;
                }
            }
        }
        if (!ok)
        {
            break;
        }

        // the new point; the next predictor is its secant
        scalarField sx(z - x1);
        scalar ss = s - s1;
        const scalar len = Foam::sqrt(dot(sx, sx) + ss*ss);
        sx /= len;
        ss /= len;
        if (ss*vs < 0)
        {
            folds_.append(Foam::exp(s1));
            Info<< "Pseudo-arclength: turning point near d0 = "
                << Foam::exp(s1) << " (" << folds_.size() << " so far)"
                << endl;
        }
        vx = sx;
        vs = ss;
        x0 = x1;
        s0 = s1;
        x1 = z;
        s1 = s;
        Info<< "Pseudo-arclength: point at d0 = " << Foam::exp(s1) << " in "
            << its << " iterations, step " << ds << ", dlnd0/dsigma " << vs
            << ", " << factorisations_ << " LUs so far" << endl;
        if (its <= growIterations_)
        {
            ds = min(1.5*ds, maxStep_);
        }
        if (onPoint && !onPoint(s1, its))
        {
            result = outcome::stopped;
            break;
        }
        if (s1 <= sTarget)
        {
            result = outcome::reachedTarget;
            break;
        }
        if (s1 > sMax)
        {
            result = outcome::turnedBack;
            break;
        }
    }

    system_.setThresholdFloor(Foam::exp(s1));
    system_.setState(x1);
    return result;
}


// ************************************************************************* //
