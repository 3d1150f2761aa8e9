#include "solidPressureModel.H"

Foam::autoPtr<Foam::solidPressureModel>
Foam::solidPressureModel::New(const dictionary& dict)
{
    const word modelType(dict.get<word>("solidPressureModel"));

    Info<< "Selecting solid pressure model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown solidPressureModel " << modelType << nl << nl
            << "Valid models are :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<solidPressureModel>(cstrIter()(dict));
}
