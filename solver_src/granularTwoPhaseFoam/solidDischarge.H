// Set the discharge velocity: solid volume in through the other boundaries
// divided by the r_s-weighted discharge area
vesselRules::setSolidDischarge(dischargePatches, alphaS, phiS, Us);
