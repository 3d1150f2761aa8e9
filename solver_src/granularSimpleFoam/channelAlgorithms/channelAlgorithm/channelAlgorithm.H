/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::channelAlgorithm

Description
    The steady algorithm of granularSimpleFoam, selected at run time by
    system/fvSolution's `algorithm` entry:
    \verbatim
        algorithm   SIMPLE;     // SIMPLE (default) | Newton
    \endverbatim
    - SIMPLE: SIMPLE iterations (UEqn.H, PEqn.H), stopped by
      granularConvergenceControl;
    - Newton: Newton on PETSc with the continuation in d0 (granularNewton).

    solve() runs the algorithm and returns the solver's exit code; check()
    reads and checks its settings without solving (the solver's
    -checkSettings option, which `foamgran setup` runs): exit code 2 on bad
    input.

SourceFiles
    channelAlgorithm.C
\*---------------------------------------------------------------------------*/

#ifndef channelAlgorithm_H
#define channelAlgorithm_H

#include "volFields.H"
#include "surfaceFields.H"
#include "simpleControl.H"
#include "granularRheology.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

//- The fields and models of granularSimpleFoam's createFields.H
struct channelFields
{
    Time& runTime;
    fvMesh& mesh;
    simpleControl& simple;
    volVectorField& U;
    volScalarField& P_rgh;
    volScalarField& P;
    volScalarField& eta;
    surfaceScalarField& phi;
    granularRheology& rheology;
    const dimensionedScalar& rho;
    const volScalarField& gh;
    const label PRefCell;
    const scalar PRefValue;
    //- The largest boundary speed
    const scalar Uref;
};


class channelAlgorithm
{
protected:

    const channelFields fields_;

public:

    TypeName("channelAlgorithm");

    declareRunTimeSelectionTable
    (
        autoPtr,
        channelAlgorithm,
        fields,
        (const channelFields& fields),
        (fields)
    );

    explicit channelAlgorithm(const channelFields& fields)
    :
        fields_(fields)
    {}

    //- The algorithm named by system/fvSolution's `algorithm` (default
    //  SIMPLE); an unknown name is bad input, exit code 2
    static autoPtr<channelAlgorithm> New(const channelFields& fields);

    virtual ~channelAlgorithm() = default;

    //- Check the settings without solving; the exit code (0: usable)
    virtual int check() = 0;

    //- Solve the steady problem; the exit code (0, 3 DIVERGED)
    virtual int solve() = 0;
};

} // End namespace Foam

#endif
