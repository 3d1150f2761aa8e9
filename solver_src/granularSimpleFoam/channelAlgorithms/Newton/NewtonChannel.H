/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::channelAlgorithms::Newton

Description
    The channel's steady problem by Newton on PETSc, with the continuation
    in d0 for a regularised rheology: granularNewton's channelNewtonSystem,
    newtonSolver and thresholdContinuation, set by system/fvSolution's
    Newton dictionary.

    check() builds the PETSc solver from that dictionary, computes the
    Jacobian of the initial fields and sets up the linear solver (the
    factorisation) without solving: an unknown PETSc option, one for
    another solver type, or an unknown solver name is bad input (exit
    code 2).

SourceFiles
    NewtonChannel.C
\*---------------------------------------------------------------------------*/

#ifndef channelAlgorithms_Newton_H
#define channelAlgorithms_Newton_H

#include "channelAlgorithm.H"

namespace Foam
{
namespace channelAlgorithms
{

class Newton
:
    public channelAlgorithm
{
    //- granularNewton's channel run, or only the check of its settings
    int run(const bool checkSettings);

public:

    TypeName("Newton");

    explicit Newton(const channelFields& fields);

    virtual ~Newton() = default;

    virtual int check()
    {
        return run(true);
    }

    virtual int solve()
    {
        return run(false);
    }
};

} // End namespace channelAlgorithms
} // End namespace Foam

#endif
