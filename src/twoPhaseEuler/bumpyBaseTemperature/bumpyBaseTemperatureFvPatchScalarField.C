/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)
\*---------------------------------------------------------------------------*/

#include "bumpyBaseTemperatureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bumpyBaseTemperatureFvPatchScalarField::bumpyBaseTemperatureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    restitution_(1)
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::bumpyBaseTemperatureFvPatchScalarField::bumpyBaseTemperatureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    restitution_(dict.get<scalar>("restitution"))
{
    if (!(restitution_ > 0 && restitution_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "restitution = " << restitution_ << " is out of range;"
            << " admissible: 0 < restitution <= 1 (e_b of a collision with"
            << " the base's spheres; 1: an adiabatic base) on patch "
            << p.name() << " of " << iF.name() << exit(FatalIOError);
    }
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
    if (dict.found("value"))
    {
        fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    }
    else
    {
        fvPatchScalarField::operator=(patchInternalField());
    }
}


Foam::bumpyBaseTemperatureFvPatchScalarField::bumpyBaseTemperatureFvPatchScalarField
(
    const bumpyBaseTemperatureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    restitution_(ptf.restitution_)
{}


Foam::bumpyBaseTemperatureFvPatchScalarField::bumpyBaseTemperatureFvPatchScalarField
(
    const bumpyBaseTemperatureFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    restitution_(ptf.restitution_)
{}


Foam::bumpyBaseTemperatureFvPatchScalarField::bumpyBaseTemperatureFvPatchScalarField
(
    const bumpyBaseTemperatureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    restitution_(ptf.restitution_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bumpyBaseTemperatureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    // The phase's fields at this patch (the compliantSpheres model's kappa
    // and pParticle; U, alpha and nut of the phase)
    const word group(internalField().group());
    const auto phaseField = [&](const char* name) -> const fvPatchScalarField&
    {
        return patch().lookupPatchField<volScalarField, scalar>
        (
            IOobject::groupName(name, group)
        );
    };
    const fvPatchScalarField& kappa = phaseField("kappa");
    const fvPatchScalarField& p = phaseField("pParticle");
    const fvPatchVectorField& U =
        patch().lookupPatchField<volVectorField, vector>
        (
            IOobject::groupName("U", group)
        );

    // Slip work W = s_w |u_slip| where U slips (a fixed U: no slip)
    scalarField slipWork(patch().size(), Zero);
    if (!U.fixesValue())
    {
        const fvPatchScalarField& alpha = phaseField("alpha");
        const fvPatchScalarField& nut = phaseField("nut");
        const fvPatchScalarField& rho = phaseField("thermo:rho");
        const vectorField n(patch().nf());
        const vectorField slip(U - n*(n & U));
        const vectorField shear(U.snGrad());
        slipWork = alpha*rho*nut*mag(shear - n*(n & shear))*mag(slip);
    }

    // D = (2/pi)^1/2 (1 - e_b) p T^1/2 = h T, h at the last iterate's T
    const scalar wallDissipation =
        std::sqrt(2/constant::mathematical::pi)*(1 - restitution_);
    const scalarField T(max(*this, patchInternalField()));
    const scalarField& deltas = patch().deltaCoeffs();
    forAll(T, facei)
    {
        const scalar conductivity = kappa[facei];
        if (!(conductivity > VSMALL))
        {
            // No grains at the wall: no energy crosses it
            refValue()[facei] = 0;
            refGrad()[facei] = 0;
            valueFraction()[facei] = 0;
            continue;
        }
        const scalar h =
            T[facei] > VSMALL
          ? wallDissipation*max(p[facei], scalar(0))/std::sqrt(T[facei])
          : 0;
        if (h > 0)
        {
            // dT/dn = W/kappa - (h/kappa) T: f = beta/(beta + delta)
            const scalar beta = h/conductivity;
            refValue()[facei] = slipWork[facei]/h;
            refGrad()[facei] = 0;
            valueFraction()[facei] = beta/(beta + deltas[facei]);
        }
        else
        {
            refValue()[facei] = 0;
            refGrad()[facei] = slipWork[facei]/conductivity;
            valueFraction()[facei] = 0;
        }
    }

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::bumpyBaseTemperatureFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("restitution", restitution_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        bumpyBaseTemperatureFvPatchScalarField
    );
}

// ************************************************************************* //
