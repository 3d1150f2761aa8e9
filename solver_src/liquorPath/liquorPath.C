/*---------------------------------------------------------------------------*\
    foamgran

Application
    liquorPath

Description
    Where does each inlet's liquor go? On the latest converged two-phase
    result, solves one steady passive-tracer equation per liquid inlet,
        div(F c_i) = s_i,
    with F the liquid volume flux r_f u_f . S (r_f upwinded, as transported)
    and s_i the volume source of inlet i (the central-pipe cellZones of
    twoPhaseProperties.liquidSources). c_i = 1 enters through inlet i and 0
    through the other inlets; outflow faces carry the cell value. The flux
    of c_i through each outflow patch, over inlet i's inflow, is the
    fraction of inlet i's liquor that leaves there. Prints the table
        Liquor path: <inlet> -> <outlet> fraction <f> flow <m3/s>
    (whole vessel) and the closure sum over outlets.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "upwind.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "gaussConvectionScheme.H"
#include "vesselRules.H"
#include "cellSet.H"

int main(int argc, char *argv[])
{
    argList::addNote("Fractions of each liquid inlet's flow leaving at each outlet");
    #include "setRootCase.H"
    #include "createTime.H"

    instantList times = runTime.times();
    runTime.setTime(times.last(), times.size() - 1);
    Info<< "Time = " << runTime.timeName() << nl << endl;

    #include "createMesh.H"

    const volScalarField alphaS
    (
        IOobject("alpha.solid", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    const volVectorField Uf
    (
        IOobject("U.liquid", runTime.timeName(), mesh, IOobject::MUST_READ),
        mesh
    );
    const surfaceScalarField phiF
    (
        IOobject("phi.liquid", runTime.timeName(), mesh,
                 IOobject::READ_IF_PRESENT),
        fvc::flux(Uf)
    );
    const volScalarField alphaF("alpha.liquid", 1 - alphaS);

    // Liquid volume flux as transported: upwinded r_f times the face flux
    surfaceScalarField F
    (
        "phiLiquor",
        upwind<scalar>(mesh, phiF).interpolate(alphaF)*phiF
    );
    forAll(F.boundaryField(), patchi)
    {
        F.boundaryFieldRef()[patchi] =
            alphaF.boundaryField()[patchi]*phiF.boundaryField()[patchi];
    }

    // Whole-vessel scaling of a wedge or a 3-D sector
    const scalar sector = vesselRules::sectorFraction(mesh);

    // Inlets: patches with net inflow, and the source zones
    wordList inletPatches;
    forAll(mesh.boundary(), patchi)
    {
        if (polyPatch::constraintType(mesh.boundary()[patchi].type())) continue;
        if (gSum(F.boundaryField()[patchi]) < -VSMALL)
        {
            inletPatches.append(mesh.boundary()[patchi].name());
        }
    }

    IOdictionary props
    (
        IOobject("twoPhaseProperties", runTime.constant(), mesh, IOobject::MUST_READ)
    );
    const dictionary& srcDict = props.subOrEmptyDict("liquidSources");
    wordList sourceNames;
    PtrList<volScalarField> sources;
    for (const entry& e : srcDict)
    {
        if (!e.isDict()) continue;
        const dictionary& d = e.dict();
        const word cells(d.getOrDefault<word>("cells", e.keyword()));
        const scalar area(d.get<scalar>("area"));
        const scalar speed(mag(d.get<vector>("velocity")));
        labelList ids;
        const label z = mesh.cellZones().findZoneID(cells);
        ids = z >= 0 ? labelList(mesh.cellZones()[z]) : cellSet(mesh, cells).sortedToc();
        scalar V = 0;
        for (const label c : ids) V += mesh.V()[c];
        V = returnReduce(V, sumOp<scalar>());
        auto* s = new volScalarField
        (
            IOobject("s." + e.keyword(), runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(dimless/dimTime, Zero)
        );
        for (const label c : ids) s->primitiveFieldRef()[c] = speed*area*sector/V;
        sourceNames.append(e.keyword());
        sources.append(s);
    }

    wordList inlets(inletPatches);
    inlets.append(sourceNames);

    Info<< "Liquor inlets:" << inlets << nl << endl;

    forAll(inlets, i)
    {
        const word& name = inlets[i];
        // Patches with net inflow of liquor fix c (1 for this inlet, 0 for
        // the others); all other patches pass the cell value out
        wordList types(mesh.boundary().size(), zeroGradientFvPatchScalarField::typeName);
        forAll(mesh.boundary(), patchi)
        {
            const word& t = mesh.boundary()[patchi].type();
            if (polyPatch::constraintType(t))
            {
                types[patchi] = t;
            }
            else if (inletPatches.found(mesh.boundary()[patchi].name()))
            {
                types[patchi] = fixedValueFvPatchScalarField::typeName;
            }
        }
        volScalarField c
        (
            IOobject("c." + name, runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(dimless, Zero),
            types
        );
        forAll(mesh.boundary(), patchi)
        {
            if (types[patchi] == fixedValueFvPatchScalarField::typeName)
            {
                c.boundaryFieldRef()[patchi] ==
                    scalar(mesh.boundary()[patchi].name() == name ? 1 : 0);
            }
        }

        volScalarField src
        (
            IOobject("src", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(dimless/dimTime, Zero)
        );
        const label si = sourceNames.find(name);
        if (si >= 0) src = sources[si];

        // Conservative upwind transport; the total source of liquid keeps the
        // operator diagonally dominant in the source cells
        volScalarField sTot("sTot", 0*src);
        for (const volScalarField& s : sources) sTot += s;
        fv::gaussConvectionScheme<scalar> upwindDiv
        (
            mesh, F, tmp<surfaceInterpolationScheme<scalar>>(new upwind<scalar>(mesh, F))
        );
        fvScalarMatrix cEqn
        (
            upwindDiv.fvmDiv(F, c) + fvm::Sp(sTot - fvc::div(F), c)
         ==
            src
        );
        cEqn.solve(dictionary(IStringStream(
            "solver smoothSolver; smoother GaussSeidel; nSweeps 2; tolerance 1e-12; relTol 0; maxIter 20000;")()));

        scalar inflow = 0;
        const label pi = mesh.boundary().findPatchID(name);
        if (pi >= 0)
        {
            inflow = -gSum(min(F.boundaryField()[pi], scalar(0)));
        }
        else
        {
            inflow = gSum(src.primitiveField()*mesh.V().field());
        }
        scalar total = 0;
        forAll(mesh.boundary(), patchi)
        {
            if (polyPatch::constraintType(mesh.boundary()[patchi].type())) continue;
            const scalar out = gSum
            (
                max(F.boundaryField()[patchi], scalar(0))*c.boundaryField()[patchi]
            );
            if (out <= 0) continue;
            total += out;
            Info<< "Liquor path: " << name << " -> " << mesh.boundary()[patchi].name()
                << " fraction " << out/max(inflow, VSMALL)
                << " flow " << out/sector << nl;
        }
        Info<< "Liquor closure: " << name << " inflow " << inflow/sector
            << " outflow " << total/sector << nl << endl;
    }

    Info<< "End" << endl;
    return 0;
}
