/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "cycleDamping.H"
#include "fvMesh.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace outerDampings
{
    defineTypeNameAndDebug(cycleDamping, 0);
    addToRunTimeSelectionTable(outerDamping, cycleDamping, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::outerDampings::cycleDamping::cycleDamping
(
    const dictionary& simpleDict,
    const dictionary& resumed
)
:
    outerDamping(typeName, simpleDict),
    window_(coeffs_.get<label>("window")),
    windows_(coeffs_.getOrDefault<label>("windows", 5)),
    threshold_(coeffs_.getOrDefault<scalar>("threshold", -0.8)),
    decay_(coeffs_.getOrDefault<scalar>("decay", 0.9)),
    factor_(coeffs_.getOrDefault<scalar>("factor", 0.7)),
    minRelaxU_(coeffs_.getOrDefault<scalar>("minRelaxU", 0.3)),
    relaxU_(resumed.getOrDefault<scalar>("cycleRelaxU", 0)),
    DU_(),
    cosSum_(0),
    count_(0),
    firstHalf_(0),
    secondHalf_(0),
    inARow_(0)
{
    if
    (
        window_ < 1 || windows_ < 1 || decay_ <= 0
     || threshold_ <= -1 || threshold_ >= 0
     || factor_ <= 0 || factor_ >= 1
     || minRelaxU_ <= 0 || minRelaxU_ > 1
    )
    {
        FatalIOErrorInFunction(coeffs_)
            << "SIMPLE.cycleDampingCoeffs: window >= 1, windows >= 1,"
            << " decay > 0, -1 < threshold < 0,"
            << " 0 < factor < 1 and 0 < minRelaxU <= 1" << exit(FatalIOError);
    }
    Info<< "Cycle damping: in the last stage, momentum relaxation x "
        << factor_ << " (down to " << minRelaxU_ << ") after "
        << windows_ << " windows of " << window_ << " iterations in"
        << " a row whose successive U_s changes have a mean cosine below "
        << threshold_ << " and do not decay (ratio >= " << decay_
        << ")" << nl << endl;
    if (relaxU_ > 0)
    {
        Info<< "Cycle damping: resumed with momentum relaxation " << relaxU_
            << nl << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::outerDampings::cycleDamping::update
(
    const bool idle,
    const volVectorField& U,
    const volVectorField& U0,
    const scalar dU
)
{
    if (DU_.size() != U.size())
    {
        DU_.setSize(U.size(), Zero);
    }

    if (idle)
    {
        relaxU_ = 0;
        // (a zero last change is no comparison: den = 0 below)
        DU_ = Zero;
        cosSum_ = 0;
        count_ = 0;
        firstHalf_ = 0;
        secondHalf_ = 0;
        inARow_ = 0;
        return;
    }

    const vectorField dUCells(U.primitiveField() - U0.primitiveField());
    const scalar den = Foam::sqrt(gSum(magSqr(dUCells))*gSum(magSqr(DU_)));
    if (den > VSMALL)
    {
        cosSum_ += gSum(dUCells & DU_)/den;
        ++count_;
        (2*count_ <= window_ ? firstHalf_ : secondHalf_) += dU;
    }
    DU_ = dUCells;

    if (count_ >= window_)
    {
        const scalar meanCos = cosSum_/count_;
        // the factor in use: the damped one, or fvSolution's
        const fvMesh& mesh = U.mesh();
        const scalar inUse =
            relaxU_ > 0 ? relaxU_
          : mesh.relaxEquation(U.name())
          ? mesh.equationRelaxationFactor(U.name()) : 1;
        const scalar ratio = secondHalf_/max(firstHalf_, VSMALL);
        const bool cycling = meanCos < threshold_ && ratio >= decay_;
        inARow_ = cycling ? inARow_ + 1 : 0;
        if (inARow_ >= windows_ && inUse > minRelaxU_)
        {
            inARow_ = 0;
            relaxU_ = max(factor_*inUse, minRelaxU_);
            Info<< "Cycle damping: mean cosine of successive U_s changes "
                << meanCos << " (change ratio " << ratio << ") in "
                << windows_ << " windows of " << count_
                << " iterations; momentum relaxation " << inUse
                << " -> " << relaxU_ << endl;
        }
        cosSum_ = 0;
        count_ = 0;
        firstHalf_ = 0;
        secondHalf_ = 0;
    }
}


void Foam::outerDampings::cycleDamping::write(dictionary& state) const
{
    state.set("cycleRelaxU", relaxU_);
}


// ************************************************************************* //
