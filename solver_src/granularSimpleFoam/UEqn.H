// Steady momentum: div(rho U U) = rho g - grad P + div(2 eta symm(grad U));
// with uniform rho, rho g - grad P = -grad P_rgh.
// written as laplacian(eta, U) + div(eta (grad U)^T - (2/3) tr) for the
// transpose part, so the wall value of eta sets the wall shear stress.
const surfaceScalarField rhoPhi("rhoPhi", rho*phi);

tmp<fvVectorMatrix> tUEqn
(
    fvm::div(rhoPhi, U)
  - fvm::Sp(fvc::div(rhoPhi), U)
  - fvm::laplacian(eta, U)
  - fvc::div(eta*dev2(T(fvc::grad(U))))
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

if (simple.momentumPredictor())
{
    solve(UEqn == -fvc::grad(P_rgh));
}
