#include "channelNewtonSystem.H"
#include "fvc.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "newtonFields.H"
#include "granularMomentum.H"

// * * * * * * * * * * * * * * * Static functions * * * * * * * * * * * * * //

Foam::scalar Foam::channelNewtonSystem::boundarySpeed(const volVectorField& U)
{
    scalar Uref = SMALL;
    forAll(U.boundaryField(), patchi)
    {
        Uref = max(Uref, gMax(mag(U.boundaryField()[patchi])()));
    }
    return Uref;
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::channelNewtonSystem::channelNewtonSystem
(
    volVectorField& U,
    volScalarField& P_rgh,
    volScalarField& P,
    volScalarField& eta,
    surfaceScalarField& phi,
    granularRheology& rheology,
    const dimensionedScalar& rho,
    const volScalarField& gh,
    const dictionary& newtonDict
)
:
    mesh_(U.mesh()),
    U_(U),
    P_rgh_(P_rgh),
    P_(P),
    eta_(eta),
    phi_(phi),
    rheology_(rheology),
    rho_(rho),
    gh_(gh),
    cmpts_(),
    groupNames_({"momentum", "continuity"}),
    Uref_(boundarySpeed(U)),
    Pref_(max(rho.value()*gMax(gh.primitiveField()), SMALL)),
    Lmin_(GREAT),
    etaMax_("etaMax", dimDynamicViscosity, Zero),
    momentumScale_(),
    continuityScale_(),
    h2by4_(newtonFields::halfSpacingSqr(mesh_))
{
    const Vector<label>& solD = mesh_.solutionD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] == 1)
        {
            cmpts_.append(d);
        }
    }

    // Smallest extent across the solved directions, largest along them
    const vector span(mesh_.bounds().span());
    scalar Lmax = 0;
    for (const label d : cmpts_)
    {
        Lmin_ = min(Lmin_, span[d]);
        Lmax = max(Lmax, span[d]);
    }

    const dictionary stabDict(newtonDict.subOrEmptyDict("stabilisation"));
    etaMax_.value() =
        stabDict.getOrDefault<scalar>("etaMax", Pref_*Lmin_/Uref_);
    if (!(etaMax_.value() > 0))
    {
        FatalIOErrorInFunction(stabDict)
            << "Newton.stabilisation.etaMax must be > 0"
            << exit(FatalIOError, 2);
    }

    // Row scales: a cell's weight; U_ref through half its surface
    momentumScale_ = (Pref_/Lmax)*mesh_.V();
    continuityScale_ =
        0.5*Uref_*fvc::surfaceSum(mesh_.magSf())().primitiveField();


    Info<< "Newton channel: U_ref = " << Uref_ << " m/s, P_ref = " << Pref_
        << " Pa, stabilisation etaMax = " << etaMax_.value() << " Pa s"
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::channelNewtonSystem::getState(scalarField& x) const
{
    const label nv = nVar();
    const label nU = cmpts_.size();
    x.setSize(nv*mesh_.nCells());
    forAll(U_, c)
    {
        for (label i = 0; i < nU; ++i)
        {
            x[nv*c + i] = U_[c][cmpts_[i]]/Uref_;
        }
        x[nv*c + nU] = P_rgh_[c]/Pref_;
    }
}


void Foam::channelNewtonSystem::setState(const scalarField& x)
{
    const label nv = nVar();
    const label nU = cmpts_.size();
    vectorField& Ui = U_.primitiveFieldRef();
    scalarField& Pi = P_rgh_.primitiveFieldRef();
    forAll(Ui, c)
    {
        for (label i = 0; i < nU; ++i)
        {
            Ui[c][cmpts_[i]] = Uref_*x[nv*c + i];
        }
        Pi[c] = Pref_*x[nv*c + nU];
    }
    U_.correctBoundaryConditions();
    P_rgh_.correctBoundaryConditions();
    updateDerived();
}


void Foam::channelNewtonSystem::updateDerived()
{
    P_ = P_rgh_ + rho_*gh_;
    eta_ = rheology_.eta();
    eta_.correctBoundaryConditions();
}


Foam::tmp<Foam::surfaceScalarField>
Foam::channelNewtonSystem::massFlux() const
{
    const volVectorField gradP(fvc::grad(P_rgh_));
    const surfaceScalarField etaf(fvc::interpolate(eta_));
    // (eta vanishes where P <= 0: the weight stays finite there too)
    const dimensionedScalar etaMin(1e-12*etaMax_);
    const surfaceScalarField D
    (
        h2by4_*(1.0/max(etaf, etaMin) + 1.0/etaMax_)
    );
    return
        fvc::flux(U_)
      - D*
        (
            fvc::snGrad(P_rgh_)*mesh_.magSf()
          - (fvc::interpolate(gradP) & mesh_.Sf())
        );
}


void Foam::channelNewtonSystem::residual(scalarField& F)
{
    const label nv = nVar();
    const label nU = cmpts_.size();
    F.setSize(nv*mesh_.nCells());

    // Momentum: UEqn.H's operators with phi = U_f.S_f (inertia is
    // negligible at these speeds; the convective flux needs no pressure
    // stabilisation)
    const surfaceScalarField rhoPhi("rhoPhi", rho_*fvc::flux(U_));
    fvVectorMatrix UEqn(granularMomentum(rhoPhi, U_, eta_));
    // (UEqn & U) is the operator applied to U per unit volume, processor
    // patches included (fvMatrix::residual() counts their coefficients
    // twice in v1912: addBoundarySource with couples and the interfaces)
    const vectorField Ru
    (
        mesh_.V()
       *(
            fvc::grad(P_rgh_)().primitiveField()
          + (UEqn & U_)().primitiveField()
        )
    );

    // Continuity: net stabilised outflow of each cell
    const scalarField Rc
    (
        fvc::div(massFlux())().primitiveField()*mesh_.V()
    );

    forAll(Ru, c)
    {
        for (label i = 0; i < nU; ++i)
        {
            F[nv*c + i] = Ru[c][cmpts_[i]]/momentumScale_[c];
        }
        F[nv*c + nU] = Rc[c]/continuityScale_[c];
    }
}


void Foam::channelNewtonSystem::prepareWrite()
{
    phi_ = massFlux();
}


void Foam::channelNewtonSystem::setThresholdFloor(const scalar d0)
{
    newtonFields::setThresholdFloor(rheology_, eta_, d0);
}


// ************************************************************************* //
