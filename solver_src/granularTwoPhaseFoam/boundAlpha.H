// A new solid fraction (finishAlpha.H, accelerate.H) bounded to
// [0, alphaMax], and what follows from it: its boundary values, r_f, P and
// Pi = r_s P
alphaS.primitiveFieldRef() =
    max(min(alphaS.primitiveField(), alphaMax), scalar(0));
alphaS.correctBoundaryConditions();
alphaF = 1 - alphaS;

#include "updateP.H"
Pi = alphaS*P;
