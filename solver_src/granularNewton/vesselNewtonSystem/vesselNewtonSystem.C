#include "vesselNewtonSystem.H"
#include "fvc.H"
#include "fixedValueFvPatchFields.H"
#include "newtonFields.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::vesselNewtonSystem::vesselNewtonSystem
(
    const vesselFields& fields,
    const dictionary& dict
)
:
    mesh_(fields.Us.mesh()),
    f_(fields),
    cmpts_(),
    groupNames_({"momentum", "continuity"}),
    Uref_(max(fields.Uref, SMALL)),
    Pref_(SMALL),
    Lmin_(GREAT),
    etaMax_(0),
    forceScale_
    (
        0.5*mag(fields.rhoS.value() - fields.rhoF.value())*mag(fields.g.value())
    ),
    continuityScale_(),
    h2by4_(newtonFields::halfSpacingSqr(mesh_)),
    loadCell_(-1)
{
    // The geometric directions: an axisymmetric wedge has no swirl
    const Vector<label>& geomD = mesh_.geometricD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (geomD[d] == 1)
        {
            cmpts_.append(d);
        }
    }

    const vector span(mesh_.bounds().span());
    for (const label d : cmpts_)
    {
        Lmin_ = min(Lmin_, span[d]);
    }
    const vector gHat(f_.g.value()/max(mag(f_.g.value()), SMALL));
    const scalar H = mag(cmptMultiply(span, gHat));
    Pref_ = max(2*forceScale_*H, SMALL);
    if (!(forceScale_ > 0))
    {
        FatalErrorInFunction
            << "the Newton vessel needs rho_s != rho_f and gravity"
            << exit(FatalError, 2);
    }

    const dictionary stabDict(dict.subOrEmptyDict("stabilisation"));
    etaMax_ = stabDict.getOrDefault<scalar>("etaMax", Pref_*Lmin_/Uref_);
    if (!(etaMax_ > 0))
    {
        FatalIOErrorInFunction(stabDict)
            << "Newton.stabilisation.etaMax must be > 0"
            << exit(FatalIOError, 2);
    }

    continuityScale_ =
        0.5*Uref_*fvc::surfaceSum(mesh_.magSf())().primitiveField();


    // The solid continuity rows sum to zero when the discharge takes out
    // what comes in: one of them (the first cell next to an r_s-imposed
    // face, on the lowest rank that has one) carries the inlet load
    if (f_.inletLoad)
    {
        label local = -1;
        forAll(mesh_.boundary(), patchi)
        {
            if (f_.alphaFixedPatch[patchi] && mesh_.boundary()[patchi].size())
            {
                local = mesh_.boundary()[patchi].faceCells()[0];
                break;
            }
        }
        label owner = local >= 0 ? Pstream::myProcNo() : Pstream::nProcs();
        reduce(owner, minOp<label>());
        if (owner == Pstream::nProcs())
        {
            FatalErrorInFunction
                << "the inlet-load rule needs a patch where alpha.solid is"
                << " imposed" << exit(FatalError, 2);
        }
        loadCell_ = owner == Pstream::myProcNo() ? local : -1;
    }
    else if (f_.dischargePatches.size())
    {
        FatalIOErrorInFunction(dict)
            << "the Newton vessel with a controlled discharge needs"
            << " SIMPLE.inletLoad yes (it sets how much solid the vessel"
            << " holds)" << exit(FatalIOError, 2);
    }

    Info<< "Newton vessel: U_ref = " << Uref_ << " m/s, P_ref = " << Pref_
        << " Pa, stabilisation etaMax = " << etaMax_ << " Pa s" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::vesselNewtonSystem::getState(scalarField& x) const
{
    const label nv = nVar();
    const label nU = cmpts_.size();
    x.setSize(nv*mesh_.nCells());
    forAll(f_.Us, c)
    {
        for (label i = 0; i < nU; ++i)
        {
            x[nv*c + i] = f_.Us[c][cmpts_[i]]/Uref_;
            x[nv*c + nU + i] = f_.Uf[c][cmpts_[i]]/Uref_;
        }
        x[nv*c + 2*nU] = f_.p_rgh[c]/Pref_;
        x[nv*c + 2*nU + 1] = f_.alphaS[c];
    }
}


void Foam::vesselNewtonSystem::setState(const scalarField& x)
{
    const label nv = nVar();
    const label nU = cmpts_.size();
    vectorField& Us = f_.Us.primitiveFieldRef();
    vectorField& Uf = f_.Uf.primitiveFieldRef();
    scalarField& p = f_.p_rgh.primitiveFieldRef();
    scalarField& a = f_.alphaS.primitiveFieldRef();
    forAll(Us, c)
    {
        for (label i = 0; i < nU; ++i)
        {
            Us[c][cmpts_[i]] = Uref_*x[nv*c + i];
            Uf[c][cmpts_[i]] = Uref_*x[nv*c + nU + i];
        }
        p[c] = Pref_*x[nv*c + 2*nU];
        a[c] = x[nv*c + 2*nU + 1];
    }
    setBoundaryRules();
    updateDerived();
}


void Foam::vesselNewtonSystem::setBoundaryRules()
{
    volScalarField& alphaS = f_.alphaS;
    volVectorField& Us = f_.Us;
    volVectorField& Uf = f_.Uf;

    // inletOutlet r_s looks at the sign of the solid's boundary flux
    surfaceScalarField::Boundary& phiSb = f_.phiS.boundaryFieldRef();
    forAll(phiSb, patchi)
    {
        if (!mesh_.boundary()[patchi].coupled())
        {
            phiSb[patchi] =
                Us.boundaryField()[patchi] & mesh_.boundary()[patchi].Sf();
        }
    }
    alphaS.correctBoundaryConditions();
    f_.alphaF = 1 - alphaS;

    // Liquid ports: U = v n/r_f (liquidPorts.H)
    for (const Tuple2<label, scalar>& port : f_.liquidPorts)
    {
        const label patchi = port.first();
        const scalarField rF
        (
            max(1 - alphaS.boundaryField()[patchi], scalar(1e-3))
        );
        Uf.boundaryFieldRef()[patchi] ==
            port.second()*mesh_.boundary()[patchi].nf()/rF;
    }

    // Controlled discharge: the solid in through the other boundaries out
    // through the discharge patches (solidDischarge.H)
    if (f_.dischargePatches.size())
    {
        scalar qIn = 0, aOut = 0;
        forAll(mesh_.boundary(), patchi)
        {
            const fvPatch& fvp = mesh_.boundary()[patchi];
            if (polyPatch::constraintType(fvp.type())) continue;
            if (f_.dischargePatches.found(patchi))
            {
                aOut += gSum(alphaS.boundaryField()[patchi]*fvp.magSf());
            }
            else
            {
                qIn -= gSum
                (
                    alphaS.boundaryField()[patchi]
                   *(Us.boundaryField()[patchi] & fvp.Sf())
                );
            }
        }
        const scalar uOut = max(qIn, scalar(0))/max(aOut, VSMALL);
        for (const label patchi : f_.dischargePatches)
        {
            Us.boundaryFieldRef()[patchi] ==
                uOut*mesh_.boundary()[patchi].nf();
        }
    }

    Us.correctBoundaryConditions();
    Uf.correctBoundaryConditions();
    f_.p_rgh.correctBoundaryConditions();
    forAll(phiSb, patchi)
    {
        if (!mesh_.boundary()[patchi].coupled())
        {
            phiSb[patchi] =
                Us.boundaryField()[patchi] & mesh_.boundary()[patchi].Sf();
        }
    }
}


void Foam::vesselNewtonSystem::updateDerived()
{
    // P from the EOS, except where it is imposed (updateP.H)
    {
        const tmp<volScalarField> tPeos(f_.eos.P(f_.alphaS));
        f_.P.primitiveFieldRef() = tPeos().primitiveField();
        volScalarField::Boundary& Pbf = f_.P.boundaryFieldRef();
        forAll(Pbf, patchi)
        {
            if (!isA<fixedValueFvPatchScalarField>(Pbf[patchi]))
            {
                Pbf[patchi] == tPeos().boundaryField()[patchi];
            }
        }
        f_.P.correctBoundaryConditions();
    }
    f_.Pi = f_.alphaS*f_.P;

    // eta (solidViscosity.H)
    f_.eta = f_.rheology.eta();
    if (f_.etaMin.value() > 0)
    {
        f_.eta.primitiveFieldRef() =
            max(f_.eta.primitiveField(), f_.etaMin.value());
    }
    f_.eta.correctBoundaryConditions();

    f_.K = f_.drag.K(f_.alphaS, f_.Uf, f_.Us);
    f_.p = f_.p_rgh + f_.rhoF*f_.gh;
}


void Foam::vesselNewtonSystem::fluxes
(
    surfaceScalarField& phiS,
    surfaceScalarField& phiF
) const
{
    const surfaceScalarField alphaSf
    (
        fvc::interpolate(f_.alphaS, "interpolate(alpha.solid)")
    );
    const surfaceScalarField alphaFf(1 - alphaSf);
    const surfaceScalarField& magSf = mesh_.magSf();
    const dimensionedScalar drho(f_.rhoS - f_.rhoF);

    // The phases' forces other than drag and stress, per volume
    const volVectorField gradp(fvc::grad(f_.p_rgh));
    const volVectorField forceS
    (
        -f_.alphaS*gradp - fvc::grad(f_.Pi) + f_.alphaS*drho*f_.g
    );
    const volVectorField forceF(-f_.alphaF*gradp);
    const surfaceScalarField snGradp(fvc::snGrad(f_.p_rgh)*magSf);
    const surfaceScalarField forceSfS
    (
        -alphaSf*snGradp - fvc::snGrad(f_.Pi)*magSf
      + alphaSf*drho*(f_.g & mesh_.Sf())
    );
    const surfaceScalarField forceSfF(-alphaFf*snGradp);

    // Weights: 1/A of each phase with the solid viscosity bounded
    const surfaceScalarField Kf(fvc::interpolate(f_.K));
    const dimensionedScalar etaMax("etaMax", dimDynamicViscosity, etaMax_);
    const dimensionedScalar tiny("tiny", dimArea*f_.K.dimensions(), VSMALL);
    const surfaceScalarField DS
    (
        h2by4_
       /(h2by4_*Kf + alphaSf*min(fvc::interpolate(f_.eta), etaMax)
       + tiny)
    );
    const surfaceScalarField DF
    (
        h2by4_
       /(
            h2by4_*(Kf + f_.rhoF*fvc::interpolate(f_.sF))
          + alphaFf*f_.muF
          + tiny
        )
    );

    phiS =
        fvc::flux(f_.Us)
      + DS*(forceSfS - (fvc::interpolate(forceS) & mesh_.Sf()));
    phiF =
        fvc::flux(f_.Uf)
      + DF*(forceSfF - (fvc::interpolate(forceF) & mesh_.Sf()));
}


Foam::scalar Foam::vesselNewtonSystem::loadDeficit() const
{
    scalar sumArea = 0, sumDeficit = 0;
    forAll(mesh_.boundary(), patchi)
    {
        if (!f_.alphaFixedPatch[patchi])
        {
            continue;
        }
        const scalarField& aB = f_.alphaS.boundaryField()[patchi];
        const scalarField& PB = f_.P.boundaryField()[patchi];
        const labelUList& faceCells = mesh_.boundary()[patchi].faceCells();
        const scalarField& area = mesh_.magSf().boundaryField()[patchi];
        forAll(faceCells, facei)
        {
            sumArea += area[facei];
            sumDeficit += area[facei]*(aB[facei]*PB[facei] - f_.Pi[faceCells[facei]]);
        }
    }
    reduce(sumArea, sumOp<scalar>());
    reduce(sumDeficit, sumOp<scalar>());
    return sumArea > 0 ? sumDeficit/sumArea : scalar(0);
}


void Foam::vesselNewtonSystem::residual(scalarField& F)
{
    const label nv = nVar();
    const label nU = cmpts_.size();
    F.setSize(nv*mesh_.nCells());

    const volScalarField& alphaS = f_.alphaS;
    const volScalarField& alphaF = f_.alphaF;
    const volVectorField& Us = f_.Us;
    const volVectorField& Uf = f_.Uf;
    const dimensionedScalar drho(f_.rhoS - f_.rhoF);

    const surfaceScalarField alphaSf
    (
        "alphaSf", fvc::interpolate(alphaS, "interpolate(alpha.solid)")
    );
    const surfaceScalarField alphaFf("alphaFf", 1 - alphaSf);
    const volScalarField alphaEta("alphaEta.solid", alphaS*f_.eta);
    const volScalarField alphaMu("alphaMu.liquid", alphaF*f_.muF);
    const surfaceScalarField alphaRhoPhiS
    (
        "alphaRhoPhi.solid", f_.rhoS*alphaSf*fvc::flux(Us)
    );
    const surfaceScalarField alphaRhoPhiF
    (
        "alphaRhoPhi.liquid", f_.rhoF*alphaFf*fvc::flux(Uf)
    );

    // Momentum of both phases, per volume (UEqns.H's operators; the
    // convection term is granularTwoPhaseFoam's, with its Sp)
    const volVectorField gradp(fvc::grad(f_.p_rgh));
    volVectorField Ms
    (
        fvc::div(alphaRhoPhiS, Us) - fvc::div(alphaRhoPhiS)*Us
      - fvc::laplacian(alphaEta, Us)
      + f_.K*(Us - Uf)
      + alphaS*gradp + fvc::grad(f_.Pi) - alphaS*drho*f_.g
    );
    if (f_.volumeStress)
    {
        Ms -= fvc::div(alphaEta*T(fvc::grad(Us)));
    }
    else if (f_.transposeStress)
    {
        Ms -= fvc::div(alphaEta*dev2(T(fvc::grad(Us))));
    }
    const volVectorField Mf
    (
        fvc::div(alphaRhoPhiF, Uf) - fvc::div(alphaRhoPhiF)*Uf
      - fvc::laplacian(alphaMu, Uf)
      + f_.K*(Uf - Us)
      + f_.rhoF*f_.sF*(Uf - f_.UIn)
      + alphaF*gradp
    );

    // Continuity: solid (upwind r_s, as alphaEqn.H) and mixture (pEqn.H)
    surfaceScalarField phiS("phiS", f_.phiS);
    surfaceScalarField phiF("phiF", f_.phiF);
    fluxes(phiS, phiF);
    const scalarField Cs
    (
        fvc::div(phiS, alphaS, "div(phi.solid,alpha.solid)")()
       .primitiveField()*mesh_.V()
    );
    const scalarField Cm
    (
        (
            fvc::div(alphaSf*phiS + alphaFf*phiF)().primitiveField()
          - f_.sF.primitiveField()
        )*mesh_.V()
    );

    forAll(Ms, c)
    {
        for (label i = 0; i < nU; ++i)
        {
            F[nv*c + i] = Ms[c][cmpts_[i]]/forceScale_;
            F[nv*c + nU + i] = Mf[c][cmpts_[i]]/forceScale_;
        }
        F[nv*c + 2*nU] = Cm[c]/continuityScale_[c];
        F[nv*c + 2*nU + 1] = Cs[c]/continuityScale_[c];
    }

    const scalar deficit = f_.inletLoad ? loadDeficit() : 0;
    if (loadCell_ >= 0)
    {
        F[nv*loadCell_ + 2*nU + 1] = deficit/Pref_;
    }
}


void Foam::vesselNewtonSystem::prepareWrite()
{
    fluxes(f_.phiS, f_.phiF);
}


void Foam::vesselNewtonSystem::setThresholdFloor(const scalar d0)
{
    newtonFields::setThresholdFloor(f_.rheology, f_.eta, d0);
    updateDerived();
}


// ************************************************************************* //
