/*---------------------------------------------------------------------------*\
Class
    Foam::granularFrictionWallFvPatchScalarField

Description
    Wall value of the solid shear viscosity eta implementing the frictional
    wall law (Djebbar, Beale & Sayed 2000, Eq. 18):
        tau_w = P sin(phi_w)/Delta du/dn,   Delta = max(|du_t/dn|, d0),
    or with regularisation smooth Delta = sqrt(|du_t/dn|^2 + d0^2).
    Used together with a no-slip (no-penetration) velocity condition, the
    wall shear stress eta_w du/dn equals the fully mobilised Coulomb value
    P sin(phi_w) wherever the material slides faster than d0 across the
    near-wall half cell; phi_w = 0 gives pure slip.

Usage
    wall
    {
        type        granularFrictionWall;
        phiWall     30;     // wall friction angle [deg], 0 <= phiWall < 90
        d0          1e-5;   // threshold rate [1/s]
        regularisation max; // max (default) | smooth (optional)
        P           P;      // name of the solid-pressure field (optional)
        U           U;      // name of the solid-velocity field (optional)
        value       uniform 0;
    }
\*---------------------------------------------------------------------------*/

#ifndef granularFrictionWallFvPatchScalarField_H
#define granularFrictionWallFvPatchScalarField_H

#include "fixedValueFvPatchFields.H"

namespace Foam
{

class granularFrictionWallFvPatchScalarField
:
    public fixedValueFvPatchScalarField
{
    //- Wall friction angle [rad]
    scalar phiWall_;

    //- Threshold deformation rate [1/s]
    scalar d0_;

    //- Continuation floor on d0 (setThresholdFloor), not written [1/s]
    scalar d0Floor_;

    //- Smooth regularisation instead of the paper's max
    bool smooth_;

    word PName_;
    word UName_;

public:

    TypeName("granularFrictionWall");

    //- Lower bound on d0 for a continuation in it (0 = off)
    void setThresholdFloor(const scalar d0Floor)
    {
        d0Floor_ = d0Floor;
    }

    granularFrictionWallFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&
    );

    granularFrictionWallFvPatchScalarField
    (
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const dictionary&
    );

    granularFrictionWallFvPatchScalarField
    (
        const granularFrictionWallFvPatchScalarField&,
        const fvPatch&,
        const DimensionedField<scalar, volMesh>&,
        const fvPatchFieldMapper&
    );

    granularFrictionWallFvPatchScalarField
    (
        const granularFrictionWallFvPatchScalarField&
    );

    virtual tmp<fvPatchScalarField> clone() const
    {
        return tmp<fvPatchScalarField>
        (
            new granularFrictionWallFvPatchScalarField(*this)
        );
    }

    granularFrictionWallFvPatchScalarField
    (
        const granularFrictionWallFvPatchScalarField&,
        const DimensionedField<scalar, volMesh>&
    );

    virtual tmp<fvPatchScalarField> clone
    (
        const DimensionedField<scalar, volMesh>& iF
    ) const
    {
        return tmp<fvPatchScalarField>
        (
            new granularFrictionWallFvPatchScalarField(*this, iF)
        );
    }

    //- Wall friction angle [deg]
    scalar phiWallDeg() const;

    virtual void updateCoeffs();

    virtual void write(Ostream&) const;
};

} // End namespace Foam

#endif
