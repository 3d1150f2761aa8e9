#include "channelAlgorithm.H"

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
        // bad input: exit code 2 (v1912's IOerror::exit always ends with 1)
        FatalIOErrorInFunction(dict)
            << "algorithm " << name << " is unknown; give one of "
            << fieldsConstructorTablePtr_->sortedToc()
            << " in system/fvSolution";
        Perr<< nl << FatalIOError << nl << "FOAM exiting" << nl << endl;
        UPstream::exit(2);
    }

    Info<< "Steady algorithm: " << name << nl << endl;
    return cstrIter()(fields);
}


// ************************************************************************* //
