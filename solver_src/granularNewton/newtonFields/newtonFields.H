/*---------------------------------------------------------------------------*\
    foamgran

Description
    Pieces every newtonSystem of foamgran needs: the momentum-interpolation
    spacing h_f^2/4, the continuation floor on a rheology's threshold, and a
    cell gradient that holds in the boundary cells.

SourceFiles
    newtonFields.C
\*---------------------------------------------------------------------------*/

#ifndef newtonFields_H
#define newtonFields_H

#include "volFields.H"
#include "surfaceFields.H"
#include "granularRheology.H"

namespace Foam
{
namespace newtonFields
{

//- h_f^2/4 (h_f the centre-to-centre distance) on internal and coupled
//  faces, 0 on the other patches: the stabilisation lives inside the mesh
tmp<surfaceScalarField> halfSpacingSqr(const fvMesh& mesh);

//- The continuation floor d0 on the threshold of the rheology and of every
//  granularFrictionWall patch of eta
void setThresholdFloor
(
    granularRheology& rheology,
    volScalarField& eta,
    const scalar d0
);

//- The Gauss linear gradient of vf, except on the patches marked in
//  extrapolate (coupled and constraint patches never are): there the face
//  value is extrapolated from its cell by the cell's own gradient,
//  vf_b = vf_P + (x_b - x_P).grad(vf)_P, instead of vf's patch value; with
//  secondOrder the boundary-normal part of that gradient is then
//  extrapolated to the cell centre with the gradient of the neighbour
//  across from the face (second order in the normal direction; the cell's
//  gradient then reaches two rings of cells). Where the velocity is fixed the
//  wall takes up the normal force; a zeroGradient vf_b = vf_P there halves
//  the normal gradient (and a first-order extrapolation leaves h/2 of its
//  change per cell), a cell force that the momentum row can balance only by
//  a spurious cell velocity, which continuity carries into the column as an
//  odd-even mode
tmp<volVectorField> extrapolatedGrad
(
    const volScalarField& vf,
    const boolList& extrapolate,
    const bool secondOrder
);

} // End namespace newtonFields
} // End namespace Foam

#endif
