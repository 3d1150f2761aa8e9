// Liquid port velocities from their superficial velocity: v n/r_f
vesselRules::setLiquidPorts(liquidPorts, alphaS, Uf);
