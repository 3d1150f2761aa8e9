#include "vesselNewtonSystem.H"
#include "fvc.H"
#include "vesselRules.H"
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
    loadCell_(-1),
    nonOrthogonal_(false),
    compactSchemes_(true)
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

    // Non-orthogonal faces (internal and coupled): the corrected
    // Laplacian's correction vectors, which multiply the interpolated cell
    // gradient (tan of the non-orthogonality)
    {
        const surfaceVectorField& corr = mesh_.nonOrthCorrectionVectors();
        scalar maxCorr = 0;
        if (corr.size())
        {
            maxCorr = max(mag(corr.primitiveField()));
        }
        forAll(mesh_.boundary(), patchi)
        {
            const fvsPatchVectorField& pc = corr.boundaryField()[patchi];
            if (mesh_.boundary()[patchi].coupled() && pc.size())
            {
                maxCorr = max(maxCorr, max(mag(pc)));
            }
        }
        reduce(maxCorr, maxOp<scalar>());
        nonOrthogonal_ = maxCorr > 1e-10;
    }

    // The table of couplingLayers holds for schemes that reach one layer
    // (upwind or linear): with another (linearUpwind, limitedLinear, ...)
    // the Jacobian's pattern is the whole stencil
    {
        const wordHashSet compact({"bounded", "Gauss", "upwind", "linear"});
        auto isCompact = [&compact](ITstream& is)
        {
            for (const token& t : is)
            {
                if (!t.isWord() || !compact.found(t.wordToken()))
                {
                    return false;
                }
            }
            return true;
        };
        compactSchemes_ =
            isCompact(mesh_.divScheme("div(alphaRhoPhi.liquid,U.liquid)"))
         && isCompact(mesh_.divScheme("div(alphaRhoPhi.solid,U.solid)"))
         && isCompact(mesh_.interpolationScheme("interpolate(alpha.solid)"))
         && isCompact(mesh_.interpolationScheme("default"));
        if (!compactSchemes_)
        {
            Info<< "Newton vessel: a convection or interpolation scheme"
                << " other than upwind or linear: the Jacobian's pattern is"
                << " the whole two-layer stencil" << endl;
        }
    }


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
    // The solid's boundary flux: what inletOutlet r_s looks at (its sign)
    // and the discharge counts
    surfaceScalarField::Boundary& phiSb = f_.phiS.boundaryFieldRef();
    auto setBoundaryFlux = [&]()
    {
        forAll(phiSb, patchi)
        {
            if (!mesh_.boundary()[patchi].coupled())
            {
                phiSb[patchi] =
                    f_.Us.boundaryField()[patchi]
                  & mesh_.boundary()[patchi].Sf();
            }
        }
    };

    setBoundaryFlux();
    f_.alphaS.correctBoundaryConditions();
    f_.alphaF = 1 - f_.alphaS;
    vesselRules::setLiquidPorts(f_.liquidPorts, f_.alphaS, f_.Uf);
    vesselRules::setSolidDischarge
    (
        f_.dischargePatches, f_.alphaS, f_.phiS, f_.Us
    );
    f_.Us.correctBoundaryConditions();
    f_.Uf.correctBoundaryConditions();
    f_.p_rgh.correctBoundaryConditions();
    setBoundaryFlux();
}


void Foam::vesselNewtonSystem::updateDerived()
{
    vesselRules::updateSolidPressure(f_.eos, f_.alphaS, f_.P);
    f_.Pi = f_.alphaS*f_.P;
    vesselRules::updateSolidViscosity(f_.rheology, f_.etaMin, f_.eta);
    f_.K = f_.drag.K(f_.alphaS, f_.Uf, f_.Us);
    f_.p = f_.p_rgh + f_.rhoF*f_.gh;
}


Foam::label Foam::vesselNewtonSystem::couplingLayers
(
    const label rowVar,
    const label colVar,
    const bool nearBoundary
) const
{
    // The cell's unknowns: U.solid, U.liquid (the geometric components),
    // p_rgh, alpha.solid
    if (!compactSchemes_)
    {
        return stencilLayers();
    }
    const label nU = cmpts_.size();
    enum kind { solid, liquid, field };
    auto kindOf = [nU](const label k)
    {
        return k < nU ? solid : k < 2*nU ? liquid : field;
    };
    const kind row = kindOf(rowVar);
    const kind col = kindOf(colVar);

    if (row == field)
    {
        // continuity: the momentum interpolation's cell forces and solid
        // viscosity; the liquid only through its flux and the drag
        return col == liquid ? 1 : 2;
    }
    if (col == field)
    {
        // pressure and bed stress: Gauss gradients
        return nearBoundary ? 2 : 1;
    }
    if (row != col)
    {
        // the drag
        return 0;
    }
    return row == solid || nonOrthogonal_ ? 2 : 1;
}


Foam::boolList Foam::vesselNewtonSystem::porePressurePatches() const
{
    // Wherever p_rgh is not fixed: where the velocities are (inlet, walls,
    // ports)
    boolList onPatch(mesh_.boundary().size());
    forAll(onPatch, patchi)
    {
        onPatch[patchi] = !f_.p_rgh.boundaryField()[patchi].fixesValue();
    }
    return onPatch;
}


Foam::boolList Foam::vesselNewtonSystem::bedStressPatches() const
{
    // Wherever the solid velocity is fixed: the inlet, the walls and ports,
    // the controlled discharge. The inlet too: its load is a rule on the
    // inflow cells' r_s P (inflowLoadDeficit), so the face value there is
    // extrapolated from those cells; the load as the face value halved the
    // top row's gradient and brought back case 2's velocity mode (78 mm/s)
    boolList onPatch(mesh_.boundary().size());
    forAll(onPatch, patchi)
    {
        onPatch[patchi] = f_.Us.boundaryField()[patchi].fixesValue();
    }
    return onPatch;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::vesselNewtonSystem::faceSolidFraction() const
{
    return fvc::interpolate(f_.alphaS, "interpolate(alpha.solid)");
}


Foam::tmp<Foam::volVectorField> Foam::vesselNewtonSystem::solidForce
(
    const volVectorField& gradp,
    const volVectorField& gradPi
) const
{
    return -f_.alphaS*gradp - gradPi + f_.alphaS*(f_.rhoS - f_.rhoF)*f_.g;
}


Foam::tmp<Foam::volVectorField>
Foam::vesselNewtonSystem::liquidForce(const volVectorField& gradp) const
{
    return -f_.alphaF*gradp;
}


void Foam::vesselNewtonSystem::fluxes
(
    const surfaceScalarField& alphaSf,
    const volVectorField& forceS,
    const volVectorField& forceF,
    surfaceScalarField& phiS,
    surfaceScalarField& phiF
) const
{
    const surfaceScalarField alphaFf(1 - alphaSf);
    const surfaceScalarField& magSf = mesh_.magSf();

    // The same forces at the faces, from snGrad
    const surfaceScalarField snGradp(fvc::snGrad(f_.p_rgh)*magSf);
    const surfaceScalarField forceSfS
    (
        -alphaSf*snGradp - fvc::snGrad(f_.Pi)*magSf
      + alphaSf*(f_.rhoS - f_.rhoF)*(f_.g & mesh_.Sf())
    );
    const surfaceScalarField forceSfF(-alphaFf*snGradp);

    // Weights: 1/A of each phase with the solid viscosity bounded, as
    // 1/(1/eta_f + 1/etaMax): smooth, where min(eta_f, etaMax) puts a
    // corner into F at every face whose eta_f crosses etaMax (case 3's
    // plug near d0 = 5e-4 on 36x82)
    const surfaceScalarField Kf(fvc::interpolate(f_.K));
    const dimensionedScalar etaMax("etaMax", dimDynamicViscosity, etaMax_);
    const dimensionedScalar tiny("tiny", dimArea*f_.K.dimensions(), VSMALL);
    const surfaceScalarField etaf(fvc::interpolate(f_.eta));
    const surfaceScalarField DS
    (
        h2by4_
       /(h2by4_*Kf + alphaSf*etaf*etaMax/(etaf + etaMax) + tiny)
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


void Foam::vesselNewtonSystem::residual(scalarField& F)
{
    const label nv = nVar();
    const label nU = cmpts_.size();
    F.setSize(nv*mesh_.nCells());

    const volScalarField& alphaS = f_.alphaS;
    const volScalarField& alphaF = f_.alphaF;
    const volVectorField& Us = f_.Us;
    const volVectorField& Uf = f_.Uf;

    const surfaceScalarField alphaSf("alphaSf", faceSolidFraction());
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
    // (the force terms are summed in this order, not as -solidForce:
    // Newton's crawl from the uniform start is sensitive to their
    // rounding; the cell gradients are second order at the boundaries here
    // and first order in the momentum interpolation below, whose continuity
    // rows would otherwise reach three rings of cells, beyond the
    // Jacobian's pattern)
    const boolList pPatches(porePressurePatches());
    const boolList piPatches(bedStressPatches());
    const volVectorField gradp1
    (
        newtonFields::extrapolatedGrad(f_.p_rgh, pPatches)
    );
    const volVectorField gradPi1
    (
        newtonFields::extrapolatedGrad(f_.Pi, piPatches)
    );
    const volVectorField gradp
    (
        newtonFields::secondOrderNormal(gradp1, pPatches)
    );
    const volVectorField gradPi
    (
        newtonFields::secondOrderNormal(gradPi1, piPatches)
    );
    const dimensionedScalar drho(f_.rhoS - f_.rhoF);
    volVectorField Ms
    (
        fvc::div(alphaRhoPhiS, Us) - fvc::div(alphaRhoPhiS)*Us
      - fvc::laplacian(alphaEta, Us)
      + f_.K*(Us - Uf)
      + alphaS*gradp + gradPi - alphaS*drho*f_.g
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
    fluxes
    (
        alphaSf,
        solidForce(gradp1, gradPi1),
        liquidForce(gradp1),
        phiS,
        phiF
    );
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

    if (f_.inletLoad)
    {
        const scalarField& Pi = f_.Pi;
        const scalar deficit = vesselRules::inflowLoadDeficit
        (
            f_.alphaFixedPatch, f_.alphaS, f_.P,
            [&](label celli) { return Pi[celli]; }
        );
        if (loadCell_ >= 0)
        {
            F[nv*loadCell_ + 2*nU + 1] = deficit/Pref_;
        }
    }
}


void Foam::vesselNewtonSystem::prepareWrite()
{
    const volVectorField gradp
    (
        newtonFields::extrapolatedGrad(f_.p_rgh, porePressurePatches())
    );
    fluxes
    (
        faceSolidFraction(),
        solidForce
        (
            gradp, newtonFields::extrapolatedGrad(f_.Pi, bedStressPatches())
        ),
        liquidForce(gradp),
        f_.phiS,
        f_.phiF
    );
}


void Foam::vesselNewtonSystem::setThresholdFloor(const scalar d0)
{
    newtonFields::setThresholdFloor(f_.rheology, f_.eta, d0);
}


// ************************************************************************* //
