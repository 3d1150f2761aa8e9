// The converged state of a continuation stage, written now to its own time
// folder (fields, uniform/time, uniform/continuation at the stage's d0,
// uniform/velocityScale) by the mesh and not by runTime.write(): Time's
// purgeWrite list never sees it, so the next stage's writes do not remove
// it. On the finer grids it can be the only converged state a run reaches.
continuationState.set("d0", d0Stage);
continuationState.set("stage", stageIndex);
mesh.write();
runTime.writeTimeDict();
continuationState.regIOobject::write();
velocityScale.regIOobject::write();
Info<< "Continuation stage d0 = " << d0Stage << " 1/s converged: kept in "
    << runTime.timeName() << nl << endl;
