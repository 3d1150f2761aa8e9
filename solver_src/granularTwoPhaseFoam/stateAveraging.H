// Window averaging of the iterate (createStateAveraging.H)
if (averagingWindow > 0)
{
    if (stageKept)
    {
        // a new continuation stage: a new fixed point
        stageIterations = 0;
        nAveraged = 0;
    }
    else if (++stageIterations > averagingAfter)
    {
        if (nAveraged == 0)
        {
            UsSum = Us; UfSum = Uf; phiSSum = phiS; phiFSum = phiF;
            pRghSum = p_rgh; alphaSSum = alphaS; etaSum = eta; KSum = K;
        }
        else
        {
            UsSum += Us; UfSum += Uf; phiSSum += phiS; phiFSum += phiF;
            pRghSum += p_rgh; alphaSSum += alphaS; etaSum += eta; KSum += K;
        }
        ++nAveraged;
    }

    if (nAveraged == averagingWindow)
    {
        const scalar w = 1.0/nAveraged;
        Us.primitiveFieldRef() = w*UsSum.primitiveField();
        Uf.primitiveFieldRef() = w*UfSum.primitiveField();
        Us.correctBoundaryConditions();
        Uf.correctBoundaryConditions();
        phiS = w*phiSSum;
        phiF = w*phiFSum;
        p_rgh.primitiveFieldRef() = w*pRghSum.primitiveField();
        p_rgh.correctBoundaryConditions();
        p = p_rgh + rhoF*gh;
        alphaS.primitiveFieldRef() = w*alphaSSum.primitiveField();
        #include "boundAlpha.H"
        eta.primitiveFieldRef() = w*etaSum.primitiveField();
        eta.correctBoundaryConditions();
        K.primitiveFieldRef() = w*KSum.primitiveField();
        K.correctBoundaryConditions();
        nAveraged = 0;
        // the next iterations are tested from the mean state
        nInside = 0;
        Info<< "State averaged over " << averagingWindow << " iterations"
            << endl;
    }
}
