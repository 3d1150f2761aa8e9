// Shared pore pressure from the summed volumetric continuity
//     div(r_f U_f + r_s U_s) = s   (liquid sources)
// with the drag coupling eliminated cell by cell ("partial elimination"):
//     A_f U_f - k' U_s = H_f + G_f
//     A_s U_s - k' U_f = H_s + G_s
// =>  U_f = (A_s (H_f + G_f) + k' (H_s + G_s))/det,
//     U_s = (A_f (H_s + G_s) + k' (H_f + G_f))/det,  det = A_f A_s - k'^2,
// which stays positive because both A contain k' plus their own diagonal.

const volScalarField AS(UsEqn.A());
const volScalarField AF(UfEqn.A());
const volScalarField rDet(1/(AF*AS - sqr(K)));
const volScalarField cSS("cSS", AF*rDet);   // solid force -> solid velocity
const volScalarField cFF("cFF", AS*rDet);   // liquid force -> liquid velocity
const volScalarField cX("cX", K*rDet);      // force on one -> other velocity

const volVectorField HS(UsEqn.H());
const volVectorField HF(UfEqn.H());
tUsEqn.clear();
tUfEqn.clear();

const volVectorField HbyAS("HbyA.solid", cSS*HS + cX*HF);
const volVectorField HbyAF("HbyA.liquid", cFF*HF + cX*HS);

const surfaceScalarField cSSf(fvc::interpolate(cSS));
const surfaceScalarField cFFf(fvc::interpolate(cFF));
const surfaceScalarField cXf(fvc::interpolate(cX));

surfaceScalarField phiHbyAS("phiHbyA.solid", fvc::flux(HbyAS) + cSSf*forceSf);
surfaceScalarField phiHbyAF("phiHbyA.liquid", fvc::flux(HbyAF) + cXf*forceSf);

// Where p_rgh is not fixed the velocities are (walls, inlets, screens):
// the boundary flux is the prescribed one and carries no pressure flux
forAll(p_rgh.boundaryField(), patchi)
{
    const fvPatch& fvp = mesh.boundary()[patchi];
    if
    (
        p_rgh.boundaryField()[patchi].fixesValue()
     || polyPatch::constraintType(fvp.type())
    )
    {
        continue;
    }
    phiHbyAS.boundaryFieldRef()[patchi] =
        Us.boundaryField()[patchi] & fvp.Sf();
    phiHbyAF.boundaryFieldRef()[patchi] =
        Uf.boundaryField()[patchi] & fvp.Sf();
}

// Pore-pressure mobility of each phase flux and of the mixture
surfaceScalarField DS(cSSf*alphaSf + cXf*alphaFf);
surfaceScalarField DF(cFFf*alphaFf + cXf*alphaSf);

// Controlled solid discharge (solidDischarge patches): the solid leaves at
// the imposed velocity, the liquid against the fixed pore pressure with
// its own mobility 1/A_f and the drag of the imposed solid velocity
for (const label patchi : dischargePatches)
{
    const fvPatch& fvp = mesh.boundary()[patchi];
    const vectorField UfStar
    (
        (HF.boundaryField()[patchi] + K.boundaryField()[patchi]
        *Us.boundaryField()[patchi])/AF.boundaryField()[patchi]
    );
    phiHbyAS.boundaryFieldRef()[patchi] =
        Us.boundaryField()[patchi] & fvp.Sf();
    phiHbyAF.boundaryFieldRef()[patchi] = UfStar & fvp.Sf();
    DS.boundaryFieldRef()[patchi] = 0;
    DF.boundaryFieldRef()[patchi] =
        alphaFf.boundaryField()[patchi]/AF.boundaryField()[patchi];
}

const surfaceScalarField Dp("Dp", alphaFf*DF + alphaSf*DS);

const surfaceScalarField phiHbyA
(
    "phiHbyA", alphaFf*phiHbyAF + alphaSf*phiHbyAS
);

surfaceScalarField gradpFlux
(
    IOobject("gradpFlux", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimPressure*dimArea/dimLength, Zero)
);

while (simple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p_rgh) == fvc::div(phiHbyA) - sF
    );

    if (p_rgh.needReference())
    {
        pEqn.setReference(pRefCell, pRefValue);
    }

    pEqn.solve(mesh.solverDict(p_rgh.name()));

    if (simple.finalNonOrthogonalIter())
    {
        // Dp snGrad(p_rgh)|Sf| including any non-orthogonal correction
        gradpFlux =
            pEqn.flux()/(Dp + dimensionedScalar("small", Dp.dimensions(), VSMALL));
        phiS = phiHbyAS - DS*gradpFlux;
        phiF = phiHbyAF - DF*gradpFlux;
    }
}

p_rgh.relax();

// Cell velocities from the same elimination: HbyA plus the reconstructed
// force part of the face fluxes. On fixed-velocity boundaries the face flux
// is the prescribed one, so the wall or port takes up the normal force.
Us = HbyAS + fvc::reconstruct(phiS - fvc::flux(HbyAS));
Uf = HbyAF + fvc::reconstruct(phiF - fvc::flux(HbyAF));
Us.correctBoundaryConditions();
Uf.correctBoundaryConditions();

p = p_rgh + rhoF*gh;
