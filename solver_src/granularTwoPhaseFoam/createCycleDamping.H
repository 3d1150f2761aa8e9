// Damping of a two-iteration cycle (SIMPLE.cycleDamping { window W;
// windows N; threshold c; decay r; factor f; minRelaxU m; report yes|no; },
// window 0 = off, the default).
// Where the momentum relaxation is too weak for a stage, the iteration can
// settle into a cycle of period two: the solid velocity of a few cells
// flips between two states and never reaches the criterion (case 3 at
// phi = 20 deg on 18x41, the bottom row over the outlet's edge). Successive
// changes of U_s then point in opposite directions, and they do not shrink.
// Every W iterations of the last stage (the one at the case's d0) the mean
// cosine of the angle between successive changes is taken; the window
// shows the cycle if it is below c and the largest change of U_s summed
// over the second half of the window is at least r times that of the
// first half. After N such windows in a row the momentum relaxation factor
// is multiplied by f, down to m. The defaults (5 windows, -0.8) come from
// the 18x41 phi sweep: the cycle at phi = 20 deg has a cosine of -0.9999;
// on their way to convergence phi = 10 and 40 deg have single windows near
// -0.66 and, at 40 deg, runs of them near -0.64, and damping those slowed
// them (17254 -> 22954, 28770 -> 39187 iterations). The unrelaxed
// intermediate stages of the continuation converge with alternating
// changes too (cosine -0.6 to -0.7; damping them slowed the d0 = 1e-3
// stage), so they are left alone. Without a cycle nothing changes, not
// even the last bit (docs/vessel_case3_notebook.md, "A two-iteration
// cycle").
const dictionary cycleDict(simple.dict().subOrEmptyDict("cycleDamping"));
const label cycleWindow(cycleDict.getOrDefault<label>("window", 0));
const scalar cycleThreshold(cycleDict.getOrDefault<scalar>("threshold", -0.8));
const scalar cycleFactor(cycleDict.getOrDefault<scalar>("factor", 0.7));
const scalar cycleMinRelaxU(cycleDict.getOrDefault<scalar>("minRelaxU", 0.3));
// how many windows in a row must show the cycle
const label cycleWindows(cycleDict.getOrDefault<label>("windows", 5));
// second half over first half of the window's largest changes, at least
const scalar cycleDecay(cycleDict.getOrDefault<scalar>("decay", 0.9));
// report yes: every window's mean cosine and change ratio in the log
const bool cycleReport(cycleDict.getOrDefault<bool>("report", false));
if
(
    cycleWindow < 0 || cycleWindows < 1 || cycleDecay <= 0
 || cycleThreshold <= -1 || cycleThreshold >= 0
 || cycleFactor <= 0 || cycleFactor >= 1
 || cycleMinRelaxU <= 0 || cycleMinRelaxU > 1
)
{
    FatalIOErrorInFunction(cycleDict)
        << "SIMPLE.cycleDamping: window >= 0, windows >= 1, decay > 0,"
        << " -1 < threshold < 0,"
        << " 0 < factor < 1 and 0 < minRelaxU <= 1" << exit(FatalIOError);
}
if (cycleWindow > 0)
{
    Info<< "Cycle damping: in the last stage, momentum relaxation x "
        << cycleFactor << " (down to " << cycleMinRelaxU << ") after "
        << cycleWindows << " windows of " << cycleWindow << " iterations in"
        << " a row whose successive U_s changes have a mean cosine below "
        << cycleThreshold << " and do not decay (ratio >= " << cycleDecay
        << ")" << nl << endl;
}
// the damped momentum relaxation factor of the stage (0: not damped); a
// resumed run goes on with the one it had (<time>/uniform/continuation)
scalar cycleRelaxU =
    continuationResumed
  ? continuationState.getOrDefault<scalar>("cycleRelaxU", 0) : 0;
if (cycleWindow > 0 && cycleRelaxU > 0)
{
    Info<< "Cycle damping: resumed with momentum relaxation " << cycleRelaxU
        << nl << endl;
}
// the last iteration's change of U_s (zero: none yet), and the window's sums
vectorField cycleDUs(mesh.nCells(), Zero);
scalar cycleCosSum = 0;
label cycleCount = 0;
// sums of the largest U_s change over the two halves of the window
scalar cycleFirstHalf = 0;
scalar cycleSecondHalf = 0;
// windows in a row that showed the cycle
label cycleInARow = 0;

// The momentum relaxation factor an iteration uses: the stage's (0:
// fvSolution's), or the damped one once a cycle was found
auto cycleDampedRelaxU = [&](const scalar stageFactor) -> scalar
{
    return cycleRelaxU > 0 ? cycleRelaxU : stageFactor;
};
