// PETSc before any OpenFOAM header: after fvCFD.H's `using namespace Foam`
// PETSc's use of pow is ambiguous
#include <petscsnes.h>

#include "newtonSolver.H"
#include "globalIndex.H"
#include "volFields.H"
#include "processorPolyPatch.H"
#include "SquareMatrix.H"

#include <algorithm>
#include "PstreamBuffers.H"
#include "HashSet.H"
#include "Map.H"
#include "sigFpe.H"
#include "iterationMarkers.H"

#include <sstream>

// * * * * * * * * * * * * * * * PETSc state  * * * * * * * * * * * * * * * //

struct Foam::newtonSolver::petscData
{
    Vec x = nullptr;
    Vec r = nullptr;
    Mat J = nullptr;
    MatFDColoring fdc = nullptr;
    SNES snes = nullptr;
    //- The LU of the Jacobian outside SNES (factorJacobian) and its vectors
    KSP lu = nullptr;
    Mat Jmf = nullptr;
    Vec base = nullptr;
    Vec b = nullptr;
    Vec y = nullptr;
    PetscInt nLocal = 0;
    //- The options the user gave in the dictionary (names without '-')
    wordList userOptions;
};


namespace
{

// A PETSc call that failed is a bug or an unusable installation: fatal
#define newtonCheck(call)                                                     \
    do                                                                        \
    {                                                                         \
        PetscErrorCode ierr_ = (call);                                        \
        if (ierr_)                                                            \
        {                                                                     \
            FatalErrorInFunction                                              \
                << "PETSc call " #call " failed with error " << int(ierr_)    \
                << Foam::exit(Foam::FatalError);                              \
        }                                                                     \
    } while (false)

// An error of PETSc on the user's options (an unknown type or solver
// name) is bad input: one line, exit code 2
void badPetscInput(const Foam::dictionary& dict, const PetscErrorCode ierr)
{
    const char* text = nullptr;
    char* specific = nullptr;
    PetscErrorMessage(ierr, &text, &specific);
    std::string msg(specific && *specific ? specific : (text ? text : ""));
    for (char& ch : msg)
    {
        if (ch == '\n')
        {
            ch = ' ';
        }
    }
    FatalIOErrorInFunction(dict)
        << "Newton.petsc: PETSc rejected the options: " << msg.c_str()
        << "; correct them in system/fvSolution";
    Foam::newtonSolver::finalise();
    Foam::granularIteration::exitBadInput();
}

// A PETSc call that reads the user's options: its error is bad input
#define newtonUserCheck(dict, call)                                           \
    do                                                                        \
    {                                                                         \
        PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);              \
        PetscErrorCode ierr_ = (call);                                        \
        PetscPopErrorHandler();                                               \
        if (ierr_)                                                            \
        {                                                                     \
            badPetscInput(dict, ierr_);                                       \
        }                                                                     \
    } while (false)

PetscErrorCode snesFunction(SNES, Vec x, Vec F, void* ctx)
{
    Foam::newtonSolver& s = *static_cast<Foam::newtonSolver*>(ctx);
    const PetscScalar* xa;
    PetscScalar* Fa;
    PetscCall(VecGetArrayRead(x, &xa));
    PetscCall(VecGetArray(F, &Fa));
    s.formFunction(xa, Fa);
    PetscCall(VecRestoreArray(F, &Fa));
    PetscCall(VecRestoreArrayRead(x, &xa));
    return 0;
}

PetscErrorCode snesMonitor(SNES, PetscInt it, PetscReal fnorm, void* ctx)
{
    static_cast<Foam::newtonSolver*>(ctx)->monitor(it, fnorm);
    return 0;
}

PetscErrorCode snesConverged
(
    SNES snes,
    PetscInt it,
    PetscReal,
    PetscReal,
    PetscReal fnorm,
    SNESConvergedReason* reason,
    void* ctx
)
{
    Foam::newtonSolver& s = *static_cast<Foam::newtonSolver*>(ctx);
    *reason = SNES_CONVERGED_ITERATING;
    if (PetscIsInfOrNanReal(fnorm))
    {
        *reason = SNES_DIVERGED_FNORM_NAN;
        return 0;
    }
    Vec F;
    PetscCall(SNESGetFunction(snes, &F, nullptr, nullptr));
    PetscInt n;
    PetscCall(VecGetLocalSize(F, &n));
    const PetscScalar* Fa;
    PetscCall(VecGetArrayRead(F, &Fa));
    const bool ok = s.convergedAt(Fa, n);
    PetscCall(VecRestoreArrayRead(F, &Fa));
    PetscInt maxIt;
    PetscCall(SNESGetTolerances(snes, nullptr, nullptr, nullptr, &maxIt, nullptr));
    if (ok)
    {
        *reason = SNES_CONVERGED_FNORM_ABS;
    }
    else if (it >= maxIt)
    {
        *reason = SNES_DIVERGED_MAX_IT;
    }
    else if (s.stalled(it, fnorm))
    {
        // (shown as DIVERGED_DTOL: no progress)
        *reason = SNES_DIVERGED_DTOL;
    }
    if (!ok && s.stopRequested())
    {
        // (result::stopped tells it from the step limit)
        *reason = SNES_DIVERGED_MAX_IT;
    }
    return 0;
}

// A scratch cell field of zeros (not registered, not written), whose
// coupled patches carry the neighbour cells' values
Foam::volScalarField cellFlags
(
    const Foam::fvMesh& mesh,
    const Foam::word& name
)
{
    using namespace Foam;
    return volScalarField
    (
        IOobject
        (
            name, mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
}

// A square AIJ matrix with explicit zeros on a pattern: local row i has
// the global columns rowCols[i] (the rows of all ranks in rank order)
void createMatrix(const Foam::List<Foam::labelList>& rowCols, Mat& M);

// The system's couplingLayers for each pair of unknowns (rows, columns),
// for the cells away from a boundary [0] and near one [1]; every pair over
// the stencilLayers if wholeStencil
Foam::List<Foam::SquareMatrix<Foam::label>> couplingTable
(
    const Foam::newtonSystem& system,
    const bool wholeStencil
)
{
    using namespace Foam;
    const label nVar = system.nVar();
    const label layers = system.stencilLayers();
    List<SquareMatrix<label>> reach(2, SquareMatrix<label>(nVar));
    forAll(reach, n)
    {
        for (label i = 0; i < nVar; ++i)
        {
            for (label j = 0; j < nVar; ++j)
            {
                reach[n](i, j) =
                    wholeStencil
                  ? layers
                  : system.couplingLayers(i, j, n == 1);
                if (reach[n](i, j) < 0 || reach[n](i, j) > layers)
                {
                    FatalErrorInFunction
                        << "couplingLayers(" << i << ", " << j << ") = "
                        << reach[n](i, j) << " is not in 0.." << layers
                        << exit(FatalError);
                }
            }
        }
    }
    return reach;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * untrappedFpe  * * * * * * * * * * * * * * //

Foam::newtonSolver::untrappedFpe::untrappedFpe()
:
    trapping_(sigFpe::active())
{
    if (trapping_)
    {
        sigFpe::unset();
    }
}


Foam::newtonSolver::untrappedFpe::~untrappedFpe()
{
    if (trapping_)
    {
        sigFpe::set();
    }
}


// * * * * * * * * * * * * * * Static functions  * * * * * * * * * * * * * //

void Foam::newtonSolver::initialise()
{
    PetscBool done;
    newtonCheck(PetscInitialized(&done));
    if (!done)
    {
        // In a parallel run OpenFOAM has started MPI and PETSc uses it
        newtonCheck(PetscInitializeNoArguments());
    }
}


void Foam::newtonSolver::finalise()
{
    PetscBool done;
    newtonCheck(PetscInitialized(&done));
    PetscBool finalised;
    newtonCheck(PetscFinalized(&finalised));
    if (done && !finalised)
    {
        newtonCheck(PetscFinalize());
    }
}


void Foam::newtonSolver::insertOptions(const std::string& options)
{
    newtonCheck(PetscOptionsInsertString(nullptr, options.c_str()));
}


void Foam::newtonSolver::checkJacobian
(
    newtonSystem& system,
    const dictionary& dict,
    const bool againstDifferences
)
{
    bool wholeStencil = true;
    for (const SquareMatrix<label>& reach : couplingTable(system, false))
    {
        for (const label layers : reach)
        {
            wholeStencil = wholeStencil && layers == system.stencilLayers();
        }
    }
    if (!wholeStencil)
    {
        // The system's pattern against the whole stencil: FD columns of the
        // same steps, so a coupling within the stencil that the pattern
        // leaves out is the difference (not one beyond the stencil, which
        // neither holds)
        newtonSolver onStencil(system, dict, true);
        newtonSolver onPattern(system, dict);
        const scalar diff = onPattern.jacobianDifference(onStencil);
        Info<< "Newton check jacobian: the pattern (" << onPattern.nColours_
            << " colours) against the whole stencil (" << onStencil.nColours_
            << " colours): ||J - J_stencil||_F/||J_stencil||_F = " << diff
            << endl;
    }

    if (!againstDifferences)
    {
        return;
    }

    // (the full coloured Jacobian as Newton's matrix: the one compared)
    dictionary d(dict);
    d.set("maxIter", 1);
    d.set("matrixFree", false);
    d.set("lagJacobian", 1);
    insertOptions("-snes_test_jacobian");
    newtonSolver solver(system, d);
    const result res = solver.solve();
    Info<< "Newton check jacobian: done (" << res.reason.c_str() << ")"
        << endl;
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * //

Foam::newtonSolver::newtonSolver
(
    newtonSystem& system,
    const dictionary& dict,
    const bool wholeStencil
)
:
    system_(system),
    nColours_(0),
    dict_(dict),
    tolerances_(system.groupNames().size(), 1e-8),
    looseTolerance_(0),
    maxIter_(dict.getOrDefault<label>("maxIter", 10)),
    matrixFree_(dict.getOrDefault<bool>("matrixFree", true)),
    lagJacobian_
    (
        dict.getOrDefault<label>("lagJacobian", matrixFree_ ? 5 : 1)
    ),
    rebuildLinearIts_
    (
        dict.getOrDefault<label>("rebuildLinearIterations", 10)
    ),
    lastRebuild_(0),
    stallSteps_(dict.getOrDefault<label>("stallSteps", 2)),
    stallRatio_(dict.getOrDefault<scalar>("stallRatio", 0.5)),
    fnorm0_(0),
    stallCheck_(true),
    petsc_(new petscData),
    monitor_(),
    stopCheck_(),
    stopped_(false),
    optionsChecked_(false),
    nEvaluations_(0),
    lastLinearIts_(0)
{
    initialise();

    const dictionary tolDict(dict.subOrEmptyDict("tolerance"));
    forAll(tolerances_, g)
    {
        tolerances_[g] =
            tolDict.getOrDefault<scalar>(system.groupNames()[g], 1e-8);
        if (!(tolerances_[g] > 0))
        {
            FatalIOErrorInFunction(tolDict)
                << "Newton tolerance " << system.groupNames()[g]
                << " must be > 0" << exit(FatalIOError, 2);
        }
    }
    if (maxIter_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Newton maxIter must be >= 1" << exit(FatalIOError, 2);
    }
    if (stallRatio_ < 0 || stallSteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Newton stallRatio must be >= 0, stallSteps >= 1"
            << exit(FatalIOError, 2);
    }
    if (lagJacobian_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Newton lagJacobian must be >= 1" << exit(FatalIOError, 2);
    }

    // The user's PETSc options, before any object reads the database
    const dictionary petscDict(dict.subOrEmptyDict("petsc"));
    std::ostringstream opts;
    for (const entry& e : petscDict)
    {
        if (e.isDict())
        {
            FatalIOErrorInFunction(petscDict)
                << "Newton.petsc: " << e.keyword() << " must be an option"
                << " and its value (e.g. ksp_type gmres;), not a dictionary"
                << exit(FatalIOError, 2);
        }
        petsc_->userOptions.append(e.keyword());
        opts << " -" << e.keyword().c_str();
        ITstream& is = e.stream();
        for (const token& t : is)
        {
            if (t.isWord())
            {
                opts << ' ' << t.wordToken().c_str();
            }
            else if (t.isString())
            {
                opts << ' ' << t.stringToken().c_str();
            }
            else if (t.isNumber())
            {
                opts << ' ' << t.number();
            }
        }
    }
    if (!petsc_->userOptions.empty())
    {
        Info<< "Newton: PETSc options" << opts.str().c_str() << endl;
        newtonCheck(PetscOptionsInsertString(nullptr, opts.str().c_str()));
    }

    const List<List<labelList>> columnCells(buildPattern(wholeStencil));

    petscData& p = *petsc_;

    // Coloured finite differences on the pattern. Each variable's columns
    // have colours of their own, found by colouring the cells on the graph
    // of the rows that variable reaches (smallest-last): a colouring of the
    // unknowns themselves found more colours (on case 2's 72x164 vessel,
    // with every pair over the whole stencil, 163 against 6 x 19)
    const label nVar = system_.nVar();
    const label nCells = system_.mesh().nCells();
    ISColoringValue* colours;
    newtonCheck(PetscMalloc1(nVar*nCells, &colours));
    PetscInt nColours = 0;
    forAll(columnCells, j)
    {
        Mat graph;
        createMatrix(columnCells[j], graph);
        MatColoring mc;
        ISColoring cellColouring;
        // (not from the options: the graphs need not be symmetric, which
        // smallest-last's column intersections allow and greedy's not)
        newtonCheck(MatColoringCreate(graph, &mc));
        newtonCheck(MatColoringSetType(mc, MATCOLORINGSL));
        newtonCheck(MatColoringSetDistance(mc, 2));
        newtonCheck(MatColoringApply(mc, &cellColouring));
        newtonCheck(MatColoringDestroy(&mc));
        newtonCheck(MatDestroy(&graph));
        PetscInt nLocalCells, nCellColours;
        const ISColoringValue* cellColours;
        newtonCheck
        (
            ISColoringGetColors
            (
                cellColouring, &nLocalCells, &nCellColours, &cellColours
            )
        );
        if (nLocalCells != nCells)
        {
            FatalErrorInFunction
                << "the colouring has " << label(nLocalCells)
                << " local cells, the mesh " << nCells << exit(FatalError);
        }
        if (nColours + nCellColours > PetscInt(IS_COLORING_MAX))
        {
            FatalErrorInFunction
                << "more colours than PETSc's " << label(IS_COLORING_MAX)
                << exit(FatalError);
        }
        for (label c = 0; c < nCells; ++c)
        {
            colours[nVar*c + j] = ISColoringValue(nColours + cellColours[c]);
        }
        nColours += nCellColours;
        newtonCheck(ISColoringDestroy(&cellColouring));
    }
    ISColoring iscoloring;
    newtonCheck
    (
        ISColoringCreate
        (
            PETSC_COMM_WORLD, nColours, nVar*nCells, colours,
            PETSC_OWN_POINTER, &iscoloring
        )
    );

    newtonCheck(MatFDColoringCreate(p.J, iscoloring, &p.fdc));
    newtonCheck
    (
        MatFDColoringSetFunction
        (
            p.fdc,
            // (void (*)(void) matches every function type)
            reinterpret_cast<PetscErrorCode(*)(void)>
            (
                reinterpret_cast<void(*)(void)>(snesFunction)
            ),
            this
        )
    );
    // Unknowns are scaled to order one: a step of 1.5e-8 of max(|x|, 1e-4)
    newtonCheck(MatFDColoringSetParameters(p.fdc, PETSC_DEFAULT, 1e-4));
    newtonCheck(MatFDColoringSetFromOptions(p.fdc));
    newtonCheck(MatFDColoringSetUp(p.J, iscoloring, p.fdc));
    newtonCheck(ISColoringDestroy(&iscoloring));

    nColours_ = nColours;
    PetscInt nGlobal;
    newtonCheck(VecGetSize(p.x, &nGlobal));
    Info<< "Newton: " << label(nGlobal) << " unknowns ("
        << system_.nVar() << " per cell), Jacobian by finite differences"
        << " in " << label(nColours) << " colours, rebuilt every "
        << lagJacobian_ << " steps; "
        << (
               matrixFree_
             ? "Newton-Krylov, preconditioned by the LU of the Jacobian"
             : "the LU of the Jacobian"
           )
        << endl;

    // SNES: Newton with line search; MUMPS LU unless the user says else
    newtonCheck(SNESCreate(PETSC_COMM_WORLD, &p.snes));
    newtonCheck(SNESSetType(p.snes, SNESNEWTONLS));
    newtonCheck(SNESSetFunction(p.snes, p.r, snesFunction, this));
    newtonCheck
    (
        SNESSetJacobian
        (
            p.snes, p.J, p.J, SNESComputeJacobianDefaultColor, p.fdc
        )
    );
    // (the lag is decided step by step in monitor())
    newtonCheck(SNESSetLagJacobian(p.snes, -2));
    // a failed linear solve is a poor direction, not a failed solve: the
    // line search takes what it can, and the next step rebuilds
    newtonCheck(SNESSetMaxLinearSolveFailures(p.snes, maxIter_ + 1));
    KSP ksp;
    PC pc;
    newtonCheck(SNESGetKSP(p.snes, &ksp));
    if (matrixFree_)
    {
        // the operator by differences of F, the matrix above preconditions
        newtonCheck(SNESSetUseMatrixFree(p.snes, PETSC_TRUE, PETSC_FALSE));
        newtonCheck(KSPSetType(ksp, KSPGMRES));
        newtonCheck
        (
            KSPSetTolerances(ksp, 1e-3, PETSC_DEFAULT, PETSC_DEFAULT, 100)
        );
    }
    else
    {
        newtonCheck(KSPSetType(ksp, KSPPREONLY));
    }
    newtonCheck(KSPGetPC(ksp, &pc));
    newtonCheck(PCSetType(pc, PCLU));
    newtonCheck(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    newtonCheck(SNESSetTolerances(p.snes, 0, 0, 0, maxIter_, 1000000000));
    newtonCheck
    (
        SNESSetConvergenceTest(p.snes, snesConverged, this, nullptr)
    );
    newtonCheck(SNESMonitorSet(p.snes, snesMonitor, this, nullptr));
    newtonUserCheck(dict_, SNESSetFromOptions(p.snes));
}


Foam::newtonSolver::~newtonSolver()
{
    petscData& p = *petsc_;
    if (p.snes) SNESDestroy(&p.snes);
    if (p.lu) KSPDestroy(&p.lu);
    if (p.Jmf) MatDestroy(&p.Jmf);
    if (p.base) VecDestroy(&p.base);
    if (p.b) VecDestroy(&p.b);
    if (p.y) VecDestroy(&p.y);
    if (p.fdc) MatFDColoringDestroy(&p.fdc);
    if (p.J) MatDestroy(&p.J);
    if (p.x) VecDestroy(&p.x);
    if (p.r) VecDestroy(&p.r);
}


// * * * * * * * * * * * * * * * * Sparsity * * * * * * * * * * * * * * * * //

namespace
{

void createMatrix(const Foam::List<Foam::labelList>& rowCols, Mat& M)
{
    using namespace Foam;
    // Preallocate and set the pattern (explicit zeros)
    const globalIndex rows(rowCols.size());
    const PetscInt nLocal = rowCols.size();
    std::vector<PetscInt> dnnz(nLocal, 0), onnz(nLocal, 0);
    forAll(rowCols, i)
    {
        for (const label g : rowCols[i])
        {
            ++(rows.isLocal(g) ? dnnz[i] : onnz[i]);
        }
    }
    newtonCheck(MatCreate(PETSC_COMM_WORLD, &M));
    newtonCheck
    (
        MatSetSizes(M, nLocal, nLocal, PETSC_DETERMINE, PETSC_DETERMINE)
    );
    newtonCheck(MatSetType(M, MATAIJ));
    newtonCheck(MatSeqAIJSetPreallocation(M, 0, dnnz.data()));
    newtonCheck(MatMPIAIJSetPreallocation(M, 0, dnnz.data(), 0, onnz.data()));
    newtonCheck(MatSetOption(M, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));

    std::vector<PetscInt> cols;
    std::vector<PetscScalar> zeros;
    forAll(rowCols, i)
    {
        const PetscInt row = rows.toGlobal(i);
        cols.assign(rowCols[i].begin(), rowCols[i].end());
        zeros.assign(cols.size(), 0.0);
        newtonCheck
        (
            MatSetValues
            (
                M, 1, &row, PetscInt(cols.size()), cols.data(),
                zeros.data(), INSERT_VALUES
            )
        );
    }
    newtonCheck(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY));
    newtonCheck(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY));
}

} // End anonymous namespace


Foam::List<Foam::List<Foam::labelList>>
Foam::newtonSolver::buildPattern(const bool wholeStencil)
{
    const fvMesh& mesh = system_.mesh();
    const label nCells = mesh.nCells();
    const label nVar = system_.nVar();

    if (system_.stencilLayers() != 2)
    {
        FatalErrorInFunction
            << "only a two-layer stencil is implemented"
            << exit(FatalError);
    }

    const globalIndex cells(nCells);
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    // Face neighbours of each cell (and the cell), global numbers
    List<DynamicList<label>> ring1(nCells);
    forAll(ring1, c)
    {
        ring1[c].append(cells.toGlobal(c));
    }
    forAll(nei, f)
    {
        ring1[own[f]].append(cells.toGlobal(nei[f]));
        ring1[nei[f]].append(cells.toGlobal(own[f]));
    }

    // Across coupled patches: the neighbour cell's global number through a
    // field of global numbers (exact in double below 2^53)
    volScalarField gid(cellFlags(mesh, "newtonGlobalCell"));
    forAll(gid, c)
    {
        gid[c] = cells.toGlobal(c);
    }
    gid.correctBoundaryConditions();

    const fvPatchList& patches = mesh.boundary();
    List<labelList> nbrCells(patches.size());
    forAll(patches, patchi)
    {
        if (!patches[patchi].coupled())
        {
            continue;
        }
        const scalarField nbrGid
        (
            gid.boundaryField()[patchi].patchNeighbourField()
        );
        const labelUList& fc = patches[patchi].faceCells();
        nbrCells[patchi].setSize(fc.size());
        forAll(fc, i)
        {
            const label g = label(nbrGid[i] + 0.5);
            nbrCells[patchi][i] = g;
            ring1[fc[i]].append(g);
        }
    }
    forAll(ring1, c)
    {
        // unique
        labelHashSet s(ring1[c]);
        ring1[c] = s.sortedToc();
    }

    // The first ring of cells on other ranks, sent across processor patches
    Map<labelList> remoteRing1;
    if (Pstream::parRun())
    {
        PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
        forAll(patches, patchi)
        {
            const polyPatch& pp = patches[patchi].patch();
            if (isA<processorPolyPatch>(pp))
            {
                const labelUList& fc = patches[patchi].faceCells();
                List<labelList> send(fc.size());
                forAll(fc, i)
                {
                    send[i] = ring1[fc[i]];
                }
                UOPstream toNbr
                (
                    refCast<const processorPolyPatch>(pp).neighbProcNo(),
                    pBufs
                );
                toNbr << send;
            }
        }
        pBufs.finishedSends();
        forAll(patches, patchi)
        {
            const polyPatch& pp = patches[patchi].patch();
            if (isA<processorPolyPatch>(pp))
            {
                UIPstream fromNbr
                (
                    refCast<const processorPolyPatch>(pp).neighbProcNo(),
                    pBufs
                );
                List<labelList> recv(fromNbr);
                forAll(recv, i)
                {
                    remoteRing1.set(nbrCells[patchi][i], recv[i]);
                }
            }
        }
    }

    // Second ring: the first rings of the first ring
    const label start = cells.localStart();
    List<labelList> ring2(nCells);
    forAll(ring2, c)
    {
        labelHashSet s;
        for (const label g : ring1[c])
        {
            if (cells.isLocal(g))
            {
                s.insert(ring1[g - start]);
            }
            else
            {
                const auto iter = remoteRing1.cfind(g);
                if (iter.found())
                {
                    s.insert(*iter);
                }
                else
                {
                    // a coupled neighbour that is not across a processor
                    // patch and not local cannot happen
                    FatalErrorInFunction
                        << "cell " << g << " of another rank is not across"
                        << " a processor patch" << exit(FatalError);
                }
            }
        }
        ring2[c] = s.sortedToc();
    }

    // Cells with a face on a boundary patch whose values are not the
    // cell's own (not coupled, not a constraint: wedge, empty, symmetry),
    // and their face neighbours
    volScalarField onBoundary(cellFlags(mesh, "newtonOnBoundary"));
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi].patch();
        if (patches[patchi].coupled() || polyPatch::constraintType(pp.type()))
        {
            continue;
        }
        for (const label c : patches[patchi].faceCells())
        {
            onBoundary[c] = 1;
        }
    }
    onBoundary.correctBoundaryConditions();
    boolList near(nCells);
    forAll(near, c)
    {
        near[c] = onBoundary[c] > 0.5;
    }
    forAll(nei, f)
    {
        near[nei[f]] = near[nei[f]] || onBoundary[own[f]] > 0.5;
        near[own[f]] = near[own[f]] || onBoundary[nei[f]] > 0.5;
    }
    forAll(patches, patchi)
    {
        if (patches[patchi].coupled())
        {
            const scalarField nbr
            (
                onBoundary.boundaryField()[patchi].patchNeighbourField()
            );
            const labelUList& fc = patches[patchi].faceCells();
            forAll(fc, i)
            {
                near[fc[i]] = near[fc[i]] || nbr[i] > 0.5;
            }
        }
    }

    // Which pair of unknowns reaches how far
    const List<SquareMatrix<label>> reach
    (
        couplingTable(system_, wholeStencil)
    );

    // The Jacobian's rows, and for each column variable the cells of the
    // rows it reaches (the graphs the colouring is of)
    List<labelList> rowCols(nVar*nCells);
    List<List<labelList>> columnCells(nVar, List<labelList>(nCells));
    DynamicList<label> cols;
    forAll(ring2, c)
    {
        const label self = cells.toGlobal(c);
        const labelList& r1 = ring1[c];
        labelList dist(ring2[c].size());
        forAll(ring2[c], k)
        {
            const label g = ring2[c][k];
            dist[k] =
                g == self ? 0
              : std::binary_search(r1.begin(), r1.end(), g) ? 1
              : 2;
        }
        const SquareMatrix<label>& L = reach[near[c]];
        for (label i = 0; i < nVar; ++i)
        {
            cols.clear();
            forAll(ring2[c], k)
            {
                for (label j = 0; j < nVar; ++j)
                {
                    if (dist[k] <= L(i, j))
                    {
                        cols.append(nVar*ring2[c][k] + j);
                    }
                }
            }
            rowCols[nVar*c + i] = cols;
        }
        for (label j = 0; j < nVar; ++j)
        {
            label maxReach = -1;
            for (label i = 0; i < nVar; ++i)
            {
                maxReach = max(maxReach, L(i, j));
            }
            cols.clear();
            forAll(ring2[c], k)
            {
                if (dist[k] <= maxReach)
                {
                    cols.append(ring2[c][k]);
                }
            }
            columnCells[j][c] = cols;
        }
    }

    petscData& p = *petsc_;
    p.nLocal = nVar*nCells;
    createMatrix(rowCols, p.J);
    newtonCheck(MatCreateVecs(p.J, &p.x, &p.r));
    return columnCells;
}


// * * * * * * * * * * * * * * * * Callbacks * * * * * * * * * * * * * * * //

void Foam::newtonSolver::formFunction(const double* x, double* F)
{
    const label n = petsc_->nLocal;
    scalarField xs(n), Fs(n);
    for (label i = 0; i < n; ++i)
    {
        xs[i] = x[i];
    }
    system_.setState(xs);
    system_.residual(Fs);
    for (label i = 0; i < n; ++i)
    {
        F[i] = Fs[i];
    }
    ++nEvaluations_;
}


Foam::scalarList Foam::newtonSolver::groupNorms(const scalarField& F) const
{
    const label nVar = system_.nVar();
    scalarList norms(system_.groupNames().size(), Zero);
    forAll(F, i)
    {
        const label g = system_.group(i % nVar);
        norms[g] = max(norms[g], mag(F[i]));
    }
    forAll(norms, g)
    {
        reduce(norms[g], maxOp<scalar>());
    }
    return norms;
}


bool Foam::newtonSolver::converged(const scalarList& norms) const
{
    forAll(norms, g)
    {
        if (!(norms[g] < max(tolerances_[g], looseTolerance_)))
        {
            return false;
        }
    }
    return true;
}


bool Foam::newtonSolver::convergedAt(const double* F, label n)
{
    scalarField Fs(n);
    for (label i = 0; i < n; ++i)
    {
        Fs[i] = F[i];
    }
    return converged(groupNorms(Fs));
}


bool Foam::newtonSolver::stopRequested()
{
    if (!stopped_ && stopCheck_)
    {
        stopped_ = stopCheck_();
    }
    return stopped_;
}


bool Foam::newtonSolver::stalled(const label it, const scalar fnorm)
{
    if (it == 0)
    {
        fnorm0_ = fnorm;
        return false;
    }
    return stallCheck_ && it == stallSteps_ && fnorm > stallRatio_*fnorm0_;
}


void Foam::newtonSolver::monitor(label it, scalar fnorm)
{
    petscData& p = *petsc_;
    Vec F;
    newtonCheck(SNESGetFunction(p.snes, &F, nullptr, nullptr));
    const PetscScalar* Fa;
    newtonCheck(VecGetArrayRead(F, &Fa));
    scalarField Fs(p.nLocal);
    forAll(Fs, i)
    {
        Fs[i] = Fa[i];
    }
    newtonCheck(VecRestoreArrayRead(F, &Fa));

    PetscInt lits;
    newtonCheck(SNESGetLinearSolveIterations(p.snes, &lits));
    const label stepLits = label(lits) - lastLinearIts_;
    lastLinearIts_ = label(lits);

    if (it >= 1 && !optionsChecked_)
    {
        checkOptionsUsed();
    }
    if
    (
        it >= 1
     && (it - lastRebuild_ >= lagJacobian_ || stepLits > rebuildLinearIts_)
    )
    {
        // the Jacobian at this iterate, for the next step
        newtonCheck(SNESSetLagJacobian(p.snes, -2));
        lastRebuild_ = it;
    }
    if (monitor_)
    {
        monitor_(label(it), fnorm, groupNorms(Fs), stepLits);
    }
}


void Foam::newtonSolver::checkOptionsUsed()
{
    optionsChecked_ = true;
    PetscInt n;
    char** names;
    char** values;
    newtonCheck(PetscOptionsLeftGet(nullptr, &n, &names, &values));
    wordList unused;
    for (PetscInt i = 0; i < n; ++i)
    {
        const word name(names[i]);
        if (petsc_->userOptions.found(name))
        {
            unused.append(name);
        }
    }
    newtonCheck(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
    if (!unused.empty())
    {
        // bad input: exit code 2
        FatalIOErrorInFunction(dict_)
            << "Newton.petsc: PETSc did not use the option(s) "
            << unused << " (unknown, or not for the chosen solver types);"
            << " correct or remove them in system/fvSolution";
        finalise();
        granularIteration::exitBadInput();
    }
}


void Foam::newtonSolver::checkSetup()
{
    // One Newton step from the current state: PETSc reads every option on
    // the way (the factorisation's at its set-up, the viewers' at the
    // solve's end)
    petscData& p = *petsc_;
    newtonCheck(SNESSetTolerances(p.snes, 0, 0, 0, 1, 1000000000));
    const result res = solve();
    newtonCheck(SNESSetTolerances(p.snes, 0, 0, 0, maxIter_, 1000000000));
    Info<< "Newton: settings checked (one step: " << res.linearIterations
        << " linear iterations, " << res.reason.c_str() << ")" << endl;
}


void Foam::newtonSolver::evaluate(scalarField& F)
{
    scalarField x(petsc_->nLocal);
    system_.getState(x);
    F.setSize(x.size());
    // a trial state (a predictor) may put a cell where the residual is not
    // finite: a NaN norm, not a trapped exception, as inside a solve
    const untrappedFpe untrapped;
    formFunction(x.cdata(), F.data());
}


// * * * * * * * * * * * * * * Bordered solves  * * * * * * * * * * * * * //

namespace
{

void copyIn(const Foam::scalarField& f, Vec v)
{
    PetscScalar* a;
    newtonCheck(VecGetArray(v, &a));
    forAll(f, i)
    {
        a[i] = f[i];
    }
    newtonCheck(VecRestoreArray(v, &a));
}


void copyOut(Vec v, Foam::scalarField& f)
{
    PetscInt n;
    newtonCheck(VecGetLocalSize(v, &n));
    f.setSize(n);
    const PetscScalar* a;
    newtonCheck(VecGetArrayRead(v, &a));
    forAll(f, i)
    {
        f[i] = a[i];
    }
    newtonCheck(VecRestoreArrayRead(v, &a));
}

} // End anonymous namespace


void Foam::newtonSolver::factorJacobian()
{
    petscData& p = *petsc_;
    scalarField xs(p.nLocal);
    system_.getState(xs);
    copyIn(xs, p.x);

    const untrappedFpe untrapped;
    newtonCheck(MatFDColoringApply(p.J, p.fdc, p.x, this));
    if (!p.lu)
    {
        // GMRES on J applied by differences of F, preconditioned by the
        // MUMPS LU of the coloured J (as the SNES's Newton-Krylov)
        newtonCheck(MatCreateMFFD(PETSC_COMM_WORLD, p.nLocal, p.nLocal,
            PETSC_DETERMINE, PETSC_DETERMINE, &p.Jmf));
        newtonCheck
        (
            MatMFFDSetFunction
            (
                p.Jmf,
                [](void* ctx, Vec x, Vec F) -> PetscErrorCode
                {
                    return snesFunction(nullptr, x, F, ctx);
                },
                this
            )
        );
        newtonCheck(VecDuplicate(p.x, &p.base));
        newtonCheck(VecDuplicate(p.x, &p.b));
        newtonCheck(VecDuplicate(p.x, &p.y));
        newtonCheck(KSPCreate(PETSC_COMM_WORLD, &p.lu));
        newtonCheck(KSPSetType(p.lu, KSPGMRES));
        newtonCheck(KSPSetTolerances(p.lu, 1e-6, 1e-30, PETSC_DEFAULT, 100));
        PC pc;
        newtonCheck(KSPGetPC(p.lu, &pc));
        newtonCheck(PCSetType(pc, PCLU));
        newtonCheck(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
        // a singular J (at a fold) is a bad step, not a fatal error
        newtonCheck(KSPSetErrorIfNotConverged(p.lu, PETSC_FALSE));
    }
    newtonCheck(KSPSetOperators(p.lu, p.Jmf, p.J));
    // (the operator's base is set by linearise)
    newtonCheck(MatMFFDSetBase(p.Jmf, p.x, nullptr));
    PC pc;
    newtonCheck(KSPGetPC(p.lu, &pc));
    newtonCheck(PCSetUp(pc));
    // the differences left the fields at a perturbed state
    system_.setState(xs);
}


Foam::scalar Foam::newtonSolver::jacobianDifference(newtonSolver& stencil)
{
    petscData& p = *petsc_;
    petscData& q = *stencil.petsc_;
    scalarField xs(p.nLocal);
    system_.getState(xs);
    copyIn(xs, p.x);
    copyIn(xs, q.x);
    {
        const untrappedFpe untrapped;
        newtonCheck(MatFDColoringApply(p.J, p.fdc, p.x, this));
        newtonCheck(MatFDColoringApply(q.J, q.fdc, q.x, &stencil));
    }
    system_.setState(xs);

    // (this pattern is a subset of the stencil's)
    Mat D;
    newtonCheck(MatDuplicate(q.J, MAT_COPY_VALUES, &D));
    newtonCheck(MatAXPY(D, -1.0, p.J, SUBSET_NONZERO_PATTERN));
    PetscReal normD, normJ;
    newtonCheck(MatNorm(D, NORM_FROBENIUS, &normD));
    newtonCheck(MatNorm(q.J, NORM_FROBENIUS, &normJ));
    newtonCheck(MatDestroy(&D));
    return normD/max(normJ, VSMALL);
}


void Foam::newtonSolver::linearise(const scalarField& F)
{
    petscData& p = *petsc_;
    scalarField xs(p.nLocal);
    system_.getState(xs);
    copyIn(xs, p.base);
    copyIn(F, p.r);
    newtonCheck(MatMFFDSetBase(p.Jmf, p.base, p.r));
}


Foam::label Foam::newtonSolver::solveJacobian
(
    const scalarField& b,
    scalarField& y
)
{
    petscData& p = *petsc_;
    scalarField xs(p.nLocal);
    system_.getState(xs);
    copyIn(b, p.b);
    const untrappedFpe untrapped;
    newtonCheck(KSPSolve(p.lu, p.b, p.y));
    PetscInt its;
    newtonCheck(KSPGetIterationNumber(p.lu, &its));
    copyOut(p.y, y);
    // the differences left the fields at a perturbed state
    system_.setState(xs);
    return label(its);
}


// * * * * * * * * * * * * * * * * * Solve * * * * * * * * * * * * * * * * //

Foam::newtonSolver::result Foam::newtonSolver::solve()
{
    petscData& p = *petsc_;

    scalarField xs(p.nLocal);
    system_.getState(xs);
    PetscScalar* xa;
    newtonCheck(VecGetArray(p.x, &xa));
    forAll(xs, i)
    {
        xa[i] = xs[i];
    }
    newtonCheck(VecRestoreArray(p.x, &xa));

    lastLinearIts_ = 0;
    const label evals0 = nEvaluations_;
    // a new solve (a new d0) starts from a fresh Jacobian
    newtonCheck(SNESSetLagJacobian(p.snes, -2));
    lastRebuild_ = 0;
    // PETSc's line search and factorisations are not written for trapped
    // floating-point exceptions: a NaN residual is a failed step there
    {
        const untrappedFpe untrapped;
        if (!optionsChecked_ && !p.userOptions.empty())
        {
            // the first solve sets up the linear solver the options chose
            newtonUserCheck(dict_, SNESSolve(p.snes, nullptr, p.x));
        }
        else
        {
            newtonCheck(SNESSolve(p.snes, nullptr, p.x));
        }
    }

    // leave the system at the final iterate
    const PetscScalar* xr;
    newtonCheck(VecGetArrayRead(p.x, &xr));
    forAll(xs, i)
    {
        xs[i] = xr[i];
    }
    newtonCheck(VecRestoreArrayRead(p.x, &xr));
    system_.setState(xs);

    if (!optionsChecked_)
    {
        checkOptionsUsed();
    }

    result res;
    SNESConvergedReason reason;
    PetscInt its, lits;
    newtonCheck(SNESGetConvergedReason(p.snes, &reason));
    newtonCheck(SNESGetIterationNumber(p.snes, &its));
    newtonCheck(SNESGetLinearSolveIterations(p.snes, &lits));
    res.converged = reason > 0;
    res.stalled = (reason == SNES_DIVERGED_DTOL);
    res.stopped = stopped_ && !res.converged;
    res.iterations = its;
    res.linearIterations = lits;
    res.residualEvaluations = nEvaluations_ - evals0;
    res.reason = res.stopped ? "STOPPED_ON_REQUEST" : SNESConvergedReasons[reason];
    return res;
}


// ************************************************************************* //
