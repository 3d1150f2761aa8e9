/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "anderson.H"
#include "scalarMatrices.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace outerAccelerators
{
    defineTypeNameAndDebug(anderson, 0);
    addToRunTimeSelectionTable(outerAccelerator, anderson, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::outerAccelerators::anderson::anderson
(
    const dictionary& simpleDict,
    outerState& state
)
:
    outerAccelerator(typeName, simpleDict, state),
    depth_(coeffs_.getOrDefault<label>("depth", 5)),
    after_(coeffs_.getOrDefault<label>("after", 0)),
    stageIterations_(0)
{
    if (depth_ < 1 || after_ < 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "SIMPLE.andersonCoeffs: depth must be >= 1 and after >= 0,"
            << " not " << depth_ << " and " << after_ << exit(FatalIOError);
    }
    Info<< "Anderson mixing: depth " << depth_ << ", once a stage"
        << " has run " << after_ << " iterations" << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::outerAccelerators::anderson::update(const bool newStage)
{
    if (newStage)
    {
        // a new continuation stage: a new fixed point
        history_.clear();
        stageIterations_ = 0;
        return false;
    }
    return ++stageIterations_ > after_;
}


void Foam::outerAccelerators::anderson::accelerate(scalarField&& change)
{
    // Keep this iterate
    {
        std::unique_ptr<iterate> it(new iterate);
        for (const volVectorField& U : state_.vectors)
        {
            it->vectors.append(new volVectorField(U.name() + "Anderson", U));
        }
        for (const surfaceScalarField& phi : state_.fluxes)
        {
            it->fluxes.append
            (
                new surfaceScalarField(phi.name() + "Anderson", phi)
            );
        }
        for (const volScalarField& f : state_.scalars)
        {
            it->scalars.append(new volScalarField(f.name() + "Anderson", f));
        }
        for (const volScalarField& f : state_.positives)
        {
            it->positives.append
            (
                new volScalarField(f.name() + "Anderson", f)
            );
        }
        it->f = std::move(change);
        history_.push_back(std::move(it));
    }
    if (label(history_.size()) > depth_ + 1)
    {
        history_.pop_front();
    }
    const label m = history_.size() - 1;

    // Least |f_k - sum_j c_j (f_k - f_j)| over the older iterates j: normal
    // equations, with a small Tikhonov term for near-dependent columns.
    // Weights of the end states: a_j = c_j, a_k = 1 - sum c_j.
    scalarField a(m + 1, Zero);
    a[m] = 1;
    if (m > 0)
    {
        const scalarField& fk = history_.back()->f;
        List<scalarField> d(m);
        for (label j = 0; j < m; ++j)
        {
            d[j] = fk - history_[j]->f;
        }
        scalarSquareMatrix A(m, Zero);
        scalarField c(m, Zero);
        scalar trace = 0;
        for (label j = 0; j < m; ++j)
        {
            for (label l = j; l < m; ++l)
            {
                A(j, l) = gSumProd(d[j], d[l]);
                A(l, j) = A(j, l);
            }
            c[j] = gSumProd(d[j], fk);
            trace += A(j, j);
        }
        for (label j = 0; j < m; ++j)
        {
            A(j, j) += 1e-10*trace/m + VSMALL;
        }
        LUsolve(A, c);
        for (label j = 0; j < m; ++j)
        {
            a[j] = c[j];
            a[m] -= c[j];
        }
    }

    // Mix: the linear fields as they are, the positive ones within each
    // cell's range over the history
    forAll(state_.vectors, fieldi)
    {
        volVectorField& U = state_.vectors[fieldi];
        U.primitiveFieldRef() = Zero;
        forAll(history_, i)
        {
            U.primitiveFieldRef() +=
                a[i]*history_[i]->vectors[fieldi].primitiveField();
        }
    }
    forAll(state_.fluxes, fieldi)
    {
        surfaceScalarField& phi = state_.fluxes[fieldi];
        phi *= scalar(0);
        forAll(history_, i)
        {
            phi += a[i]*history_[i]->fluxes[fieldi];
        }
    }
    forAll(state_.scalars, fieldi)
    {
        volScalarField& f = state_.scalars[fieldi];
        f.primitiveFieldRef() = 0;
        forAll(history_, i)
        {
            f.primitiveFieldRef() +=
                a[i]*history_[i]->scalars[fieldi].primitiveField();
        }
    }
    forAll(state_.positives, fieldi)
    {
        volScalarField& f = state_.positives[fieldi];
        const label n = f.size();
        scalarField mix(n, 0), lo(n, GREAT), hi(n, -GREAT);
        forAll(history_, i)
        {
            const scalarField& fi = history_[i]->positives[fieldi];
            mix += a[i]*fi;
            lo = min(lo, fi);
            hi = max(hi, fi);
        }
        f.primitiveFieldRef() = max(min(mix, hi), lo);
    }
}


// ************************************************************************* //
