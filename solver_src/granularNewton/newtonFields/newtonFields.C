#include "newtonFields.H"
#include "granularFrictionWallFvPatchScalarField.H"
#include "gaussGrad.H"
#include "linear.H"
#include "Map.H"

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


namespace
{

// The marked patches that carry face values of their own
Foam::boolList ownValuePatches
(
    const Foam::fvMesh& mesh,
    const Foam::boolList& extrapolate
)
{
    using namespace Foam;
    boolList marked(extrapolate);
    forAll(marked, patchi)
    {
        const fvPatch& fvp = mesh.boundary()[patchi];
        marked[patchi] =
            marked[patchi]
         && !fvp.coupled()
         && !polyPatch::constraintType(fvp.type());
    }
    return marked;
}

} // End anonymous namespace


Foam::tmp<Foam::volVectorField> Foam::newtonFields::extrapolatedGrad
(
    const volScalarField& vf,
    const boolList& extrapolate
)
{
    const fvMesh& mesh = vf.mesh();
    tmp<volVectorField> tg
    (
        fv::gaussGrad<scalar>::gradf
        (
            linearInterpolate(vf), "extrapolatedGrad(" + vf.name() + ')'
        )
    );
    volVectorField& g = tg.ref();
    vectorField& gi = g.primitiveFieldRef();
    const vectorField& C = mesh.C();
    const scalarField& V = mesh.V();
    const boolList marked(ownValuePatches(mesh, extrapolate));

    // Per boundary cell: g = g0 + sum_b S_b (vf_P - vf_b + (x_b - x_P).g)/V
    Map<tensor> M;  // over the boundary cells only
    forAll(mesh.boundary(), patchi)
    {
        if (!marked[patchi])
        {
            continue;
        }
        const fvPatch& fvp = mesh.boundary()[patchi];
        const fvPatchScalarField& vfp = vf.boundaryField()[patchi];
        const labelUList& cells = fvp.faceCells();
        const vectorField& Sf = fvp.Sf();
        const vectorField& Cf = fvp.Cf();
        forAll(cells, i)
        {
            const label c = cells[i];
            const vector SbyV(Sf[i]/V[c]);
            gi[c] += SbyV*(vf[c] - vfp[i]);
            M.insert(c, tensor::zero);
            M[c] += SbyV*(Cf[i] - C[c]);
        }
    }
    forAllConstIters(M, iter)
    {
        const tensor A(tensor::I - iter.val());
        // A cell closed by such faces on opposite sides has no normal
        // gradient to extrapolate: keep the patch's value there
        if (mag(det(A)) > 0.1)
        {
            gi[iter.key()] = inv(A) & gi[iter.key()];
        }
    }
    g.correctBoundaryConditions();
    return tg;
}


Foam::tmp<Foam::volVectorField> Foam::newtonFields::secondOrderNormal
(
    const volVectorField& g1,
    const boolList& extrapolate
)
{
    // Along the normal, extrapolatedGrad's gradient is the one at the
    // midpoint between the cell and its neighbour across from the face
    // (exact there for a quadratic field); extrapolate it linearly to the
    // cell centre with that neighbour's gradient, g_P += n (n.(g_P - g_N))
    const fvMesh& mesh = g1.mesh();
    tmp<volVectorField> tg(new volVectorField(g1));
    vectorField& gi = tg.ref().primitiveFieldRef();
    const boolList marked(ownValuePatches(mesh, extrapolate));

    PtrList<vectorField> g1Across(mesh.boundary().size());
    forAll(mesh.boundary(), patchi)
    {
        if (mesh.boundary()[patchi].coupled())
        {
            g1Across.set
            (
                patchi, g1.boundaryField()[patchi].patchNeighbourField()
            );
        }
    }
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& Sfi = mesh.Sf().primitiveField();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    forAll(mesh.boundary(), patchi)
    {
        if (!marked[patchi])
        {
            continue;
        }
        const fvPatch& fvp = mesh.boundary()[patchi];
        const labelUList& cells = fvp.faceCells();
        const vectorField nf(fvp.nf());
        forAll(cells, i)
        {
            const label c = cells[i];
            // The face most opposite to this one: an internal face, or a
            // processor face (the neighbour's gradient from across it)
            scalar best = -0.5;
            vector gOther(Zero);
            bool found = false;
            for (const label f : mesh.cells()[c])
            {
                vector S;
                vector gN;
                if (f < mesh.nInternalFaces())
                {
                    S = own[f] == c ? Sfi[f] : -Sfi[f];
                    gN = g1[own[f] == c ? nei[f] : own[f]];
                }
                else
                {
                    const label pj = pbm.whichPatch(f);
                    if (!g1Across.set(pj))
                    {
                        continue;
                    }
                    const label fj = f - pbm[pj].start();
                    S = mesh.Sf().boundaryField()[pj][fj];
                    gN = g1Across[pj][fj];
                }
                const scalar cosine = (S & nf[i])/mag(S);
                if (cosine < best)
                {
                    best = cosine;
                    gOther = gN;
                    found = true;
                }
            }
            if (found)
            {
                gi[c] += nf[i]*(nf[i] & (g1[c] - gOther));
            }
        }
    }
    tg.ref().correctBoundaryConditions();
    return tg;
}


// ************************************************************************* //
