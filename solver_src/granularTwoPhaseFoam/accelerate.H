// Outer-iteration acceleration (SIMPLE.accelerator, createOuterControls.H):
// from the change of this iteration, each component in units of its
// tolerance and weighted by the square root of the cell's share of the
// volume (the norm is a volume average); then what follows from the moved
// state
if (accelerator->update(stageKept))
{
    const scalarField w(sqrt(mesh.V().field()/gSum(mesh.V().field())));
    const scalar wU = 1/(convergence.tolerance("U")*Uref);
    const scalar wp =
        1/(convergence.tolerance("p")
       *max(gMax(mag(p)().primitiveField()), VSMALL));
    const scalar wAlpha = 1/convergence.tolerance("alpha");
    const scalar wP =
        1/(convergence.tolerance("P")
       *max(gMax(mag(P)().primitiveField()), VSMALL));
    const volVectorField& UsPrev = convergence.prevIter(Us);
    const volVectorField& UfPrev = convergence.prevIter(Uf);
    const volScalarField& pPrev = convergence.prevIter(p);
    const volScalarField& alphaPrev = convergence.prevIter(alphaS);
    const volScalarField& Pprev = convergence.prevIter(P);
    scalarField f(9*mesh.nCells());
    forAll(w, celli)
    {
        const vector dUs(Us[celli] - UsPrev[celli]);
        const vector dUf(Uf[celli] - UfPrev[celli]);
        scalar* fi = &f[9*celli];
        for (direction c = 0; c < 3; ++c)
        {
            fi[c] = w[celli]*wU*dUs[c];
            fi[3 + c] = w[celli]*wU*dUf[c];
        }
        fi[6] = w[celli]*wp*(p[celli] - pPrev[celli]);
        fi[7] = w[celli]*wAlpha*(alphaS[celli] - alphaPrev[celli]);
        fi[8] = w[celli]*wP*(P[celli] - Pprev[celli]);
    }

    accelerator->accelerate(std::move(f));

    Us.correctBoundaryConditions();
    Uf.correctBoundaryConditions();
    p_rgh.correctBoundaryConditions();
    p = p_rgh + rhoF*gh;
    #include "boundAlpha.H"
    eta.correctBoundaryConditions();
    K.correctBoundaryConditions();
}
