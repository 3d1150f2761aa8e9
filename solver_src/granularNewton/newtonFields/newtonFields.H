/*---------------------------------------------------------------------------*\
    foamgran

Description
    Pieces every newtonSystem of foamgran needs: the momentum-interpolation
    spacing h_f^2/4 and the continuation floor on a rheology's threshold.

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

} // End namespace newtonFields
} // End namespace Foam

#endif
