// P from the EOS of alpha.solid, except on patches where P is imposed
{
    const tmp<volScalarField> tPeos(eos->P(alphaS));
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
