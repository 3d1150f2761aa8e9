/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "outerDamping.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::outerDamping> Foam::outerDamping::New
(
    const dictionary& simpleDict,
    const dictionary& resumed
)
{
    const word dampingType(simpleDict.getOrDefault<word>("damping", "none"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(dampingType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(simpleDict)
            << "Unknown outer-iteration damping " << dampingType
            << nl << nl << "Valid dampings are :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<outerDamping>(cstrIter()(simpleDict, resumed));
}


// ************************************************************************* //
