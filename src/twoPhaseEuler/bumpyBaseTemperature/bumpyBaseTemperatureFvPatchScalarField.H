/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)

Class
    Foam::bumpyBaseTemperatureFvPatchScalarField

Description
    The boundary condition of the granular temperature T at a bumpy base
    of fixed spheres, for the compliantSpheres model with conduction (issue
    30; docs/model-notes.md "Conduction"). The flux of fluctuation energy
    into the flow is the slip work minus the collisional dissipation at the
    wall (the Jenkins & Richman form of the chute papers; Jenkins 1992,
    J. Appl. Mech. 59, 120):

        kappa dT/dn_in = W - D,   W = s_w |u_slip|,
        D = (2/pi)^(1/2) (1 - e_b) p T^(1/2)

    (n_in into the flow; p, kappa the model's at the wall face, s_w the
    particle shear stress there). A wall where U.<phase> is fixed (noSlip,
    a moving wall) has no slip: W = 0; with a slip condition for U
    (JohnsonJacksonParticleSlip) W is the slip velocity times the stress.
    Written as a Robin (mixed) condition with D linear in T at the last
    iterate: dT/dn = W/kappa - beta T, beta = D/(kappa T); at convergence
    the flux is the condition's exactly. Where kappa = 0 (no grains at the
    wall) no energy crosses it (zero gradient). e_b = 1 is an adiabatic
    base (no dissipation), as the free surface (zeroGradient there).

Usage
    0/Theta.particles (with `conduction` in compliantSpheresCoeffs' effects):
    \verbatim
    base
    {
        type        bumpyBaseTemperature;
        restitution 0.663;     // e_b, 0 < e_b <= 1 (e.g. the flow's epsilon)
        value       uniform 1e-4;
    }
    \endverbatim

SourceFiles
    bumpyBaseTemperatureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef bumpyBaseTemperatureFvPatchScalarField_H
#define bumpyBaseTemperatureFvPatchScalarField_H

#include "mixedFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class bumpyBaseTemperatureFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    // Private Data

        //- e_b, the restitution of a collision with the base's spheres
        scalar restitution_;


public:

    //- Runtime type information
    TypeName("bumpyBaseTemperature");


    // Constructors

        bumpyBaseTemperatureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        bumpyBaseTemperatureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        bumpyBaseTemperatureFvPatchScalarField
        (
            const bumpyBaseTemperatureFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        bumpyBaseTemperatureFvPatchScalarField
        (
            const bumpyBaseTemperatureFvPatchScalarField&
        );

        bumpyBaseTemperatureFvPatchScalarField
        (
            const bumpyBaseTemperatureFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new bumpyBaseTemperatureFvPatchScalarField(*this)
            );
        }

        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new bumpyBaseTemperatureFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- The Robin coefficients from the wall's p, kappa and slip
        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
