// Level of the r_s transport (SIMPLE.inletLoad yes without the bed-stress
// correction, createFields.H): the transport's fixed points are a family
// that differs in how much solid the vessel holds, and the run lands on the
// one its start leads to (paper-case2: r_s 0.5 at the start puts P 2.8 kPa
// higher at the top, 3.8 kPa at the bottom; validation/vessel_case2_start).
// Here the bed stress of every cell is shifted by the mean deficit of the
// cells at the faces where r_s is imposed (as inletLoadLevel.H does for the
// bed-stress correction), relaxed like r_s (relaxationFactors.fields
// alpha.solid; the whole shift at once diverged within 5 iterations on
// case 2), and r_s follows by the inverse of the EOS: the column is fed
// under the inflow's own load, whatever the start.
{
    scalarField& a = alphaS.primitiveFieldRef();
    const scalar omegaShift
    (
        mesh.relaxField("alpha.solid")
      ? mesh.fieldRelaxationFactor("alpha.solid") : 1
    );
    const scalar shift = omegaShift*inflowLoadDeficit
    (
        [&](label celli) { return a[celli]*eos->P(a[celli]); }
    );
    const scalar aLoose = eos->alphaLoose();
    forAll(a, celli)
    {
        const scalar target = a[celli]*eos->P(a[celli]) + shift;
        a[celli] =
            target > 0 ? alphaForBedStress(target, a[celli])
          : min(a[celli], aLoose);
    }
}
