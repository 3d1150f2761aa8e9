/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::vesselAlgorithm

Description
    The steady algorithm of granularTwoPhaseFoam, selected at run time by
    system/fvSolution's `algorithm` entry:
    \verbatim
        algorithm   SIMPLE;     // SIMPLE (default) | Newton
    \endverbatim
    - SIMPLE: the segregated outer iteration (UEqns.H, pEqn.H, alphaEqn.H
      or bedStressEqn.H), stopped by granularConvergenceControl, with the
      optional continuation in d0 (SIMPLE.thresholdContinuation);
    - Newton: Newton on PETSc with its own continuation in d0
      (granularNewton's vesselNewtonSystem, the Newton dictionary).

    solve() runs the algorithm and returns the solver's exit code; check()
    reads and checks its settings without solving (the solver's
    -checkSettings option, which `foamgran setup` runs). An unknown
    `algorithm`, or a PETSc option Newton's solver rejects or does not use,
    is bad input: one line, exit code 2.

SourceFiles
    vesselAlgorithm.C
\*---------------------------------------------------------------------------*/

#ifndef vesselAlgorithm_H
#define vesselAlgorithm_H

#include "vesselFields.H"
#include "simpleControl.H"
#include "IOdictionary.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

//- What granularTwoPhaseFoam's createFields.H, createSources.H and
//  createVelocityScale.H build, by reference: the fields, models and
//  boundary rules that both algorithms take (granularNewton's vesselFields,
//  all that Newton needs), and what the SIMPLE outer loop takes besides
struct vesselAlgorithmFields
{
    //- The fields, the models and the boundary rules
    const vesselFields vessel;

    fvMesh& mesh;
    simpleControl& simple;

    //- The models as createFields.H holds them (the include snippets of
    //  the SIMPLE loop call rheology->, eos->, drag->)
    autoPtr<granularRheology>& rheology;
    autoPtr<solidPressureModel>& eos;
    autoPtr<interphaseDrag>& drag;

    //- Reference cell and value of p_rgh
    const label pRefCell;
    const scalar pRefValue;
    //- Upper bound of the solid fraction (solid.alphaMax)
    const scalar alphaMax;
    //- Sector of the full revolution that the mesh holds
    const scalar sectorFraction;

    // The SIMPLE loop's solid-continuity controls (SIMPLE.maxDeltaAlpha,
    // bedStressCorrection, startup)
    const scalar maxDeltaAlpha;
    const bool bedStressCorrection;
    const label startupIterations;
    const scalar startupRelax;
    const scalar startupMaxDeltaAlpha;

    // The SIMPLE loop's continuation in d0 (SIMPLE.thresholdContinuation):
    // the current stage, its settings, and the state written with the
    // fields (<time>/uniform/continuation)
    scalar& d0Stage;
    const scalar d0Factor;
    const scalar stageRelaxU;
    const scalar stageRelaxAlpha;
    IOdictionary& continuationState;
    label& stageIndex;
    const bool continuationResumed;

    //- The velocity scale, written with a kept stage
    //  (<time>/uniform/velocityScale)
    IOdictionary& velocityScale;
};


class vesselAlgorithm
{
protected:

    const vesselAlgorithmFields fields_;

public:

    TypeName("vesselAlgorithm");

    declareRunTimeSelectionTable
    (
        autoPtr,
        vesselAlgorithm,
        fields,
        (const vesselAlgorithmFields& fields),
        (fields)
    );

    explicit vesselAlgorithm(const vesselAlgorithmFields& fields)
    :
        fields_(fields)
    {}

    //- The algorithm named by system/fvSolution's `algorithm` (default
    //  SIMPLE); an unknown name is bad input, exit code 2
    static autoPtr<vesselAlgorithm> New(const vesselAlgorithmFields& fields);

    virtual ~vesselAlgorithm() = default;

    //- Read and check the algorithm's settings without solving or writing
    //  (the solver's -checkSettings, which `foamgran setup` runs); 0, or
    //  the process ends with exit code 2 on bad input
    virtual int check() = 0;

    //- Solve the steady problem; the exit code (0, 3 DIVERGED)
    virtual int solve() = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
