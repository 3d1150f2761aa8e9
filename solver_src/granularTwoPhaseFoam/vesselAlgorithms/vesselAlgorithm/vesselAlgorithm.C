#include "vesselAlgorithm.H"
#include "iterationMarkers.H"

namespace Foam
{
    defineTypeNameAndDebug(vesselAlgorithm, 0);
    defineRunTimeSelectionTable(vesselAlgorithm, fields);
}


Foam::autoPtr<Foam::vesselAlgorithm> Foam::vesselAlgorithm::New
(
    const vesselAlgorithmFields& fields
)
{
    const dictionary& dict = fields.mesh.solutionDict();
    const word name(dict.getOrDefault<word>("algorithm", "SIMPLE"));

    auto cstrIter = fieldsConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "algorithm " << name << " is unknown; give one of "
            << fieldsConstructorTablePtr_->sortedToc()
            << " in system/fvSolution";
        granularIteration::exitBadInput();
    }

    Info<< "Steady algorithm: " << name << nl << endl;
    return cstrIter()(fields);
}


// ************************************************************************* //
