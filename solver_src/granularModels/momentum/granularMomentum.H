/*---------------------------------------------------------------------------*\
    foamgran

Function
    Foam::granularMomentum

Description
    The steady solid momentum operator of the channel, written once for
    granularSimpleFoam's SIMPLE loop (UEqn.H) and the Newton residual
    (granularNewton): div(rho U U) - div(2 eta symm(grad U)) as

        div(rhoPhi, U) - Sp(div(rhoPhi), U) - laplacian(eta, U)
      - div(eta dev2((grad U)^T))

    so that the wall value of eta sets the wall shear stress. With a uniform
    rho the gravity and solid pressure terms are -grad(P_rgh), which the
    caller adds.

SourceFiles
    granularMomentum.C

\*---------------------------------------------------------------------------*/

#ifndef granularMomentum_H
#define granularMomentum_H

#include "fvMatrices.H"
#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

//- The operator above for the mass flux rhoPhi, velocity U, viscosity eta
tmp<fvVectorMatrix> granularMomentum
(
    const surfaceScalarField& rhoPhi,
    const volVectorField& U,
    const volScalarField& eta
);

} // End namespace Foam

#endif
