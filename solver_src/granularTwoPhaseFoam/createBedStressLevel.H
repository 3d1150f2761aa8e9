// Two pieces shared by the bed-stress correction (bedStressEqn.H,
// inletLoadLevel.H) and the level of the r_s transport (inletLoadShift.H).

// r_s whose bed stress r_s P(r_s) is target > 0: Newton from aStart (kept
// above the loose limit), each step bounded below by the mean with the loose
// limit and above by alphaMax
auto alphaForBedStress = [&](const scalar target, const scalar aStart)
{
    const scalar aLoose = eos->alphaLoose();
    scalar x = max(aStart, aLoose + 1e-6);
    for (label k = 0; k < 30; ++k)
    {
        const scalar f = x*eos->P(x) - target;
        const scalar df = eos->P(x) + x*eos->dPdAlpha(x);
        const scalar xNew =
            min(max(x - f/max(df, VSMALL), 0.5*(x + aLoose)), alphaMax);
        if (mag(xNew - x) < 1e-12)
        {
            return xNew;
        }
        x = xNew;
    }
    return x;
};

// Face-area-weighted mean, over the faces where r_s is imposed
// (alphaFixedPatch: the inflow, and the outlet's inletOutlet), of the face's
// bed stress r_s P minus cellPi of the cell next to it: how far the level of
// the column's bed stress is from the load it is fed under
auto inflowLoadDeficit = [&](const std::function<scalar(label)>& cellPi)
{
    return vesselRules::inflowLoadDeficit(alphaFixedPatch, alphaS, P, cellPi);
};
