/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "granularConvergenceControl.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularConvergenceControl::granularConvergenceControl
(
    const fvMesh& mesh,
    const dictionary& simpleDict,
    const scalar Uref,
    const List<Tuple2<word, scalar>>& tolerances
)
:
    mesh_(mesh),
    Uref_(Uref),
    divergenceFactor_
    (
        simpleDict.getOrDefault<scalar>("divergenceFactor", 1e3)
    ),
    tolerances_(tolerances),
    nConverged_
    (
        simpleDict.subOrEmptyDict("convergence")
       .getOrDefault<label>("nConverged", 10)
    ),
    driftWindow_
    (
        simpleDict.subOrEmptyDict("convergence")
       .getOrDefault<label>("driftWindow", 1000)
    ),
    nInside_(0),
    inside_(true)
{
    const dictionary convDict(simpleDict.subOrEmptyDict("convergence"));
    for (Tuple2<word, scalar>& tol : tolerances_)
    {
        tol.second() = convDict.getOrDefault<scalar>(tol.first(), tol.second());
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::granularConvergenceControl::maxSpeed() const
{
    scalar Umax = gMax(mag(vectors_[0])().primitiveField());
    for (label i = 1; i < vectors_.size(); ++i)
    {
        Umax = max(Umax, gMax(mag(vectors_[i])().primitiveField()));
    }
    return Umax;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granularConvergenceControl::tolerance(const word& key) const
{
    for (const Tuple2<word, scalar>& tol : tolerances_)
    {
        if (tol.first() == key)
        {
            return tol.second();
        }
    }
    FatalErrorInFunction
        << "no convergence tolerance " << key << exit(FatalError);
    return 0;
}


const Foam::volScalarField& Foam::granularConvergenceControl::prevIter
(
    const volScalarField& f
) const
{
    forAll(scalars_, i)
    {
        if (&scalars_[i] == &f)
        {
            return prevScalars_[i];
        }
    }
    FatalErrorInFunction
        << f.name() << " is not watched" << exit(FatalError);
    return f;
}


const Foam::volVectorField& Foam::granularConvergenceControl::prevIter
(
    const volVectorField& U
) const
{
    forAll(vectors_, i)
    {
        if (&vectors_[i] == &U)
        {
            return prevVectors_[i];
        }
    }
    FatalErrorInFunction
        << U.name() << " is not watched" << exit(FatalError);
    return U;
}


void Foam::granularConvergenceControl::watch(const volScalarField& f)
{
    scalars_.append(&f);
    prevScalars_.append(new volScalarField(f.name() + "Prev", f));
}


void Foam::granularConvergenceControl::watch(const volVectorField& U)
{
    vectors_.append(&U);
    prevVectors_.append(new volVectorField(U.name() + "Prev", U));
}


void Foam::granularConvergenceControl::storePrevIter()
{
    forAll(scalars_, i)
    {
        prevScalars_.set(i, nullptr);
        prevScalars_.set
        (
            i, new volScalarField(scalars_[i].name() + "Prev", scalars_[i])
        );
    }
    forAll(vectors_, i)
    {
        prevVectors_.set(i, nullptr);
        prevVectors_.set
        (
            i, new volVectorField(vectors_[i].name() + "Prev", vectors_[i])
        );
    }
}


Foam::scalar Foam::granularConvergenceControl::relativeChange
(
    const volScalarField& f
) const
{
    return
        gMax(mag(f - prevIter(f))().primitiveField())
       /max(gMax(mag(f)().primitiveField()), VSMALL);
}


Foam::scalar Foam::granularConvergenceControl::change
(
    const volScalarField& f
) const
{
    return gMax(mag(f - prevIter(f))().primitiveField());
}


Foam::scalar Foam::granularConvergenceControl::velocityChange
(
    const volVectorField& U
) const
{
    return gMax(mag(U - prevIter(U))().primitiveField())/Uref_;
}


bool Foam::granularConvergenceControl::diverged() const
{
    const scalar Umax = maxSpeed();
    if (!std::isfinite(Umax) || Umax > divergenceFactor_*Uref_)
    {
        Info<< nl << "DIVERGED: max|U| = " << Umax
            << " m/s exceeds " << divergenceFactor_ << " x the boundary"
            << " speed " << Uref_ << " m/s at iteration "
            << mesh_.time().timeName() << "; last written time kept" << endl;
        return true;
    }
    return false;
}


bool Foam::granularConvergenceControl::diverged
(
    const volScalarField& p,
    const volScalarField& alpha
) const
{
    const scalar Umax = maxSpeed();
    const scalar pMaxAbs = gMax(mag(p)().primitiveField());
    if
    (
        !std::isfinite(Umax) || !std::isfinite(pMaxAbs)
     || !std::isfinite(gSum(alpha.primitiveField()))
     || Umax > divergenceFactor_*Uref_
    )
    {
        Info<< nl << "DIVERGED: max|U| = " << Umax << " m/s (limit "
            << divergenceFactor_ << " x U_ref = " << divergenceFactor_*Uref_
            << "), max|p| = " << pMaxAbs << " Pa at iteration "
            << mesh_.time().timeName() << "; last written time kept" << endl;
        return true;
    }
    return false;
}


void Foam::granularConvergenceControl::drift(const volScalarField& P)
{
    if (driftWindow_ > 0 && mesh_.time().timeIndex() % driftWindow_ == 0)
    {
        if (driftRef_.valid())
        {
            const scalar d =
                gMax(mag(P - driftRef_())().primitiveField())
               /max(gMax(mag(P)().primitiveField()), VSMALL);
            Info<< "Drift over " << driftWindow_ << " iterations: P "
                << d << endl;
        }
        driftRef_.clear();
        driftRef_.reset(new volScalarField(P.name() + "Drift", P));
    }
}


void Foam::granularConvergenceControl::check
(
    const string& name,
    const scalar value,
    const word& key
)
{
    checks_.append(Tuple2<string, scalar>(name, value));
    inside_ = inside_ && mag(value) < tolerance(key);
}


void Foam::granularConvergenceControl::update(const bool allowed)
{
    Info<< "Convergence:";
    for (const Tuple2<string, scalar>& c : checks_)
    {
        Info<< ' ' << c.first().c_str() << " = " << c.second();
    }
    Info<< " (tolerances";
    for (const Tuple2<word, scalar>& tol : tolerances_)
    {
        Info<< ' ' << tol.second();
    }
    Info<< ")" << endl;

    nInside_ = (allowed && inside_) ? nInside_ + 1 : 0;
    checks_.clear();
    inside_ = true;
}


// ************************************************************************* //
