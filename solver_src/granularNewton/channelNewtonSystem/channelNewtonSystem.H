/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::channelNewtonSystem

Description
    The steady single-phase granular problem of granularSimpleFoam as a
    newtonSystem: unknowns U (its solved components) and P_rgh per cell.

    Residual, from the same finite-volume operators and granularModels
    objects as granularSimpleFoam's UEqn.H (the rheology's eta(U, P), the
    frictional wall law as eta's wall patch type):
        momentum    div(rho phi U) - Sp(div(rho phi)) U - laplacian(eta, U)
                  - div(eta dev2(T(grad U))) + grad P_rgh = 0
        continuity  sum_f phi_f = 0,   phi_f = U_f.S_f
                  - D_f (snGrad(P_rgh)|S_f| - (grad P_rgh)_f.S_f)
    The pressure stabilisation is momentum interpolation with the weight
        D_f = h_f^2/4 (1/max(eta_f, 1e-12 etaMax) + 1/etaMax)
    (h_f the centre-to-centre distance): Rhie-Chow's 1/A where the
    viscosity is small, bounded below by h^2/(4 etaMax) where it is huge
    (the plug, eta = P sin(phi)/d0), where 1/A would vanish and leave the
    collocated U-P system with an odd-even null mode. It is third-order
    small in h (it vanishes for quadratic P), so it vanishes as the mesh is
    refined; only internal and coupled faces carry it, so the walls, top
    and bottom see no extra flux and the column's mass balance is exact.

    Scaling: unknowns U/U_ref and P_rgh/P_ref (U_ref the largest boundary
    speed, P_ref = rho |g| H the hydrostatic pressure at the bottom);
    momentum rows over the cell's weight rho |g| V, continuity rows over
    U_ref times half the cell's surface.

    Newton dictionary entries read here:
        stabilisation { etaMax 3e8; }  // default P_ref L_min/U_ref
\*---------------------------------------------------------------------------*/

#ifndef channelNewtonSystem_H
#define channelNewtonSystem_H

#include "newtonSystem.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "granularRheology.H"

namespace Foam
{

class channelNewtonSystem
:
    public newtonSystem
{
    const fvMesh& mesh_;
    volVectorField& U_;
    volScalarField& P_rgh_;
    volScalarField& P_;
    volScalarField& eta_;
    surfaceScalarField& phi_;
    granularRheology& rheology_;
    const dimensionedScalar rho_;
    const volScalarField& gh_;

    //- The solved components of U (mesh.solutionD)
    labelList cmpts_;

    wordList groupNames_;

    scalar Uref_;
    scalar Pref_;
    scalar Lmin_;
    dimensionedScalar etaMax_;

    //- Row scales
    scalarField momentumScale_;
    scalarField continuityScale_;

    //- h_f^2/4 on internal and coupled faces, 0 on the other patches
    surfaceScalarField h2by4_;

    //- The stabilised flux of the current state
    tmp<surfaceScalarField> massFlux() const;

public:

    channelNewtonSystem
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
    );

    virtual const fvMesh& mesh() const
    {
        return mesh_;
    }

    virtual label nVar() const
    {
        return cmpts_.size() + 1;
    }

    virtual label group(const label k) const
    {
        return k < cmpts_.size() ? 0 : 1;
    }

    virtual const wordList& groupNames() const
    {
        return groupNames_;
    }

    virtual void getState(scalarField& x) const;

    virtual void setState(const scalarField& x);

    virtual void residual(scalarField& F);

    //- Recompute P and eta (and its wall law) from U and P_rgh
    void updateDerived();

    //- phi = the stabilised flux, for writing
    virtual void prepareWrite();

    //- The rheology's d0 (0 for a viscous one)
    virtual scalar threshold() const
    {
        return rheology_.threshold();
    }

    //- The continuation floor on the threshold rate d0 of the rheology
    //  and of every granularFrictionWall patch of eta (0 = off)
    virtual void setThresholdFloor(const scalar d0);

    //- 100 U_ref/L_min: above every shear rate of the flow
    virtual scalar viscousThreshold() const
    {
        return 100*Uref_/Lmin_;
    }

    //- The momentum rows' scale (a cell's weight) [N]
    const scalarField& momentumScale() const
    {
        return momentumScale_;
    }

    //- The solved components of U, in the order of the state vector
    const labelList& components() const
    {
        return cmpts_;
    }

    scalar Uref() const
    {
        return Uref_;
    }

    scalar etaMax() const
    {
        return etaMax_.value();
    }

    //- The largest boundary speed of U
    static scalar boundarySpeed(const volVectorField& U);
};

} // End namespace Foam

#endif
