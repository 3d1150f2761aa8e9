/*---------------------------------------------------------------------------*\
    foamgran

Application
    granularSimpleFoam

Description
    Steady solver for incompressible single-phase dense granular flow
    (Djebbar, Beale & Sayed 2000, Eqs 6-10) with a runtime-selectable
    solid rheology and the frictional wall law on eta's wall patches.
    P is the granular pressure, solved as P_rgh = P - rho g.(x - hRef).

    The steady algorithm is selected at run time (channelAlgorithm):
        algorithm   SIMPLE;     // SIMPLE (default) | Newton
    in system/fvSolution. With -checkSettings the solver reads the case and
    checks the algorithm's settings (for Newton: its PETSc options and
    solver names, through a Jacobian and a factorisation of the initial
    fields) without solving or writing; exit code 2 on bad input.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "simpleControl.H"
#include "granularRheology.H"
#include "channelAlgorithm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Steady incompressible granular flow with Mohr-Coulomb or viscous"
        " solid rheology"
    );
    #include "addCheckSettingsOption.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "readGravitationalAcceleration.H"
    #include "createFields.H"

    const channelFields fields
    {
        runTime, mesh, simple, U, P_rgh, P, eta, phi, rheology(), rho, gh,
        PRefCell, PRefValue, Uref
    };
    autoPtr<channelAlgorithm> algorithm(channelAlgorithm::New(fields));

    #include "runAlgorithm.H"
}


// ************************************************************************* //
