#include "NewtonVessel.H"
#include "fvCFD.H"
#include "upwind.H"
#include "vesselNewton.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace vesselAlgorithms
{
    defineTypeNameAndDebug(Newton, 0);
    addToRunTimeSelectionTable(vesselAlgorithm, Newton, fields);
}
}


Foam::vesselAlgorithms::Newton::Newton(const vesselAlgorithmFields& fields)
:
    vesselAlgorithm(fields)
{}


int Foam::vesselAlgorithms::Newton::check()
{
    return granularNewton::solveVessel(fields_.vessel, true);
}


int Foam::vesselAlgorithms::Newton::solve()
{
    const vesselFields& v = fields_.vessel;

    const int rc = granularNewton::solveVessel(v);
    // (a failed run has ended the process with its exit code)

    // The names faceFractions.H, massBalance.H and balanceReport.H use
    const fvMesh& mesh = fields_.mesh;
    const volScalarField& alphaS = v.alphaS;
    const volScalarField& alphaF = v.alphaF;
    const surfaceScalarField& phiS = v.phiS;
    const surfaceScalarField& phiF = v.phiF;
    const dimensionedScalar& rhoS = v.rhoS;
    const dimensionedScalar& rhoF = v.rhoF;
    const volScalarField& sF = v.sF;
    const scalar sectorFraction = fields_.sectorFraction;

    #include "faceFractions.H"
    #include "massBalance.H"
    #include "balanceReport.H"

    return rc;
}


// ************************************************************************* //
