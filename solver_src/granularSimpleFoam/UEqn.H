// Steady momentum: div(rho U U) = rho g - grad P + div(2 eta symm(grad U));
// with uniform rho, rho g - grad P = -grad P_rgh. The operator is
// granularModels' granularMomentum, the one the Newton residual uses.
const surfaceScalarField rhoPhi("rhoPhi", rho*phi);

tmp<fvVectorMatrix> tUEqn(granularMomentum(rhoPhi, U, eta));
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

if (simple.momentumPredictor())
{
    Foam::solve(UEqn == -fvc::grad(P_rgh));
}
