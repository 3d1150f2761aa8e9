/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::vesselAlgorithms::SIMPLE

Description
    The segregated (IPSA-like) outer iteration of granularTwoPhaseFoam; one
    "time" step is one outer iteration:
      1. drag k' from the closure,
      2. momentum matrices of both phases (UEqns.H, optional predictor),
      3. shared pore pressure p_rgh from the summed volumetric continuity,
         the drag coupling eliminated cell by cell (pEqn.H),
      4. solid fraction from solid continuity: r_s transport with implicit
         phase pressure (alphaEqn.H), or a correction of the bed stress
         r_s P (bedStressEqn.H, SIMPLE.bedStressCorrection), bounded in
         [0, alphaMax],
      5. P from the EOS, eta from the rheology (frictional walls via eta's
         boundary conditions).
    The stopping rule, the accelerator and the damping are classes of
    granularModels/solverControl (createOuterControls.H), the optional
    continuation in d0 is SIMPLE.thresholdContinuation (startContinuation.H,
    continuationStage.H). A NaN or a velocity above divergenceFactor x
    U_ref stops the run with exit code 3 without writing.

SourceFiles
    SIMPLEVessel.C
\*---------------------------------------------------------------------------*/

#ifndef vesselAlgorithms_SIMPLE_H
#define vesselAlgorithms_SIMPLE_H

#include "vesselAlgorithm.H"

namespace Foam
{
namespace vesselAlgorithms
{

class SIMPLE
:
    public vesselAlgorithm
{
public:

    TypeName("SIMPLE");

    explicit SIMPLE(const vesselAlgorithmFields& fields);

    virtual ~SIMPLE() = default;

    //- SIMPLE has no settings beyond those OpenFOAM reads on construction
    virtual int check()
    {
        return 0;
    }

    virtual int solve();
};

} // End namespace vesselAlgorithms
} // End namespace Foam

#endif

// ************************************************************************* //
