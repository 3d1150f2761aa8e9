/*---------------------------------------------------------------------------*\
    foamgran

Namespace
    Foam::vesselRules

Description
    The vessel's rules between the unknowns and the fields they set, written
    once for granularTwoPhaseFoam's SIMPLE loop and its Newton residual
    (granularNewton's vesselNewtonSystem):
      - P from the EOS of alpha.solid, except where P is imposed;
      - eta.solid from the rheology, with the floor etaMin on the cells;
      - the liquid ports' velocity v n/r_f from their superficial velocity;
      - the controlled discharge: the solid in through the other boundaries
        out through the discharge patches at a uniform speed;
      - the inflow-load deficit of the bed stress r_s P.

SourceFiles
    vesselRules.C
\*---------------------------------------------------------------------------*/

#ifndef vesselRules_H
#define vesselRules_H

#include "volFields.H"
#include "surfaceFields.H"
#include "Tuple2.H"
#include "granularRheology.H"
#include "solidPressureModel.H"

#include <functional>

namespace Foam
{
namespace vesselRules
{

//- P = eos(alpha.solid) in the cells and on every patch that does not
//  impose it (a fixedValue patch of P keeps its value)
void updateSolidPressure
(
    const solidPressureModel& eos,
    const volScalarField& alphaS,
    volScalarField& P
);

//- eta = the rheology's, at least etaMin in the cells (the wall laws keep
//  their own), then its boundary values (the wall laws)
void updateSolidViscosity
(
    const granularRheology& rheology,
    const dimensionedScalar& etaMin,
    volScalarField& eta
);

//- U.liquid = v n/r_f on each port (patch, superficial velocity v, positive
//  out), r_f from the boundary alpha.solid (at least 1e-3)
void setLiquidPorts
(
    const List<Tuple2<label, scalar>>& ports,
    const volScalarField& alphaS,
    volVectorField& Uf
);

//- U.solid on the discharge patches = uOut n, uOut the solid volume in
//  through the other boundaries (r_s phiS) over the r_s-weighted discharge
//  area
void setSolidDischarge
(
    const labelList& dischargePatches,
    const volScalarField& alphaS,
    const surfaceScalarField& phiS,
    volVectorField& Us
);

//- Face-area-weighted mean, over the faces of the alphaFixedPatch patches
//  (where r_s is imposed), of the face's bed stress r_s P minus cellPi of
//  the cell next to it
scalar inflowLoadDeficit
(
    const boolList& alphaFixedPatch,
    const volScalarField& alphaS,
    const volScalarField& P,
    const std::function<scalar(label)>& cellPi
);

//- The fraction of the whole revolution that the mesh holds: the angle
//  between its two sides through the axis over 2 pi, where it has exactly
//  two side patches (wedge, symmetryPlane or symmetry: an axisymmetric
//  wedge or a 3-D sector); 1 otherwise (the mesh is the whole vessel)
scalar sectorFraction(const polyMesh& mesh);

} // End namespace vesselRules
} // End namespace Foam

#endif

// ************************************************************************* //
