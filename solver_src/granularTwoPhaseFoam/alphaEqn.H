// Solid continuity div(r_s U_s) = 0 with implicit phase pressure. The
// bed-stress force -grad(r_s P) is linearised as -Pi'(r_s) grad(r_s), with
// Pi' = d(r_s P)/dr_s = P + r_s dP/dr_s, and taken implicitly with the
// mobility of the solid RELATIVE to the liquid: with the mixture flux held
// by the pore pressure, a force on the solid moves it by
//     r_s U_s = r_s r_f^2/(det Dp) G_s     (det, Dp from pEqn.H),
// which for strong drag is the consolidation mobility r_s r_f^2/k'. The
// solid's own mobility cSS would be far larger (the mixture moving as a
// whole) and would freeze r_s. The explicit value is subtracted, so the
// converged balance does not depend on this choice.
{
    const volScalarField PiPrime
    (
        "PiPrime", max(P, dimensionedScalar(dimPressure, Zero))
      + alphaS*eos->dPdAlpha(alphaS)
    );

    const surfaceScalarField Dalpha
    (
        "Dalpha.solid",
        alphaSf*sqr(alphaFf)*fvc::interpolate(rDet)/Dp
       *fvc::interpolate(PiPrime)
    );

    fvScalarMatrix alphaEqn
    (
        fvm::div(phiS, alphaS, "div(phi.solid,alpha.solid)")
      - fvm::laplacian(Dalpha, alphaS, "laplacian(Dalpha.solid,alpha.solid)")
     ==
      - fvc::laplacian(Dalpha, alphaS, "laplacian(Dalpha.solid,alpha.solid)")
    );

    // Equation relaxation would act through the diagonal, which the stiff
    // radial consolidation term dominates (a tiny local pseudo-time step);
    // relax the field instead (relaxationFactors.fields.alpha.solid)
    alphaS.storePrevIter();
    alphaEqn.relax();
    alphaEqn.solve(mesh.solverDict(alphaS.name()));
    alphaS.relax();
    if (inletLoad && !startingUp)
    {
        #include "inletLoadShift.H"
    }

    // Trust region maxDeltaAlpha, off by default (1): case 2 needs large
    // early steps
    const scalar maxStepAlpha = maxDeltaAlpha;
    #include "finishAlpha.H"
}
