// P from the EOS of alpha.solid, except on patches where P is imposed
vesselRules::updateSolidPressure(eos(), alphaS, P);
