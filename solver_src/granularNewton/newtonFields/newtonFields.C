#include "newtonFields.H"
#include "granularFrictionWallFvPatchScalarField.H"

Foam::tmp<Foam::surfaceScalarField>
Foam::newtonFields::halfSpacingSqr(const fvMesh& mesh)
{
    tmp<surfaceScalarField> th2
    (
        new surfaceScalarField
        (
            IOobject
            (
                "h2by4", mesh.time().timeName(), mesh,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            ),
            mesh,
            dimensionedScalar(dimArea, Zero)
        )
    );
    surfaceScalarField& h2 = th2.ref();
    h2.primitiveFieldRef() = 0.25/sqr(mesh.deltaCoeffs().primitiveField());
    forAll(h2.boundaryField(), patchi)
    {
        fvsPatchScalarField& hp = h2.boundaryFieldRef()[patchi];
        if (hp.patch().coupled())
        {
            hp = 0.25/sqr(mesh.deltaCoeffs().boundaryField()[patchi]);
        }
        else
        {
            hp = 0;
        }
    }
    return th2;
}


void Foam::newtonFields::setThresholdFloor
(
    granularRheology& rheology,
    volScalarField& eta,
    const scalar d0
)
{
    rheology.setThresholdFloor(d0);
    forAll(eta.boundaryField(), patchi)
    {
        if (isA<granularFrictionWallFvPatchScalarField>(eta.boundaryField()[patchi]))
        {
            refCast<granularFrictionWallFvPatchScalarField>
            (
                eta.boundaryFieldRef()[patchi]
            ).setThresholdFloor(d0);
        }
    }
}


// ************************************************************************* //
