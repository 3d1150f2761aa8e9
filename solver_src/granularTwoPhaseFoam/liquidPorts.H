// Liquid port velocities from their superficial velocity: v n/r_f
for (const Tuple2<label, scalar>& port : liquidPorts)
{
    const label patchi = port.first();
    const scalarField rF
    (
        max(1 - alphaS.boundaryField()[patchi], scalar(1e-3))
    );
    Uf.boundaryFieldRef()[patchi] ==
        port.second()*mesh.boundary()[patchi].nf()/rF;
}
