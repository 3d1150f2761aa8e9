// P from the EOS of alpha.solid, except on patches where P is imposed
{
    const tmp<volScalarField> tPeos(eos->P(alphaS));
    P.primitiveFieldRef() = tPeos().primitiveField();

    volScalarField::Boundary& Pbf = P.boundaryFieldRef();
    forAll(Pbf, patchi)
    {
        if (!Pbf[patchi].fixesValue())
        {
            Pbf[patchi] == tPeos().boundaryField()[patchi];
        }
    }
}
