// Level of the bed-stress correction Pi' (SIMPLE.inletLoad yes): shift Pi'
// so that, after the relaxed update Pi + omega Pi', the cells next to the
// faces where r_s is imposed (alphaFixedPatch, createFields.H: the inflow,
// and the outlet's inletOutlet) carry on average (weighted by face area)
// the bed stress r_s P of their faces. A uniform shift moves no
// flux; it sets how much solid the vessel holds.
{
    const scalar deficit = inflowLoadDeficit
    (
        [&](label celli) { return Pi[celli] + omega*PiCorr[celli]; }
    );
    PiCorr.primitiveFieldRef() += deficit/max(omega, SMALL);
}
