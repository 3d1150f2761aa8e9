// Momentum matrices of both phases without the pore-pressure gradient,
// the buoyancy, the solid-pressure gradient and the drag by the other
// phase: those enter at the faces in pEqn.H, where the drag coupling is
// eliminated cell by cell.
//   solid:  div(r_s rho_s U_s U_s) - div(r_s 2 eta dev(d_s)) + k' U_s
//           (solid.volumeStress: 2 eta d_s, the paper's Eq. 8 as printed)
//   liquid: div(r_f rho_f U_f U_f) - div(r_f mu grad U_f) + k' U_f
//           + rho_f s (U_f - U_in)            (central-pipe sources)
// The intermediate continuation stages may have their own momentum
// relaxation factor (createFields.H), the last one fvSolution's (which
// SIMPLE.damping may lower); 0: fvSolution's
const scalar relaxU = damping->relaxU(intermediateStage ? stageRelaxU : 0);
auto relaxMomentum = [relaxU](fvVectorMatrix& eqn)
{
    if (relaxU > 0)
    {
        eqn.relax(relaxU);
    }
    else
    {
        eqn.relax();
    }
};

const volScalarField alphaEta("alphaEta.solid", alphaS*eta);
const volScalarField alphaMu("alphaMu.liquid", alphaF*muF);

const surfaceScalarField alphaRhoPhiS("alphaRhoPhi.solid", rhoS*alphaSf*phiS);
const surfaceScalarField alphaRhoPhiF("alphaRhoPhi.liquid", rhoF*alphaFf*phiF);

tmp<fvVectorMatrix> tUsEqn
(
    fvm::div(alphaRhoPhiS, Us)
  - fvm::Sp(fvc::div(alphaRhoPhiS), Us)
  - fvm::laplacian(alphaEta, Us)
  + fvm::Sp(K, Us)
);
if (solidVolumeStress)
{
    // 2 eta d: the whole transpose, its trace included
    tUsEqn.ref() -= fvc::div(alphaEta*T(fvc::grad(Us)));
}
else if (solidTranspose)
{
    tUsEqn.ref() -= fvc::div(alphaEta*dev2(T(fvc::grad(Us))));
}
fvVectorMatrix& UsEqn = tUsEqn.ref();
relaxMomentum(UsEqn);

tmp<fvVectorMatrix> tUfEqn
(
    fvm::div(alphaRhoPhiF, Uf)
  - fvm::Sp(fvc::div(alphaRhoPhiF), Uf)
  - fvm::laplacian(alphaMu, Uf)
  + fvm::Sp(K, Uf)
  + fvm::Sp(rhoF*sF, Uf)
  - rhoF*sF*UIn
);
fvVectorMatrix& UfEqn = tUfEqn.ref();
relaxMomentum(UfEqn);

// Forces left out of the matrices, as face fluxes (force per volume . Sf):
// the same face values that drive the fluxes in pEqn.H, so the predictor
// does not see the boundary error of cell-centred gradients
#include "faceForces.H"

if (simple.momentumPredictor())
{
    // The solid predictor matters when eta is large (Mohr-Coulomb plug):
    // it spreads the wall friction through the column before the
    // point-wise drag elimination in pEqn.H
    const surfaceScalarField gradpFlux0(fvc::snGrad(p_rgh)*mesh.magSf());
    solve
    (
        UsEqn
     == fvc::reconstruct(fixedFluxZero(forceSf - alphaSf*gradpFlux0))
      + K*Uf,
        mesh.solverDict(Us.name())
    );
    solve
    (
        UfEqn
     == fvc::reconstruct(fixedFluxZero(-alphaFf*gradpFlux0))
      + K*Us,
        mesh.solverDict(Uf.name())
    );
}
