// The first stage of the d0 continuation (createFields.H) starts from its
// own eta, as a run at that d0; a resumed run from the relaxed eta it wrote
if (d0Stage > 0)
{
    #include "thresholdStage.H"
    if (!continuationResumed)
    {
        #include "solidViscosity.H"
    }
}
