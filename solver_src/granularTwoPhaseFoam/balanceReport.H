// The end of a run (converged, or at the cap): the mass balances and the
// flow through every port
Info<< nl << "Mass balance solid: in = " << inS
    << " kg/s out = " << outS << " kg/s imbalance = "
    << imbalanceS << nl
    << "Mass balance liquid: in = " << inF
    << " kg/s out = " << outF << " kg/s imbalance = "
    << imbalanceF << nl
    << "Continuity error (sum |div| V / inflow): solid = "
    << contErrS << " liquid = " << contErrF << nl << endl;
#include "portFlows.H"
