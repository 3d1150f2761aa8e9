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
//  vf_b = vf_P + (x_b - x_P).grad(vf)_P, instead of vf's patch value.
//  Where the velocity is fixed the wall takes up the normal force; a
//  zeroGradient vf_b = vf_P there halves the normal gradient, a cell force
//  that the momentum row can balance only by a spurious cell velocity,
//  which continuity carries into the column as an odd-even mode
tmp<volVectorField> extrapolatedGrad
(
    const volScalarField& vf,
    const boolList& extrapolate
);

//- extrapolatedGrad's g1 with its boundary-normal part on the same patches
//  extrapolated to the cell centre with the gradient of the neighbour
//  across from the face: second order in the normal direction, where g1
//  leaves h/2 of the gradient's change per cell (the cell's gradient then
//  reaches two rings of cells)
tmp<volVectorField> secondOrderNormal
(
    const volVectorField& g1,
    const boolList& extrapolate
);

} // End namespace newtonFields
} // End namespace Foam

#endif
