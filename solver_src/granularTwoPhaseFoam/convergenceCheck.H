// The stopping rule (granularConvergenceControl): the changes over this
// iteration, the per-phase mass imbalance and continuity error
// (massBalance.H). With SIMPLE.inletLoad the level of the bed stress is
// only set after the start-up (inletLoadLevel.H, inletLoadShift.H): not
// converged before that.
convergence.drift(P);
convergence.check("dP", convergence.relativeChange(P), "P");
convergence.check("dp", convergence.relativeChange(p), "p");
convergence.check("dalpha", convergence.change(alphaS), "alpha");
convergence.check("dUs", convergence.velocityChange(Us), "U");
convergence.check("dUf", convergence.velocityChange(Uf), "U");
convergence.check("imbalance solid", imbalanceS, "imbalance");
convergence.check("liquid", imbalanceF, "imbalance");
convergence.check("continuity solid", contErrS, "imbalance");
convergence.check("liquid", contErrF, "imbalance");
convergence.update(!(inletLoad && startingUp));
