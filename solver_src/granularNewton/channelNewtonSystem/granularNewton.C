#include "granularNewton.H"
#include "channelNewtonSystem.H"
#include "thresholdContinuation.H"
#include "fvc.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "granularMomentum.H"

namespace
{

// `Newton { check residual; }`: the residual of the fields read, its
// momentum rows against granularSimpleFoam's UEqn.H operators applied to
// the same fields (with the flux phi read), written as fields
int checkResidual
(
    Foam::channelNewtonSystem& system,
    Foam::Time& runTime,
    Foam::volVectorField& U,
    Foam::volScalarField& P_rgh,
    Foam::volScalarField& eta,
    const Foam::surfaceScalarField& phi,
    const Foam::dimensionedScalar& rho
)
{
    using namespace Foam;
    const fvMesh& mesh = U.mesh();
    scalarField x, F;
    system.getState(x);
    system.setState(x);
    system.residual(F);

    // granularSimpleFoam's momentum (UEqn.H, without relaxation)
    const surfaceScalarField rhoPhi("rhoPhi", rho*phi);
    fvVectorMatrix UEqn(granularMomentum(rhoPhi, U, eta));
    const vectorField simple
    (
        ((UEqn & U)().primitiveField() + fvc::grad(P_rgh)().primitiveField())
       *mesh.V()/system.momentumScale()
    );

    const label nv = system.nVar();
    const labelList& cmpts = system.components();
    volVectorField RU
    (
        IOobject("NewtonResidualU", runTime.timeName(), mesh,
                 IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedVector(dimless, Zero)
    );
    volScalarField Rc
    (
        IOobject("NewtonResidualContinuity", runTime.timeName(), mesh,
                 IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedScalar(dimless, Zero)
    );
    scalar maxNewton = 0, maxSimple = 0, maxDiff = 0, maxCont = 0;
    forAll(RU, c)
    {
        forAll(cmpts, i)
        {
            const scalar fN = F[nv*c + i];
            const scalar fS = simple[c][cmpts[i]];
            RU[c][cmpts[i]] = fN;
            maxNewton = max(maxNewton, mag(fN));
            maxSimple = max(maxSimple, mag(fS));
            maxDiff = max(maxDiff, mag(fN - fS));
        }
        Rc[c] = F[nv*c + cmpts.size()];
        maxCont = max(maxCont, mag(Rc[c]));
    }
    reduce(maxNewton, maxOp<scalar>());
    reduce(maxSimple, maxOp<scalar>());
    reduce(maxDiff, maxOp<scalar>());
    reduce(maxCont, maxOp<scalar>());
    RU.write();
    Rc.write();
    Info<< "Newton check residual: momentum max|F| = " << maxNewton
        << " SIMPLE operators max|F| = " << maxSimple
        << " max difference = " << maxDiff
        << " continuity max|F| = " << maxCont << endl;
    return 0;
}

} // End anonymous namespace


int Foam::granularNewton::solveChannel
(
    Time& runTime,
    volVectorField& U,
    volScalarField& P_rgh,
    volScalarField& P,
    volScalarField& eta,
    surfaceScalarField& phi,
    granularRheology& rheology,
    const dimensionedScalar& rho,
    const volScalarField& gh,
    const bool checkSettings
)
{
    const dictionary newtonDict
    (
        U.mesh().solutionDict().subOrEmptyDict("Newton")
    );

    // check residual: the residual of the fields read (written as fields);
    // check jacobian: one Newton step with PETSc's -snes_test_jacobian
    // (the coloured Jacobian against a full finite-difference one);
    // checkSettings: the PETSc solver built and one step taken, nothing
    // written (an unused or rejected PETSc option ends it with exit 2)
    const word check
    (
        checkSettings
      ? word("settings")
      : newtonDict.getOrDefault<word>("check", "none")
    );
    if
    (
        !checkSettings
     && check != "none" && check != "residual" && check != "jacobian"
    )
    {
        FatalIOErrorInFunction(newtonDict)
            << "Newton.check must be none, residual or jacobian, not "
            << check << exit(FatalIOError, 2);
    }

    newtonSolver::initialise();
    int rc = 0;
    {
        channelNewtonSystem system
        (
            U, P_rgh, P, eta, phi, rheology, rho, gh, newtonDict
        );
        if (check == "settings")
        {
            newtonSolver solver(system, newtonDict);
            solver.checkSetup();
        }
        else if (check == "residual")
        {
            rc = checkResidual(system, runTime, U, P_rgh, eta, phi, rho);
        }
        else if (check == "jacobian")
        {
            newtonSolver::checkJacobian(system, newtonDict);
        }
        else
        {
            newtonSolver solver(system, newtonDict);
            thresholdContinuation run(runTime, system, solver, newtonDict);
            rc = run.run();
        }
    }
    newtonSolver::finalise();
    if (rc != 0)
    {
        // argList's destructor ends with UPstream::exit(0), which would
        // replace the code returned from main once MPI has been finalised
        // (by PETSc in a serial run)
        UPstream::exit(rc);
    }
    return rc;
}


// ************************************************************************* //
