#include "granularRheology.H"

Foam::autoPtr<Foam::granularRheology> Foam::granularRheology::New
(
    const dictionary& dict,
    const volVectorField& U,
    const volScalarField& P,
    const dimensionedScalar& rho
)
{
    const word modelType(dict.get<word>("rheology"));

    Info<< "Selecting granular rheology " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown granular rheology " << modelType << nl << nl
            << "Valid rheologies are :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<granularRheology>(cstrIter()(dict, U, P, rho));
}
