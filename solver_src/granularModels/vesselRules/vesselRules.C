#include "vesselRules.H"
#include "fixedValueFvPatchFields.H"
#include "wedgePolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"

void Foam::vesselRules::updateSolidPressure
(
    const solidPressureModel& eos,
    const volScalarField& alphaS,
    volScalarField& P
)
{
    const tmp<volScalarField> tPeos(eos.P(alphaS));
    P.primitiveFieldRef() = tPeos().primitiveField();
    volScalarField::Boundary& Pbf = P.boundaryFieldRef();
    forAll(Pbf, patchi)
    {
        if (!isA<fixedValueFvPatchScalarField>(Pbf[patchi]))
        {
            Pbf[patchi] == tPeos().boundaryField()[patchi];
        }
    }
    // constraint patches (wedge) re-evaluate from the new cell values
    P.correctBoundaryConditions();
}


void Foam::vesselRules::updateSolidViscosity
(
    const granularRheology& rheology,
    const dimensionedScalar& etaMin,
    volScalarField& eta
)
{
    eta = rheology.eta();
    if (etaMin.value() > 0)
    {
        eta.primitiveFieldRef() = max(eta.primitiveField(), etaMin.value());
    }
    eta.correctBoundaryConditions();
}


void Foam::vesselRules::setLiquidPorts
(
    const List<Tuple2<label, scalar>>& ports,
    const volScalarField& alphaS,
    volVectorField& Uf
)
{
    for (const Tuple2<label, scalar>& port : ports)
    {
        const label patchi = port.first();
        const scalarField rF
        (
            max(1 - alphaS.boundaryField()[patchi], scalar(1e-3))
        );
        Uf.boundaryFieldRef()[patchi] ==
            port.second()*Uf.mesh().boundary()[patchi].nf()/rF;
    }
}


void Foam::vesselRules::setSolidDischarge
(
    const labelList& dischargePatches,
    const volScalarField& alphaS,
    const surfaceScalarField& phiS,
    volVectorField& Us
)
{
    if (dischargePatches.empty())
    {
        return;
    }
    const fvMesh& mesh = Us.mesh();
    scalar qIn = 0, aOut = 0;
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& fvp = mesh.boundary()[patchi];
        if (polyPatch::constraintType(fvp.type())) continue;

        if (dischargePatches.found(patchi))
        {
            aOut += gSum(alphaS.boundaryField()[patchi]*fvp.magSf());
        }
        else
        {
            qIn -= gSum
            (
                alphaS.boundaryField()[patchi]*phiS.boundaryField()[patchi]
            );
        }
    }
    const scalar uOut = max(qIn, scalar(0))/max(aOut, VSMALL);
    for (const label patchi : dischargePatches)
    {
        Us.boundaryFieldRef()[patchi] == uOut*mesh.boundary()[patchi].nf();
    }
}


Foam::scalar Foam::vesselRules::inflowLoadDeficit
(
    const boolList& alphaFixedPatch,
    const volScalarField& alphaS,
    const volScalarField& P,
    const std::function<scalar(label)>& cellPi
)
{
    const fvMesh& mesh = alphaS.mesh();
    scalar sumArea = 0, sumDeficit = 0;
    forAll(mesh.boundary(), patchi)
    {
        if (!alphaFixedPatch[patchi])
        {
            continue;
        }
        const fvPatchScalarField& alphaB = alphaS.boundaryField()[patchi];
        const labelUList& faceCells = mesh.boundary()[patchi].faceCells();
        const scalarField& area = mesh.magSf().boundaryField()[patchi];
        const scalarField& PB = P.boundaryField()[patchi];
        forAll(faceCells, facei)
        {
            sumArea += area[facei];
            sumDeficit +=
                area[facei]*(alphaB[facei]*PB[facei] - cellPi(faceCells[facei]));
        }
    }
    reduce(sumArea, sumOp<scalar>());
    reduce(sumDeficit, sumOp<scalar>());
    return sumArea > 0 ? sumDeficit/sumArea : scalar(0);
}


Foam::scalar Foam::vesselRules::sectorFraction(const polyMesh& mesh)
{
    DynamicList<vector> sides;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if
        (
            isA<wedgePolyPatch>(pp)
         || isA<symmetryPlanePolyPatch>(pp)
         || isA<symmetryPolyPatch>(pp)
        )
        {
            const vector sumSf(gSum(vectorField(pp.faceAreas())));
            sides.append(sumSf/max(mag(sumSf), VSMALL));
        }
    }
    if (sides.size() != 2)
    {
        return 1;
    }
    const scalar c = max(min(-(sides[0] & sides[1]), scalar(1)), scalar(-1));
    return Foam::acos(c)/constant::mathematical::twoPi;
}


// ************************************************************************* //
