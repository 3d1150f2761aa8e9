// Newton-Krylov steps on the outer iteration (SIMPLE.newtonKrylov {
// krylov m; after M; every k; epsilon e; maxStepAlpha s; innerRelTol t; },
// default krylov 0 = off). The outer iteration is a map x -> G(x) of the
// state whose fixed point is the steady solution (outerMap.H). Where it
// circles that point or creeps towards it (case 3 at small d0), every k
// iterations once a stage has run M, the state is moved by the Newton step
// of F(x) = G(x) - x, (J - I) dx = -F, solved by m steps of GMRES (Arnoldi)
// whose products with J are finite differences of G along each Krylov
// vector (size e in units of the convergence tolerances). The map used
// for the step takes eta and K from its own input state, so that the state
// is (U of both phases, p_rgh, r_s); its fixed points are the plain
// iteration's. innerRelTol > 0 takes the inner solves of the differenced
// maps to that relTol instead of fvSolution's; 0, the default, keeps
// fvSolution's, so that the step aims at the plain iteration's own fixed
// point (with tighter solves than the plain iteration's its "converged"
// state is not one: case 2 on 18x41, |G(x) - x| 5.4 tolerance units at
// 1e-8 against 0.07 at its own 1e-2).
// The step is taken whole if it moves no r_s by more than s, else not at
// all (backtrack below).
const dictionary nkDict(simple.dict().subOrEmptyDict("newtonKrylov"));
const label nkKrylov(nkDict.getOrDefault<label>("krylov", 0));
const label nkAfter(nkDict.getOrDefault<label>("after", 0));
const label nkEvery(nkDict.getOrDefault<label>("every", 1));
const scalar nkEpsilon(nkDict.getOrDefault<scalar>("epsilon", 10));
const scalar nkMaxStepAlpha(nkDict.getOrDefault<scalar>("maxStepAlpha", 0.01));
const scalar nkInnerRelTol(nkDict.getOrDefault<scalar>("innerRelTol", 0));
// dump yes: each step's Arnoldi matrix to <case>/newtonKrylov_H_<time>.txt
const bool nkDump(nkDict.getOrDefault<bool>("dump", false));
// dumpBasis yes (with dump, serial): also the Krylov basis per cell to
// <case>/newtonKrylov_V_<time>.txt
const bool nkDumpBasis(nkDict.getOrDefault<bool>("dumpBasis", false));
// backtrack N > 0: the step (scaled into maxStepAlpha) is halved up to N
// times until |G(x) - x| falls, else none is taken; 0 (default): the whole
// step if it moves no r_s by more than maxStepAlpha, else none
const label nkBacktrack(nkDict.getOrDefault<label>("backtrack", 0));
if (nkKrylov < 0 || nkAfter < 0 || nkEvery < 1 || nkEpsilon <= 0)
{
    FatalIOErrorInFunction(nkDict)
        << "SIMPLE.newtonKrylov: krylov >= 0, after >= 0, every >= 1 and"
        << " epsilon > 0" << exit(FatalIOError);
}
if (nkKrylov > 0)
{
    Info<< "Newton-Krylov: " << nkKrylov << " Krylov vectors every "
        << nkEvery << " iterations once a stage has run " << nkAfter
        << ", epsilon " << nkEpsilon << ", r_s step <= " << nkMaxStepAlpha
        << nl << endl;
}
label nkStageIterations = 0;
// outer iterations spent inside the steps (not counted as iterations of the
// run, which count the plain ones): reported with every step
label nkMapEvaluations = 0;

// Controls of an inner solve: fvSolution's, or, while a Newton-Krylov step
// differences the iteration, the same with relTol innerRelTol
bool nkEvaluating = false;
auto innerSolverDict = [&](const word& fieldName)
{
    dictionary d(mesh.solverDict(fieldName));
    if (nkEvaluating && nkInnerRelTol > 0)
    {
        d.set("relTol", nkInnerRelTol);
    }
    return d;
};
