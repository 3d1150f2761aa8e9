#include "channelAlgorithm.H"
#include "iterationMarkers.H"

namespace Foam
{
    defineTypeNameAndDebug(channelAlgorithm, 0);
    defineRunTimeSelectionTable(channelAlgorithm, fields);
}


Foam::autoPtr<Foam::channelAlgorithm> Foam::channelAlgorithm::New
(
    const channelFields& fields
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
