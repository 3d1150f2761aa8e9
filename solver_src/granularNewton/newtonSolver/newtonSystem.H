/*---------------------------------------------------------------------------*\
    foamgran

Class
    Foam::newtonSystem

Description
    A steady finite-volume problem as Newton's method sees it: a state
    vector x of the cell unknowns (nVar per cell, interleaved cell by cell,
    scaled to order one), and a residual F(x) of the discrete equations, one
    row per unknown, each scaled so that its tolerance is a plain number.

    The rows are grouped by equation (e.g. momentum and continuity); the
    solver's convergence test asks that every group's max norm is below its
    tolerance.

    Implementations write no PETSc: newtonSolver owns the PETSc objects, so
    that a problem (the channel, the two-fluid vessel) is only its fields
    and equations.
\*---------------------------------------------------------------------------*/

#ifndef newtonSystem_H
#define newtonSystem_H

#include "fvMesh.H"
#include "scalarField.H"
#include "wordList.H"

namespace Foam
{

class newtonSystem
{
public:

    virtual ~newtonSystem() = default;

    //- The mesh whose cells carry the unknowns
    virtual const fvMesh& mesh() const = 0;

    //- Unknowns per cell
    virtual label nVar() const = 0;

    //- Equation group of the cell's k-th row (0 .. groupNames().size()-1)
    virtual label group(const label k) const = 0;

    //- Names of the equation groups (for the log)
    virtual const wordList& groupNames() const = 0;

    //- The current fields as the (scaled) local state vector
    virtual void getState(scalarField& x) const = 0;

    //- Set the fields from the local state vector and update everything
    //  derived from them (boundary values, coupled patches, models);
    //  collective in parallel
    virtual void setState(const scalarField& x) = 0;

    //- The scaled residual of the current fields; collective in parallel
    virtual void residual(scalarField& F) = 0;

    //- The target threshold rate of a regularised rheology for a
    //  continuation in it [1/s]; 0 = no continuation
    virtual scalar threshold() const
    {
        return 0;
    }

    //- Continuation floor on the threshold (the models use max(own,
    //  floor)); it takes effect at the next setState, which updates what
    //  depends on it (every residual comes after a setState)
    virtual void setThresholdFloor(const scalar)
    {}

    //- A rate at which the problem is viscous enough for Newton from the
    //  initial fields (the continuation's default start) [1/s]
    virtual scalar viscousThreshold() const
    {
        return 0;
    }

    //- Bring the written fields up to date with the state (e.g. the flux)
    virtual void prepareWrite()
    {}

    //- Cell-neighbour rings the residual of a cell depends on (the
    //  Jacobian's sparsity is this many layers of face neighbours)
    virtual label stencilLayers() const
    {
        return 2;
    }

    //- The layers of cells (0 .. stencilLayers()) through which unknown
    //  colVar of a cell reaches row rowVar of the residual, for a row cell
    //  next to a boundary patch or one layer from it (nearBoundary) and for
    //  the others: the Jacobian's pattern per pair of unknowns. The default
    //  is every pair over the whole stencil.
    virtual label couplingLayers
    (
        const label rowVar,
        const label colVar,
        const bool nearBoundary
    ) const
    {
        return stencilLayers();
    }
};

} // End namespace Foam

#endif
