#include "NewtonChannel.H"
#include "granularNewton.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace channelAlgorithms
{
    defineTypeNameAndDebug(Newton, 0);
    addToRunTimeSelectionTable(channelAlgorithm, Newton, fields);
}
}


Foam::channelAlgorithms::Newton::Newton(const channelFields& fields)
:
    channelAlgorithm(fields)
{}


int Foam::channelAlgorithms::Newton::run(const bool checkSettings)
{
    const channelFields& f = fields_;
    return granularNewton::solveChannel
    (
        f.runTime, f.U, f.P_rgh, f.P, f.eta, f.phi, f.rheology, f.rho, f.gh,
        checkSettings
    );
}


// ************************************************************************* //
