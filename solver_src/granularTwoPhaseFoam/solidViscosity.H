// eta.solid from the rheology, with the optional floor etaMin on the cells
// (the wall laws keep their own), then the boundary values (wall laws)
vesselRules::updateSolidViscosity(rheology(), etaMin, eta);
