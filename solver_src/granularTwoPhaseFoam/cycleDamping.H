// Two-iteration cycle check (createCycleDamping.H) in the last stage, after
// the iteration's change of U_s (dUs) is known
if (cycleWindow > 0)
{
    if (intermediateStage || stageKept)
    {
        cycleRelaxU = 0;
        // (a zero last change is no comparison: den = 0 below)
        cycleDUs = Zero;
        cycleCosSum = 0;
        cycleCount = 0;
        cycleFirstHalf = 0;
        cycleSecondHalf = 0;
        cycleInARow = 0;
    }
    else
    {
        const vectorField dU(Us.primitiveField() - UsPrev.primitiveField());
        const scalar den = Foam::sqrt
        (
            gSum(magSqr(dU))*gSum(magSqr(cycleDUs))
        );
        if (den > VSMALL)
        {
            cycleCosSum += gSum(dU & cycleDUs)/den;
            ++cycleCount;
            (2*cycleCount <= cycleWindow ? cycleFirstHalf : cycleSecondHalf)
                += dUs;
        }
        cycleDUs = dU;

        if (cycleCount >= cycleWindow)
        {
            const scalar meanCos = cycleCosSum/cycleCount;
            // the factor in use: the damped one, or fvSolution's
            const scalar inUse =
                cycleRelaxU > 0 ? cycleRelaxU
              : mesh.relaxEquation(Us.name())
              ? mesh.equationRelaxationFactor(Us.name()) : 1;
            const scalar ratio = cycleSecondHalf/max(cycleFirstHalf, VSMALL);
            const bool cycling = meanCos < cycleThreshold && ratio >= cycleDecay;
            cycleInARow = cycling ? cycleInARow + 1 : 0;
            if (cycleReport)
            {
                Info<< "Cycle check: mean cosine " << meanCos
                    << ", largest change second/first half " << ratio
                    << ", windows in a row " << cycleInARow << endl;
            }
            if (cycleInARow >= cycleWindows && inUse > cycleMinRelaxU)
            {
                cycleInARow = 0;
                cycleRelaxU = max(cycleFactor*inUse, cycleMinRelaxU);
                Info<< "Cycle damping: mean cosine of successive U_s changes "
                    << meanCos << " (change ratio " << ratio << ") in "
                    << cycleWindows << " windows of " << cycleCount
                    << " iterations; momentum relaxation " << inUse
                    << " -> " << cycleRelaxU << endl;
            }
            cycleCosSum = 0;
            cycleCount = 0;
            cycleFirstHalf = 0;
            cycleSecondHalf = 0;
        }
    }
    // (written with the fields: createFields.H)
    if (d0Stage > 0)
    {
        continuationState.set("cycleRelaxU", cycleRelaxU);
    }
}
