// Window averaging of the iterate (SIMPLE.stateAveraging { window N;
// after M; }, default window 0 = off). Where the outer iteration circles a
// fixed point it cannot reach (case 3 at small d0 on the finer grids: a
// limit cycle of ~1100-1500 iterations, README), the mean over about one
// period of the cycle lies far nearer that point than any iterate. So, once
// a stage has run M iterations without converging, every N iterations the
// state the next iteration starts from (U and phi of both phases, p_rgh,
// r_s, eta, K) is replaced by its mean over those N iterates. For a mode
// that converges anyway the mean lags behind, so it is off before M. The
// test of convergence is unchanged; after each reset it starts again.
const dictionary averagingDict(simple.dict().subOrEmptyDict("stateAveraging"));
const label averagingWindow(averagingDict.getOrDefault<label>("window", 0));
const label averagingAfter(averagingDict.getOrDefault<label>("after", 0));
if (averagingWindow < 0 || averagingAfter < 0)
{
    FatalIOErrorInFunction(averagingDict)
        << "SIMPLE.stateAveraging: window and after must be >= 0, not "
        << averagingWindow << " and " << averagingAfter
        << exit(FatalIOError);
}
if (averagingWindow > 0)
{
    Info<< "State averaging: over " << averagingWindow << " iterations,"
        << " once a stage has run " << averagingAfter << nl << endl;
}
// iterations of the current stage (of this start), iterates in the window
label stageIterations = 0;
label nAveraged = 0;
volVectorField UsSum("UsSum", scalar(0)*Us);
volVectorField UfSum("UfSum", scalar(0)*Uf);
surfaceScalarField phiSSum("phiSSum", scalar(0)*phiS);
surfaceScalarField phiFSum("phiFSum", scalar(0)*phiF);
volScalarField pRghSum("pRghSum", scalar(0)*p_rgh);
volScalarField alphaSSum("alphaSSum", scalar(0)*alphaS);
volScalarField etaSum("etaSum", scalar(0)*eta);
volScalarField KSum("KSum", scalar(0)*K);
