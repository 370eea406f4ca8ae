/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)
\*---------------------------------------------------------------------------*/

#include "uniformAccelerationSource.H"
#include "fvMatrices.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(uniformAccelerationSource, 0);
    addToRunTimeSelectionTable(option, uniformAccelerationSource, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fv::uniformAccelerationSource::readCoefficients()
{
    if (!coeffs_.found("fields", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs_)
            << name_ << ": missing keyword fields (the velocity fields to"
            << " accelerate, e.g. (U.particles))" << nl << exit(FatalIOError);
    }
    fieldNames_ = coeffs_.get<wordList>("fields", keyType::LITERAL);
    if (fieldNames_.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << name_ << ": fields = () is out of range; admissible: one or"
            << " more velocity field names" << nl << exit(FatalIOError);
    }
    applied_.setSize(fieldNames_.size(), false);

    if (!coeffs_.found("acceleration", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs_)
            << name_ << ": missing keyword acceleration (a vector [m/s^2])"
            << nl << exit(FatalIOError);
    }
    const vector a = coeffs_.get<vector>("acceleration", keyType::LITERAL);
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (!std::isfinite(a[i]))
        {
            FatalIOErrorInFunction(coeffs_)
                << name_ << ": acceleration = " << a << " is out of range;"
                << " admissible: a finite vector [m/s^2]" << nl
                << exit(FatalIOError);
        }
    }
    acceleration_.value() = a;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::uniformAccelerationSource::uniformAccelerationSource
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    acceleration_("acceleration", dimAcceleration, Zero)
{
    readCoefficients();
    Info<< "    " << type() << " " << name_ << ": acceleration "
        << acceleration_.value() << " on " << fieldNames_ << endl;
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

void Foam::fv::uniformAccelerationSource::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    FatalErrorInFunction
        << type() << " " << name_ << ": the equation of "
        << eqn.psi().name() << " has no density; this source needs a"
        << " momentum equation with rho (or alpha and rho)" << nl
        << exit(FatalError);
}


void Foam::fv::uniformAccelerationSource::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    // A body force on the right-hand side: the matrix fvOptions returns is
    // added to the right of the momentum equation's ==
    eqn += rho*acceleration_;
}


bool Foam::fv::uniformAccelerationSource::read(const dictionary& dict)
{
    if (option::read(dict))
    {
        readCoefficients();
        return true;
    }
    return false;
}


// ************************************************************************* //
