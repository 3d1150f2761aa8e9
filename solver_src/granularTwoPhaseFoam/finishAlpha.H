// End of a solid-fraction update (alphaEqn.H, bedStressEqn.H): the trust
// region maxStepAlpha (scale the whole change so that no cell moves by more;
// the EOS is steep, so a large step in r_s is a huge one in P and, for
// Mohr-Coulomb, in eta), the bounds [0, alphaMax], r_f, P and Pi = r_s P.
// Expects alphaS.prevIter() to hold the r_s before the update.
if (maxStepAlpha < 1)
{
    const scalarField& a0 = alphaS.prevIter().primitiveField();
    scalarField& a = alphaS.primitiveFieldRef();
    const scalar maxStep = gMax(mag(a - a0)());
    if (maxStep > maxStepAlpha)
    {
        a = a0 + (maxStepAlpha/maxStep)*(a - a0);
    }
}

#include "boundAlpha.H"
