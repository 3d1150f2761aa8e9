/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::vesselAlgorithms::Newton

Description
    The vessel's steady two-fluid problem by Newton on PETSc, with the
    continuation in d0 for a regularised rheology: granularNewton's
    vesselNewtonSystem, newtonSolver and thresholdContinuation, set by
    system/fvSolution's Newton dictionary. At the end, the mass balances
    and the port flows of the result (massBalance.H, balanceReport.H), as
    the SIMPLE loop prints them.

SourceFiles
    NewtonVessel.C
\*---------------------------------------------------------------------------*/

#ifndef vesselAlgorithms_Newton_H
#define vesselAlgorithms_Newton_H

#include "vesselAlgorithm.H"

namespace Foam
{
namespace vesselAlgorithms
{

class Newton
:
    public vesselAlgorithm
{
public:

    TypeName("Newton");

    explicit Newton(const vesselAlgorithmFields& fields);

    virtual ~Newton() = default;

    //- The PETSc solver built from the Newton dictionary and one step
    //  taken from the initial fields, nothing written
    virtual int check();

    virtual int solve();
};

} // End namespace vesselAlgorithms
} // End namespace Foam

#endif

// ************************************************************************* //
