#include "granularFrictionWallFvPatchScalarField.H"
#include "thresholdRegularisation.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "mathematicalConstants.H"
#include "unitConversion.H"

Foam::granularFrictionWallFvPatchScalarField::
granularFrictionWallFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(p, iF),
    phiWall_(0),
    d0_(1e-5),
    d0Floor_(0),
    smooth_(false),
    PName_("P"),
    UName_("U")
{}

Foam::granularFrictionWallFvPatchScalarField::
granularFrictionWallFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchScalarField(p, iF, dict),
    phiWall_(degToRad(dict.get<scalar>("phiWall"))),
    d0_(dict.getOrDefault<scalar>("d0", 1e-5)),
    d0Floor_(0),
    smooth_(readSmoothRegularisation(dict, "patch " + p.name())),
    PName_(dict.getOrDefault<word>("P", "P")),
    UName_(dict.getOrDefault<word>("U", "U"))
{
    if (phiWall_ < 0 || phiWall_ >= constant::mathematical::piByTwo)
    {
        FatalIOErrorInFunction(dict)
            << "patch " << p.name() << ": phiWall must be in [0, 90) deg"
            << exit(FatalIOError);
    }
    if (d0_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "patch " << p.name() << ": d0 must be > 0"
            << exit(FatalIOError);
    }
}

Foam::granularFrictionWallFvPatchScalarField::
granularFrictionWallFvPatchScalarField
(
    const granularFrictionWallFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchScalarField(ptf, p, iF, mapper),
    phiWall_(ptf.phiWall_),
    d0_(ptf.d0_),
    d0Floor_(ptf.d0Floor_),
    smooth_(ptf.smooth_),
    PName_(ptf.PName_),
    UName_(ptf.UName_)
{}

Foam::granularFrictionWallFvPatchScalarField::
granularFrictionWallFvPatchScalarField
(
    const granularFrictionWallFvPatchScalarField& ptf
)
:
    fixedValueFvPatchScalarField(ptf),
    phiWall_(ptf.phiWall_),
    d0_(ptf.d0_),
    d0Floor_(ptf.d0Floor_),
    smooth_(ptf.smooth_),
    PName_(ptf.PName_),
    UName_(ptf.UName_)
{}

Foam::granularFrictionWallFvPatchScalarField::
granularFrictionWallFvPatchScalarField
(
    const granularFrictionWallFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(ptf, iF),
    phiWall_(ptf.phiWall_),
    d0_(ptf.d0_),
    d0Floor_(ptf.d0Floor_),
    smooth_(ptf.smooth_),
    PName_(ptf.PName_),
    UName_(ptf.UName_)
{}

Foam::scalar Foam::granularFrictionWallFvPatchScalarField::phiWallDeg() const
{
    return radToDeg(phiWall_);
}

void Foam::granularFrictionWallFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const fvPatchScalarField& Pp =
        patch().lookupPatchField<volScalarField, scalar>(PName_);
    const fvPatchVectorField& Up =
        patch().lookupPatchField<volVectorField, vector>(UName_);

    // Tangential slip of the first cell centre relative to the wall,
    // over the centre-to-face distance: the wall-shear rate |du_t/dn|
    const vectorField n(patch().nf());
    const vectorField dU(Up.patchInternalField() - Up);
    const vectorField dUt(dU - n*(n & dU));
    const scalarField rate(mag(dUt)*patch().deltaCoeffs());

    operator==
    (
        max(Pp, scalar(0))*Foam::sin(phiWall_)
       /regularisedRate<scalarField>(rate, max(d0_, d0Floor_), smooth_)
    );

    fixedValueFvPatchScalarField::updateCoeffs();
}

void Foam::granularFrictionWallFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("phiWall", radToDeg(phiWall_));
    os.writeEntry("d0", d0_);
    if (smooth_)
    {
        os.writeEntry<word>("regularisation", "smooth");
    }
    os.writeEntryIfDifferent<word>("P", "P", PName_);
    os.writeEntryIfDifferent<word>("U", "U", UName_);
    writeEntry("value", os);
}

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        granularFrictionWallFvPatchScalarField
    );
}
