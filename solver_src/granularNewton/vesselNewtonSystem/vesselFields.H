/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::vesselFields

Description
    What granularTwoPhaseFoam's createFields.H and createSources.H build,
    handed to the vessel's Newton algorithm by reference: the fields, the
    models and the boundary rules (discharge, liquid ports, the faces where
    r_s is imposed). No PETSc here (the application includes fvCFD.H).
\*---------------------------------------------------------------------------*/

#ifndef vesselFields_H
#define vesselFields_H

#include "volFields.H"
#include "surfaceFields.H"
#include "Tuple2.H"
#include "uniformDimensionedFields.H"
#include "granularRheology.H"
#include "solidPressureModel.H"
#include "interphaseDrag.H"

namespace Foam
{

struct vesselFields
{
    Time& runTime;

    volScalarField& alphaS;
    volScalarField& alphaF;
    volVectorField& Us;
    volVectorField& Uf;
    surfaceScalarField& phiS;
    surfaceScalarField& phiF;
    volScalarField& p_rgh;
    volScalarField& p;
    volScalarField& P;
    volScalarField& Pi;
    volScalarField& eta;
    volScalarField& K;

    granularRheology& rheology;
    const solidPressureModel& eos;
    const interphaseDrag& drag;

    const dimensionedScalar& rhoS;
    const dimensionedScalar& rhoF;
    const dimensionedScalar& muF;
    const dimensionedScalar& etaMin;
    const uniformDimensionedVectorField& g;
    const volScalarField& gh;

    //- Liquid volume source [1/s] and its inflow velocity
    const volScalarField& sF;
    const volVectorField& UIn;

    const bool transposeStress;
    const bool volumeStress;

    //- Patches of the controlled solid discharge
    const labelList& dischargePatches;
    //- Liquid ports: patch, superficial velocity (positive out)
    const List<Tuple2<label, scalar>>& liquidPorts;
    //- Patches where r_s is imposed (the inflow and the outlet)
    const boolList& alphaFixedPatch;
    //- The inlet-load rule (SIMPLE.inletLoad)
    const bool inletLoad;
    //- Largest boundary speed of either phase at the first start
    const scalar Uref;
};

} // End namespace Foam

#endif

// ************************************************************************* //
