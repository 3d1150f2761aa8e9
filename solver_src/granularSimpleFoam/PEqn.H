{
    volScalarField rAU(1.0/UEqn.A());
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, P_rgh));
    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));
    adjustPhi(phiHbyA, U, P_rgh);

    tUEqn.clear();

    while (simple.correctNonOrthogonal())
    {
        fvScalarMatrix P_rghEqn
        (
            fvm::laplacian(rAU, P_rgh) == fvc::div(phiHbyA)
        );

        P_rghEqn.setReference(PRefCell, PRefValue);
        P_rghEqn.solve();

        if (simple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - P_rghEqn.flux();
        }
    }

    #include "continuityErrs.H"

    P_rgh.relax();

    U = HbyA - rAU*fvc::grad(P_rgh);
    U.correctBoundaryConditions();

    P = P_rgh + rho*gh;
}
