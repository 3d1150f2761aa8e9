/*---------------------------------------------------------------------------*\
    foamgran
\*---------------------------------------------------------------------------*/

#include "granularMomentum.H"
#include "fvm.H"
#include "fvc.H"

Foam::tmp<Foam::fvVectorMatrix> Foam::granularMomentum
(
    const surfaceScalarField& rhoPhi,
    const volVectorField& U,
    const volScalarField& eta
)
{
    return
    (
        fvm::div(rhoPhi, U)
      - fvm::Sp(fvc::div(rhoPhi), U)
      - fvm::laplacian(eta, U)
      - fvc::div(eta*dev2(T(fvc::grad(U))))
    );
}
