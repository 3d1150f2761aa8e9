/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::vesselNewtonSystem

Description
    The steady two-fluid problem of granularTwoPhaseFoam as a newtonSystem.
    Unknowns per cell: U.solid and U.liquid (their solved components),
    p_rgh and alpha.solid. Residual, from the same granularModels objects
    (rheology, EOS, drag, the frictional wall law as eta's wall patches)
    and the same boundary rules (controlled discharge, liquid ports) as
    granularTwoPhaseFoam, per unit volume:
        solid   div(r_s rho_s phi_s U_s) - Sp(div(..)) U_s
              - laplacian(r_s eta, U_s) - div(r_s eta dev2(T(grad U_s)))
              + K (U_s - U_f) + r_s grad p_rgh + grad(r_s P)
              - r_s (rho_s - rho_f) g = 0
        liquid  div(r_f rho_f phi_f U_f) - Sp(div(..)) U_f
              - laplacian(r_f mu, U_f) + K (U_f - U_s)
              + rho_f s (U_f - U_in) + r_f grad p_rgh = 0
        solid continuity    sum_f upwind(r_s) phi_s = 0
        mixture continuity  sum_f (r_s,f phi_s + r_f,f phi_f) = s V
    with the face fluxes by momentum interpolation,
        phi_k = U_k,f.S_f + D_k (F_k,f - (F_k)_f.S_f),
    F_k the phase's pressure, bed-stress and buoyancy force (per volume;
    at the face from snGrad, in the cell from Gauss gradients whose face
    values are extrapolated from the cell where the wall or port takes up
    the normal force: p_rgh wherever it is not fixed, r_s P wherever U.solid
    is fixed, newtonFields::extrapolatedGrad) and the weights
        D_s = 1/(K_f + 4 r_s,f eta_b/h_f^2), eta_b = 1/(1/eta_f + 1/etaMax)
        D_f = 1/(K_f + rho_f s_f + 4 r_f,f mu/h_f^2).
    The solid weight stays finite in a plug (eta = P sin(phi)/d0 huge),
    where the SIMPLE scheme's 1/A_s vanishes; the term vanishes for
    quadratic fields, so as the mesh is refined. Only internal and coupled
    faces carry it.

    With the inlet-load rule the solid continuity rows sum to zero for any
    state (the discharge takes out what comes in), so one of them, the
    first inflow cell's, is replaced by the rule: the cells next to the
    faces where r_s is imposed carry, area-weighted, their faces' bed
    stress r_s P.

    Scaling: velocities over U_ref, p_rgh over P_ref = (rho_s - rho_f)|g| H
    (H the vessel's height); momentum rows over (rho_s - rho_f)|g|/2,
    continuity rows over U_ref times half the cell's surface, the load row
    over P_ref.

    Newton dictionary entries read here:
        stabilisation { etaMax 1e7; }   // default P_ref L_min/U_ref
\*---------------------------------------------------------------------------*/

#ifndef vesselNewtonSystem_H
#define vesselNewtonSystem_H

#include "newtonSystem.H"
#include "vesselFields.H"

namespace Foam
{

class vesselNewtonSystem
:
    public newtonSystem
{
    const fvMesh& mesh_;
    const vesselFields& f_;

    labelList cmpts_;
    wordList groupNames_;

    scalar Uref_;
    scalar Pref_;
    scalar Lmin_;
    scalar etaMax_;
    scalar forceScale_;

    scalarField continuityScale_;

    //- h_f^2/4 on internal and coupled faces, 0 on the other patches
    surfaceScalarField h2by4_;

    //- The local cell whose solid continuity row is the inlet load (-1:
    //  none on this rank)
    label loadCell_;

    //- A face of the mesh is not orthogonal: the liquid's corrected
    //  Laplacian reaches the second layer
    bool nonOrthogonal_;

    //- The convection and interpolation schemes reach one layer (upwind,
    //  linear): couplingLayers' table holds
    bool compactSchemes_;

    //- Boundary values the solver sets: discharge, ports
    void setBoundaryRules();

    //- The patches where the cell gradients of p_rgh and of the bed stress
    //  r_s P are extrapolated: those whose wall or port takes up the normal
    //  force (newtonFields::extrapolatedGrad)
    boolList porePressurePatches() const;
    boolList bedStressPatches() const;

    //- alpha.solid at the faces (the momentum's and mixture's fractions)
    tmp<surfaceScalarField> faceSolidFraction() const;

    //- The phases' forces per volume other than drag and stress, from the
    //  cell gradients of p_rgh and r_s P: pore pressure, bed stress,
    //  buoyant weight (solid); pore pressure (liquid)
    tmp<volVectorField> solidForce
    (
        const volVectorField& gradp,
        const volVectorField& gradPi
    ) const;
    tmp<volVectorField> liquidForce(const volVectorField& gradp) const;

    //- The phases' stabilised face fluxes of the current state, from the
    //  face fractions and the cell forces
    void fluxes
    (
        const surfaceScalarField& alphaSf,
        const volVectorField& forceS,
        const volVectorField& forceF,
        surfaceScalarField& phiS,
        surfaceScalarField& phiF
    ) const;

public:

    vesselNewtonSystem(const vesselFields& fields, const dictionary& dict);

    virtual const fvMesh& mesh() const
    {
        return mesh_;
    }

    virtual label nVar() const
    {
        return 2*cmpts_.size() + 2;
    }

    virtual label group(const label k) const
    {
        return k < 2*cmpts_.size() ? 0 : 1;
    }

    virtual const wordList& groupNames() const
    {
        return groupNames_;
    }

    virtual void getState(scalarField& x) const;

    virtual void setState(const scalarField& x);

    virtual void residual(scalarField& F);

    //- P, r_s P, eta, K and p from the unknowns
    void updateDerived();

    virtual void prepareWrite();

    //- The reach of the equations: drag couples the phases in the cell
    //  only; the solid's viscosity (strain rate) and the momentum
    //  interpolation's cell gradients reach two layers; the liquid's
    //  viscosity one (two on a non-orthogonal mesh); the Gauss gradients
    //  of the momentum rows one, two next to a boundary whose gradient is
    //  extrapolated
    virtual label couplingLayers
    (
        const label rowVar,
        const label colVar,
        const bool nearBoundary
    ) const;

    virtual scalar threshold() const
    {
        return f_.rheology.threshold();
    }

    virtual void setThresholdFloor(const scalar d0);

    virtual scalar viscousThreshold() const
    {
        return 100*Uref_/Lmin_;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
