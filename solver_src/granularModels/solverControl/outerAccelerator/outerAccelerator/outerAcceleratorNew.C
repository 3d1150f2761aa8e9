/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "outerAccelerator.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::outerAccelerator> Foam::outerAccelerator::New
(
    const dictionary& simpleDict,
    outerState& state
)
{
    const word acceleratorType
    (
        simpleDict.getOrDefault<word>("accelerator", "none")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(acceleratorType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(simpleDict)
            << "Unknown outer-iteration accelerator " << acceleratorType
            << nl << nl << "Valid accelerators are :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<outerAccelerator>(cstrIter()(simpleDict, state));
}


// ************************************************************************* //
