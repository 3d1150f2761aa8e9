#include "interphaseDrag.H"

Foam::autoPtr<Foam::interphaseDrag> Foam::interphaseDrag::New
(
    const dictionary& dict,
    const dimensionedScalar& rhoF,
    const dimensionedScalar& muF
)
{
    const word modelType(dict.get<word>("drag"));

    Info<< "Selecting interphase drag " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown interphase drag " << modelType << nl << nl
            << "Valid models are :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<interphaseDrag>(cstrIter()(dict, rhoF, muF));
}
