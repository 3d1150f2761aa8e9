// A continuation stage converged: kept (keepStage.H), then the next,
// smaller d0 (thresholdStage.H)
bool stageKept = false;
if (convergence.converged() && intermediateStage)
{
    #include "keepStage.H"
    stageKept = true;
    d0Stage = max(d0Stage/d0Factor, rheology->threshold());
    ++stageIndex;
    #include "thresholdStage.H"
    convergence.reset();
}

// The damping of the momentum relaxation (SIMPLE.damping) watches the last
// stage only
damping->update
(
    intermediateStage || stageKept,
    Us, convergence.prevIter(Us), convergence.velocityChange(Us)
);

// (written with the fields: createFields.H)
if (d0Stage > 0)
{
    damping->write(continuationState);
    continuationState.set("d0", d0Stage);
    continuationState.set("stage", stageIndex);
}
