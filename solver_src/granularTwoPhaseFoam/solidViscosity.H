// eta.solid from the rheology, with the optional floor etaMin on the cells
// (the wall laws keep their own), then the boundary values (wall laws)
eta = rheology->eta();
if (etaMin.value() > 0)
{
    eta.primitiveFieldRef() = max(eta.primitiveField(), etaMin.value());
}
eta.correctBoundaryConditions();
