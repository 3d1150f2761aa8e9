/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::newtonSolver

Description
    Newton's method on PETSc's SNES for a newtonSystem.

    - The unknowns of all ranks form one PETSc vector: cell c of this rank
      is globalIndex(nCells).toGlobal(c); its nVar unknowns are contiguous.
    - The Jacobian's sparsity is the cells within stencilLayers() face
      neighbours, across processor (and other coupled) patches, preallocated
      from lduAddressing; the Jacobian itself comes from coloured finite
      differences (MatFDColoring, distance-2 colouring of that pattern).
    - SNES newtonls (line search). Either (matrixFree no) the coloured
      Jacobian is Newton's matrix, solved by KSP preonly + PC lu + MUMPS;
      or (matrixFree yes, the default) Newton-Krylov: GMRES on the
      Jacobian applied by differences of F (-snes_mf_operator),
      preconditioned by the MUMPS LU of the coloured Jacobian, which is
      rebuilt every lagJacobian steps of a solve.
    - Converged when the max norm of every equation group of the scaled
      residual is below its tolerance.

    Dictionary (system/fvSolution, Newton):
    \verbatim
        maxIter     10;               // Newton steps per solve
        matrixFree  yes;              // Newton-Krylov (no: Newton + LU)
        lagJacobian 5;                // rebuild every 5 steps (1 if no mf)
        rebuildLinearIterations 10;   // and after a step of > 10 GMRES
        stallSteps  2;                // fail if |F| > stallRatio |F_0|
        stallRatio  0.5;              // after stallSteps steps (0 = never)
        tolerance   { momentum 1e-8; continuity 1e-8; }   // per group
        petsc                         // any PETSc option, without the '-'
        {
            ksp_type  gmres;
            pc_type   asm;
        }
    \endverbatim
    An option PETSc did not use (a typo, or one for another type), or one it
    rejects (an unknown type or solver name), is bad input: a one-line
    error, exit code 2; checkSetup() finds either without solving.

    The PETSc types are kept out of this header (the solver applications
    include fvCFD.H, after which PETSc's headers no longer compile).
\*---------------------------------------------------------------------------*/

#ifndef newtonSolver_H
#define newtonSolver_H

#include "newtonSystem.H"
#include "dictionary.H"
#include "autoPtr.H"
#include <functional>

namespace Foam
{

class newtonSolver
{
public:

    //- What one solve did
    struct result
    {
        bool converged = false;
        //- Failed by the stall test
        bool stalled = false;
        //- Ended by a stop request (see setStopCheck)
        bool stopped = false;
        label iterations = 0;
        label linearIterations = 0;
        label residualEvaluations = 0;
        //- PETSc's SNESConvergedReason as text
        std::string reason;
    };

    //- Called once per Newton step (step 0 is the initial state): step,
    //  the 2-norm of F, the max norm of each group, linear iterations of
    //  the step
    typedef std::function
    <
        void(label, scalar, const scalarList&, label)
    > monitorFunction;

    //- Asked after every Newton step: whether the run is to stop now
    typedef std::function<bool()> stopFunction;

    //- PETSc's state: defined in the .C only
    struct petscData;

    //- Floating-point exceptions untrapped while it lives (and trapped
    //  again after, if they were): PETSc's line searches and
    //  factorisations, and the residual of a trial state, may meet a NaN,
    //  which is a failed step there, not a crash
    class untrappedFpe
    {
        const bool trapping_;

    public:

        untrappedFpe();
        ~untrappedFpe();
        untrappedFpe(const untrappedFpe&) = delete;
        void operator=(const untrappedFpe&) = delete;
    };

private:

    newtonSystem& system_;

    //- Colours of the finite-difference Jacobian
    label nColours_;

    const dictionary dict_;

    //- Tolerance of each equation group
    scalarList tolerances_;

    //- A looser tolerance for every group (0 = none): the intermediate
    //  steps of a continuation
    scalar looseTolerance_;

    label maxIter_;

    //- Newton-Krylov: GMRES on the matrix-free Jacobian (differences of
    //  F), preconditioned by the LU of the coloured one
    bool matrixFree_;

    //- The coloured Jacobian is rebuilt at a solve's start, every
    //  lagJacobian_ Newton steps, and after a step whose linear solve took
    //  more than rebuildLinearIts_ iterations (a stale preconditioner)
    label lagJacobian_;
    label rebuildLinearIts_;
    label lastRebuild_;

    //- A solve fails when after stallSteps_ steps |F| is still above
    //  stallRatio_ times its start (0 = never): there the line search is
    //  crawling (a step in d0 too large), and a smaller step is cheaper
    label stallSteps_;
    scalar stallRatio_;
    scalar fnorm0_;
    bool stallCheck_;

    autoPtr<petscData> petsc_;

    monitorFunction monitor_;

    stopFunction stopCheck_;
    bool stopped_;

    //- The user's PETSc options have been checked for unused ones
    bool optionsChecked_;

    label nEvaluations_;

    label lastLinearIts_;

    //- Create the Jacobian on its pattern (each pair of unknowns over the
    //  layers of the system's couplingLayers, or over the whole stencil)
    //  and its vectors; returns for each column variable the cells each
    //  local cell's rows reach (global cells), the graphs the colouring is
    //  of
    List<List<labelList>> buildPattern(const bool wholeStencil);

public:

    //- Start PETSc (once per process; MPI comes from OpenFOAM in a
    //  parallel run) and end it; call finalise before leaving main
    static void initialise();
    static void finalise();

    //- Add options to PETSc's database (e.g. "-snes_test_jacobian")
    static void insertOptions(const std::string& options);

    //- `Newton { check jacobian; }` at the system's current state: the
    //  coloured Jacobian on the system's pattern against the one on the
    //  whole stencil (every pair of unknowns), logged as ||J - J_stencil||_F
    //  /||J_stencil||_F; then one Newton step with it as Newton's matrix
    //  and PETSc's -snes_test_jacobian, which logs it against a full
    //  finite-difference one (||J - Jfd||_F/||J||_F), unless
    //  againstDifferences is false (`check pattern;`: the comparison of the
    //  patterns only, without the n residuals of the full differences)
    static void checkJacobian
    (
        newtonSystem& system,
        const dictionary& dict,
        const bool againstDifferences = true
    );

    //- wholeStencil: the Jacobian's pattern is every pair of unknowns over
    //  the system's stencilLayers, not its couplingLayers (for checks)
    newtonSolver
    (
        newtonSystem& system,
        const dictionary& dict,
        const bool wholeStencil = false
    );

    ~newtonSolver();

    void setMonitor(const monitorFunction& f)
    {
        monitor_ = f;
    }

    //- A solve ends, not converged and with result::stopped, at the first
    //  Newton step after which f() is true (the same on every rank)
    void setStopCheck(const stopFunction& f)
    {
        stopCheck_ = f;
    }

    //- Newton from the system's current state; the system holds the last
    //  iterate afterwards (converged or not)
    result solve();

    //- Max norm of each equation group of a local residual (reduced)
    scalarList groupNorms(const scalarField& F) const;

    //- Every group below its tolerance (or below the loose tolerance)
    bool converged(const scalarList& norms) const;

    //- Whether a stalled solve fails (a continuation's first solve,
    //  with nothing to back off to, had better not)
    void checkStall(const bool on)
    {
        stallCheck_ = on;
    }

    //- Accept every group below max(its tolerance, tol); 0 = the
    //  dictionary's tolerances only
    void setLooseTolerance(const scalar tol)
    {
        looseTolerance_ = tol;
    }

    //- Check the settings without solving: one Newton step from the
    //  system's current state, after which PETSc has read every option;
    //  an unused option or one PETSc rejects (an unknown solver name)
    //  ends the process with exit code 2. The system is left at that
    //  step's iterate: not for writing.
    void checkSetup();

    //- The residual of the system's current state, via the PETSc vector
    //  layout (for checks)
    void evaluate(scalarField& F);

    // The Jacobian outside SNES (a bordered solve: pseudo-arclength)

        //- The coloured Jacobian at the system's current state and its
        //  MUMPS LU, the preconditioner of solveJacobian (the system is
        //  left at that state)
        void factorJacobian();

        //- Linearise at the system's current state, whose residual is F:
        //  the operator of solveJacobian
        void linearise(const scalarField& F);

        //- y = J^-1 b, J the Jacobian where linearise was called: GMRES on
        //  J by differences of F, preconditioned by the last
        //  factorJacobian's LU; the GMRES iterations
        label solveJacobian(const scalarField& b, scalarField& y);

        //- ||J - J_s||_F/||J_s||_F of the coloured Jacobians of this
        //  solver and of one on the whole stencil (same system), both at
        //  the system's current state
        scalar jacobianDifference(newtonSolver& stencil);

    //- Stop with exit code 2 if PETSc left any of the user's options
    //  unused (called after the first linear solve)
    void checkOptionsUsed();

    // Callbacks from PETSc (public for the C wrappers)

        void formFunction(const double* x, double* F);
        void monitor(label it, scalar fnorm);
        bool convergedAt(const double* F, label n);
        bool stalled(const label it, const scalar fnorm);
        bool stopRequested();
};

} // End namespace Foam

#endif
