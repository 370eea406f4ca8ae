/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)

Class
    Foam::fv::uniformAccelerationSource

Description
    Adds rho a to the momentum equation of each selected velocity field, for
    a uniform, constant acceleration a; in a phase's equation of
    twoPhaseEulerFoam (fvOptions(alpha, rho, U)) that is alpha rho a.

    Why: twoPhaseEulerFoam applies gravity through p_rgh = p - rho gh, so in
    a domain periodic along a tilted slope (cyclic p_rgh) the down-slope
    weight of the mixture is balanced by the pressure jump that the cyclic
    suppresses, and nothing drives the flow. A chute flow
    (tutorials/inclinedChute) therefore keeps only the slope-normal part of
    g in constant/g and gives the particles their down-slope weight here.

Usage
    system/fvOptions:
    \verbatim
    slopeGravity
    {
        type            uniformAccelerationSource;
        fields          (U.particles);
        acceleration    (4.387 0 0);    // [m/s^2]
    }
    \endverbatim
    (the library is loaded by controlDict's libs ("libcompliantSpheres.so")).
    A missing or bad `fields` or `acceleration` is a FatalIOError naming it.

SourceFiles
    uniformAccelerationSource.C

\*---------------------------------------------------------------------------*/

#ifndef uniformAccelerationSource_H
#define uniformAccelerationSource_H

#include "fvOption.H"
#include "dimensionedVector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                  Class uniformAccelerationSource Declaration
\*---------------------------------------------------------------------------*/

class uniformAccelerationSource
:
    public option
{
    // Private Data

        //- The acceleration a [m/s^2]
        dimensionedVector acceleration_;


    // Private Member Functions

        //- Read fields and acceleration from the coefficients
        void readCoefficients();


public:

    //- Runtime type information
    TypeName("uniformAccelerationSource");


    // Constructors

        //- Construct from the fvOptions entry
        uniformAccelerationSource
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~uniformAccelerationSource() = default;


    // Member Functions

        //- Without a density the force is undefined: an error
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Add rho a (alpha rho a through fv::option's alpha-rho form)
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Re-read the entry
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
