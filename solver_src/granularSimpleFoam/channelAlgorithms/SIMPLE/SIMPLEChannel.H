/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::channelAlgorithms::SIMPLE

Description
    SIMPLE iterations for granularSimpleFoam: the momentum predictor
    (UEqn.H), the P_rgh equation (PEqn.H), then eta from the rheology,
    under-relaxed. The stopping rule (granularConvergenceControl) judges
    the changes over an iteration, since OpenFOAM's normalised residuals
    say little when the exact answer is P_rgh = 0 (a frictionless column):
    the run ends, writing the result, when
        max|P - P_prev| / max|P| < SIMPLE.convergence.P  and
        max|U - U_prev| / U_ref   < SIMPLE.convergence.U
    hold for nConverged consecutive iterations. A NaN or a velocity above
    divergenceFactor x U_ref stops the run with exit code 3 without
    writing, so the last written time is the last good one.

SourceFiles
    SIMPLEChannel.C
\*---------------------------------------------------------------------------*/

#ifndef channelAlgorithms_SIMPLE_H
#define channelAlgorithms_SIMPLE_H

#include "channelAlgorithm.H"

namespace Foam
{
namespace channelAlgorithms
{

class SIMPLE
:
    public channelAlgorithm
{
public:

    TypeName("SIMPLE");

    explicit SIMPLE(const channelFields& fields);

    virtual ~SIMPLE() = default;

    //- SIMPLE has no settings beyond those OpenFOAM reads on construction
    virtual int check()
    {
        return 0;
    }

    virtual int solve();
};

} // End namespace channelAlgorithms
} // End namespace Foam

#endif
