// Where this iteration stands in the start-up and the d0 continuation

// Start-up iterations of the bed-stress correction (SIMPLE.startup), after
// which SIMPLE.inletLoad sets the level of the bed stress
const bool startingUp = runTime.timeIndex() <= startupIterations;
const bool levelByLoad = bedStressCorrection && inletLoad && !startingUp;

// In an intermediate stage of the d0 continuation (thresholdStage.H), which
// takes the continuation's relaxation factors
const bool intermediateStage = d0Stage > rheology->threshold();
