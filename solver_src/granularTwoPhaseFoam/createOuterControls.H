// The controls of the outer iteration (granularModels/solverControl):
// the stopping rule (SIMPLE.convergence, with the tolerances printed on the
// Convergence line in this order), the accelerator (SIMPLE.accelerator) and
// the damping of the momentum relaxation (SIMPLE.damping).
granularConvergenceControl convergence
(
    mesh, simple.dict(), Uref,
    {
        {"P", 1e-5}, {"p", 1e-5}, {"alpha", 1e-6}, {"U", 1e-5},
        {"imbalance", 1e-3}
    }
);
convergence.watch(P);
convergence.watch(p);
convergence.watch(alphaS);
convergence.watch(Us);
convergence.watch(Uf);

// The state an accelerator moves; eta and K stay positive
outerState iterationState;
iterationState.vectors.append(&Us);
iterationState.vectors.append(&Uf);
iterationState.fluxes.append(&phiS);
iterationState.fluxes.append(&phiF);
iterationState.scalars.append(&p_rgh);
iterationState.scalars.append(&alphaS);
iterationState.positives.append(&eta);
iterationState.positives.append(&K);
autoPtr<outerAccelerator> accelerator
(
    outerAccelerator::New(simple.dict(), iterationState)
);

// a resumed run goes on with the damping it had (<time>/uniform/continuation)
autoPtr<outerDamping> damping
(
    outerDamping::New
    (
        simple.dict(),
        continuationResumed ? continuationState : dictionary::null
    )
);
