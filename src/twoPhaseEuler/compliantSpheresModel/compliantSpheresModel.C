/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)
\*---------------------------------------------------------------------------*/

#include "compliantSpheresModel.H"
#include "compliantSpheresCoefficients.H"
#include "compliantSpheresCounts.H"
#include "particlePhase.H"

#include "addToRunTimeSelectionTable.H"
#include "fvc.H"
#include "fvm.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{
    // The RAS selection table of twoPhaseEulerFoam's particle phases
    // (defined in Debian's libphaseCompressibleTurbulenceModels.so)
    typedef RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
        phaseRASModel;

    defineTypeNameAndDebug(compliantSpheresModel, 0);
    addToRunTimeSelectionTable(phaseRASModel, compliantSpheresModel, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

// The helpers every particle model shares (particlePhase.H)
using Foam::particlePhase::modelVolumeFraction;
using Foam::particlePhase::uniformValue;
using Foam::particlePhase::stateField;

namespace
{

//- Whether compliantSpheresCoeffs' effects name conduction (read before the
//  coefficients, since Theta's construction depends on it)
bool conductionIn(const Foam::dictionary& coeffs)
{
    if (!coeffs.found("effects", Foam::keyType::LITERAL)) return false;
    Foam::ITstream& is = coeffs.lookup("effects", Foam::keyType::LITERAL);
    for (const Foam::token& item : is)
    {
        if (item.isWord() && item.wordToken() == "conduction") return true;
    }
    return false;
}

//- Theta's values: read from 0/ (with its boundary conditions) when
//  conduction transports it, else 0 (a state field of the local solve, not
//  read). Not registered: the model's Theta_ takes them over under its own
//  registered name.
Foam::tmp<Foam::volScalarField> temperatureField
(
    const Foam::volVectorField& U,
    const bool transported
)
{
    using namespace Foam;
    const IOobject io
    (
        IOobject::groupName("Theta", U.group()),
        U.time().timeName(),
        U.mesh(),
        transported ? IOobject::MUST_READ : IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
    if (transported)
    {
        return tmp<volScalarField>::New(io, U.mesh());
    }
    return tmp<volScalarField>::New
    (
        io, U.mesh(), dimensionedScalar(sqr(dimVelocity), Zero)
    );
}

//- The flow's inputs to the core from the velocity gradient (MODEL.md
//  "Symbols and inputs"): u' = sqrt(2 D':D') and div u = tr(D), D = symm(grad U)
struct Kinematics
{
    Foam::scalar shearRate;
    Foam::scalar divU;

    explicit Kinematics(const Foam::tensor& gradU)
    {
        const Foam::symmTensor D(Foam::symm(gradU));
        const Foam::symmTensor deviatoricD(Foam::dev(D));
        shearRate = std::sqrt(2*(deviatoricD && deviatoricD));
        divU = Foam::tr(D);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::RASModels::compliantSpheresModel::readCoefficients()
{
    particlePhase::requireCoefficients
    (
        this->RASDict_, typeName, "compliantSpheresCoefficients.H"
    );

    // sigma and rhoP default to the phase's diameter and density
    const scalar phaseDiameter = uniformValue(phase_.d()());
    const scalar phaseDensity = uniformValue(phase_.rho());

    const compliantSpheresCoefficients coefficients
    (
        this->coeffDict_, phaseDiameter, phaseDensity
    );
    model_ = coefficients.model();
    fullPressureGradient_ = coefficients.fullPressureGradient();
    secantFlux_ = coefficients.secantPressureFlux();
    if (coefficients.conduction() != conduction_)
    {
        // Theta was constructed (read from 0/ or not) for the other choice
        FatalIOErrorInFunction(this->coeffDict_)
            << typeName << ": effects gained or lost conduction while the run"
            << " went on; admissible: the choice the run started with"
            << exit(FatalIOError);
    }
    conductivityCoefficient_ =
        coefficients.conductivity().coefficient(coefficients.material().e);

    const ::compliantSpheres::Material& material = model_->material();
    Info<< typeName << ": phase " << phase_.name()
        << ", sigma " << material.sigma
        << ", rhoP " << material.rhoP
        << ", e " << material.e
        << ", mu " << material.mu
        << ", beta0 " << material.beta0
        << ", kn " << model_->contactStiffness()
        << ", effects " << model_->effects().str().c_str()
        << (conduction_ ? "+conduction" : "")
        << ", radialDistribution " << model_->closures().radial->name
        << ", effectiveRestitution " << model_->closures().restitution->name
        << ", fullPressureGradient "
        << (fullPressureGradient_ ? "on" : "off")
        << ", pressureFlux " << (secantFlux_ ? "secant" : "tangent")
        << nl
        << typeName << ": correlationLength "
        << model_->closures().correlation->name
        << ", criticalVolumeFraction " << model_->closures().critical->name
        << ", networkStressRatio " << model_->closures().network->name
        << ", networkOnset " << model_->closures().onset->name
        << nl
        << typeName << ": epsilon " << model_->effectiveRestitution()
        << ", phic " << model_->criticalVolumeFraction()
        << ", J " << model_->pairCorrection()
        << ", tauc " << model_->contactDuration()
        << ", nuMax " << model_->limiters().nuMax
        << endl;
    if (conduction_)
    {
        Info<< typeName << ": conduction on, conductivity "
            << coefficients.conductivity().name << ", M "
            << conductivityCoefficient_ << endl;
    }
    warnStiffUnderFinalCorrection();
}


::compliantSpheres::Result
Foam::RASModels::compliantSpheresModel::evaluate
(
    const scalar alpha,
    const tensor& gradU
) const
{
    const Kinematics flow(gradU);
    return model_->evaluate(modelVolumeFraction(alpha), flow.shearRate, flow.divU);
}


::compliantSpheres::Result
Foam::RASModels::compliantSpheresModel::evaluateAt
(
    const scalar alpha,
    const tensor& gradU,
    const scalar T
) const
{
    return model_->evaluateAtTemperature
    (
        modelVolumeFraction(alpha), Kinematics(gradU).shearRate, max(T, scalar(0))
    );
}


bool Foam::RASModels::compliantSpheresModel::correctedOnFinalIterationOnly() const
{
    return particlePhase::correctedOnFinalIterationOnly(this->mesh_);
}


void Foam::RASModels::compliantSpheresModel::warnStiffUnderFinalCorrection() const
{
    const ::compliantSpheres::Material& material = model_->material();
    if (!model_->effects().contactNetwork || !material.hasStiffness())
    {
        return;
    }
    // The jammed network's pPrime = (pi/8) E (eq. 44 at fixed u') and its
    // wave c = (pPrime/rhoP)^1/2 against the smallest cell spacing
    const scalar waveSpeed = std::sqrt
    (
        ::compliantSpheres::constants::pi/8
       *material.resolvedYoungsModulus()/material.rhoP
    );
    const scalar spacing = 1/returnReduce
    (
        max(this->mesh_.deltaCoeffs().primitiveField()), maxOp<scalar>()
    );
    const scalar crossings =
        this->mesh_.time().deltaTValue()*waveSpeed/spacing;
    if (crossings > 1 && correctedOnFinalIterationOnly())
    {
        WarningInFunction
            << typeName << ": the time step is " << crossings << " times the "
            << spacing/waveSpeed << " s the contact network's elastic wave"
            << " (c = ((pi/8) E/rhoP)^1/2 = " << waveSpeed << " m/s) takes to"
            << " cross a cell, and the model is corrected after the last outer"
            << " corrector only (PIMPLE turbOnFinalIterOnly true): where these"
            << " grains pack, the alpha solve uses the last step's pPrime and"
            << " the bed blows up or never comes to rest. Set PIMPLE {"
            << " turbOnFinalIterOnly false; nOuterCorrectors 3; } (or more),"
            << " or deltaT <= " << spacing/waveSpeed << " s with a softer"
            << " numerical stiffness (compliant-spheres plan)." << endl;
    }
}


void Foam::RASModels::compliantSpheresModel::checkAdmissible() const
{
    particlePhase::checkAdmissible
    (
        typeName, this->alpha_, this->U_, pPrime_, model_->material().rhoP
    );
}


void Foam::RASModels::compliantSpheresModel::correctFluxSlope()
{
    // The secant particle-pressure flux (particlePhase.C: why and how)
    particlePhase::correctFluxSlope
    (
        secantFlux_, model_->criticalVolumeFraction(),
        this->alpha_, pParticle_, pPrime_, pPrimeFlux_
    );
}


void Foam::RASModels::compliantSpheresModel::correctTemperature
(
    const volTensorField& gradU
)
{
    // The balance of fluctuation energy with conduction (issue 30;
    // docs/model-notes.md "Conduction"): each term is the local model's
    // at the last iterate T* of T (Picard), with the dissipation Gamma
    // and, where the flow expands, the work p_coll div(u) implicit as
    // (Gamma/T*) T, the production s_coll u' - p_coll div(u) explicit: at
    // convergence T* = T, so the steady state is the balance's exactly.
    const volScalarField& alpha = this->alpha_;
    const ::compliantSpheres::Material& material = model_->material();
    const scalar phic = model_->criticalVolumeFraction();
    const fvMesh& mesh = this->mesh_;

    // T* from below: a fraction of the local T (so that a cold start, T = 0,
    // where production and dissipation both vanish, grows) and a tiny
    // absolute value (Gamma/T* finite where the local T is 0 too)
    const scalar temperatureFloor = 1e-6;
    const scalar smallTemperature = 1e-30;

    auto internalField = [&](const char* name, const dimensionSet& dims)
    {
        return volScalarField::Internal
        (
            IOobject(IOobject::groupName(name, this->U_.group()), mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(dims, Zero)
        );
    };
    volScalarField::Internal production
    (
        internalField("conductionProduction", dimPressure/dimTime)
    );
    volScalarField::Internal sink
    (
        internalField("conductionSink", dimDensity/dimTime)
    );
    volScalarField::Internal localTemperature
    (
        internalField("localTheta", sqr(dimVelocity))
    );

    try
    {
        scalarField& kappa = kappa_.primitiveFieldRef();
        forAll(alpha, celli)
        {
            const Kinematics flow(gradU[celli]);
            const scalar shearRate = flow.shearRate;
            const scalar divU = flow.divU;
            const scalar phi = modelVolumeFraction(alpha[celli]);

            const ::compliantSpheres::Result local =
                model_->evaluate(phi, shearRate, divU);
            localTemperature[celli] = std::isfinite(local.T) ? local.T : 0;

            const scalar T = max
            (
                max(Theta_[celli], temperatureFloor*localTemperature[celli]),
                smallTemperature
            );
            ::compliantSpheres::Stresses working{0, 0, 0, 0, 0};  // 0 if inadmissible
            const ::compliantSpheres::Result state =
                model_->evaluateAtTemperature(phi, shearRate, T, &working);
            const scalar work = working.s*shearRate - working.p*divU;
            production[celli] = max(work, scalar(0));
            sink[celli] = (state.Gamma + max(-work, scalar(0)))/T;
            kappa[celli] = ::compliantSpheres::conductivity
            (
                conductivityCoefficient_, material.rhoP, material.sigma,
                state.regime == ::compliantSpheres::Regime::jammed ? phic : phi,
                state.collisionFrequency
            );
            if (!std::isfinite(sink[celli]) || !std::isfinite(kappa[celli]))
            {
                FatalErrorInFunction
                    << typeName << ": no finite balance of fluctuation energy"
                    << " in cell " << celli << " (alpha " << alpha[celli]
                    << ", T " << Theta_[celli] << ", grad(U) "
                    << gradU[celli] << ")" << exit(FatalError);
            }
        }

        // kappa on the boundary faces, at the face's state (the Laplacian's
        // face values there; what the T wall conditions read)
        forAll(alpha.boundaryField(), patchi)
        {
            const fvPatchScalarField& alphaFaces = alpha.boundaryField()[patchi];
            if (alphaFaces.coupled()) continue;
            const fvPatchTensorField& gradUFaces = gradU.boundaryField()[patchi];
            const fvPatchScalarField& thetaFaces = Theta_.boundaryField()[patchi];
            scalarField& faces = kappa_.boundaryFieldRef()[patchi];
            forAll(alphaFaces, facei)
            {
                const scalar phi = modelVolumeFraction(alphaFaces[facei]);
                const ::compliantSpheres::Result state =
                    evaluateAt(alphaFaces[facei], gradUFaces[facei], thetaFaces[facei]);
                faces[facei] = ::compliantSpheres::conductivity
                (
                    conductivityCoefficient_, material.rhoP, material.sigma,
                    state.regime == ::compliantSpheres::Regime::jammed ? phic : phi,
                    state.collisionFrequency
                );
            }
        }
    }
    catch (const ::compliantSpheres::InputError& error)
    {
        FatalErrorInFunction
            << typeName << ": " << error.what() << nl
            << "    (the particle velocity gradient or T is not finite)"
            << exit(FatalError);
    }
    kappa_.correctBoundaryConditions();

    // Where the phase is absent every term vanishes with alpha: where alpha
    // is below residualAlpha a weight (3/2) rhoP (residualAlpha - alpha)/dt
    // holds T at its last value, so that the matrix stays regular (its
    // diagonal at least that of alpha = residualAlpha). It acts in those
    // cells only: relaxing the air's cells to their local T (a phantom
    // particle velocity's shear) fed energy into a free surface and kept a
    // layer below h_stop flowing, the more the smaller the step
    volScalarField::Internal residual
    (
        internalField("conductionResidual", dimDensity/dimTime)
    );
    const scalar residualAlpha = phase_.residualAlpha().value();
    forAll(residual, celli)
    {
        residual[celli] =
            1.5*material.rhoP*max(residualAlpha - alpha[celli], scalar(0))
           /mesh.time().deltaTValue();
    }

    fvScalarMatrix temperatureEqn
    (
        1.5*
        (
            fvm::ddt(alpha, this->rho_, Theta_)
          + fvm::div(this->alphaRhoPhi_, Theta_, "div(alphaRhoPhi,Theta)")
          - fvm::Sp(fvc::ddt(alpha, this->rho_) + fvc::div(this->alphaRhoPhi_), Theta_)
        )
      - fvm::laplacian(kappa_, Theta_, "laplacian(kappa,Theta)")
     ==
        production
      - fvm::Sp(sink + residual, Theta_)
      + residual*Theta_.oldTime()()
    );
    temperatureEqn.relax();
    temperatureEqn.solve();
    Theta_.max(dimensionedScalar(sqr(dimVelocity), Zero));

    // The cells of grains (phi >= 1e-3) whose T the conduction sets:
    // |T/T_local - 1| > 1 % (in the air T is the local one's by the
    // residual weight, and either is ~ 0)
    label departed = 0;
    label grains = 0;
    scalar largest = 0;
    forAll(Theta_, celli)
    {
        if (!(localTemperature[celli] > 0) || alpha[celli] < 1e-3) continue;
        ++grains;
        const scalar departure = mag(Theta_[celli]/localTemperature[celli] - 1);
        largest = max(largest, departure);
        if (departure > 0.01) ++departed;
    }
    reduce(departed, sumOp<label>());
    reduce(grains, sumOp<label>());
    reduce(largest, maxOp<scalar>());
    Info<< typeName << ": conduction: conduction-set cells " << departed
        << " of " << grains << " with grains (|T/T_local - 1| > 0.01),"
        << " largest |T/T_local - 1| " << largest << endl;
}


void Foam::RASModels::compliantSpheresModel::correctNut()
{
    correctState(true);
}


void Foam::RASModels::compliantSpheresModel::correctState
(
    const bool solveTemperature
)
{
    const volTensorField gradU(fvc::grad(this->U_));
    if (conduction_ && solveTemperature)
    {
        correctTemperature(gradU);
    }
    const volScalarField& alpha = this->alpha_;

    const scalar rhoP = model_->material().rhoP;

    // The values of every state field at one set of positions (the cells,
    // or the faces of one patch); assigning allocates nothing.
    struct stateValues
    {
        scalarField& nut;
        scalarField& T;
        scalarField& p;
        scalarField& pPrime;
        scalarField& L;
        scalarField& regime;
        scalarField& dissipation;
    };

    auto assign = [&]
    (
        stateValues& values,
        const label i,
        const ::compliantSpheres::Result& result,
        const scalar alphaValue
    )
    {
        values.nut[i] = result.nu;
        values.T[i] = result.T;
        values.p[i] = result.p;
        values.pPrime[i] = result.pPrime;
        values.L[i] = result.L;
        values.regime[i] = scalar(int(result.regime));
        // The core's Gamma per unit mass, Gamma/(rhoP phi); at phi = 0 its
        // limit, 0 (Gamma carries phi f, and f vanishes with phi)
        const scalar phi = modelVolumeFraction(alphaValue);
        values.dissipation[i] = phi > 0 ? result.Gamma/(rhoP*phi) : 0;
    };

    compliantSpheresCounts counts;

    try
    {
        stateValues cells
        {
            this->nut_.primitiveFieldRef(),
            Theta_.primitiveFieldRef(),
            pParticle_.primitiveFieldRef(),
            pPrime_.primitiveFieldRef(),
            correlationLength_.primitiveFieldRef(),
            regime_.primitiveFieldRef(),
            dissipationRate_.primitiveFieldRef()
        };

        forAll(alpha, celli)
        {
            // With conduction, at the transported T; else the local solve
            const ::compliantSpheres::Result result =
                conduction_
              ? evaluateAt(alpha[celli], gradU[celli], Theta_[celli])
              : evaluate(alpha[celli], gradU[celli]);

            if (!std::isfinite(result.T) || !std::isfinite(result.nu))
            {
                FatalErrorInFunction
                    << typeName << ": no finite state in cell " << celli
                    << " (alpha " << alpha[celli]
                    << ", grad(U) " << gradU[celli] << "): T " << result.T
                    << ", nu " << result.nu << ", regime "
                    << ::compliantSpheres::regimeName(result.regime)
                    << exit(FatalError);
            }

            assign(cells, celli, result, alpha[celli]);
            counts.add(result);
        }

        // Coupled patches (cyclic, processor) take their neighbours' values
        this->nut_.correctBoundaryConditions();
        Theta_.correctBoundaryConditions();
        pParticle_.correctBoundaryConditions();
        pPrime_.correctBoundaryConditions();
        correlationLength_.correctBoundaryConditions();
        regime_.correctBoundaryConditions();
        dissipationRate_.correctBoundaryConditions();

        // The radial distribution the Johnson & Jackson wall conditions
        // read, in the cells and at every boundary face (coupled ones
        // included: a value at the face's own alpha)
        forAll(alpha, celli)
        {
            gs0_[celli] = model_->contactValue(max(alpha[celli], scalar(0)));
        }
        forAll(alpha.boundaryField(), patchi)
        {
            const fvPatchScalarField& alphaFaces = alpha.boundaryField()[patchi];
            scalarField& faces = gs0_.boundaryFieldRef()[patchi];
            forAll(alphaFaces, facei)
            {
                faces[facei] = model_->contactValue(max(alphaFaces[facei], scalar(0)));
            }
        }

        // Other patches: the state at the face, from the boundary values of
        // alpha and of grad(U) (whose normal part is the patch's snGrad), so
        // that a wall's stress uses the wall's shear rate
        forAll(alpha.boundaryField(), patchi)
        {
            const fvPatchScalarField& alphaFaces =
                alpha.boundaryField()[patchi];
            if (alphaFaces.coupled())
            {
                continue;
            }
            const fvPatchTensorField& gradUFaces =
                gradU.boundaryField()[patchi];

            stateValues faces
            {
                this->nut_.boundaryFieldRef()[patchi],
                Theta_.boundaryFieldRef()[patchi],
                pParticle_.boundaryFieldRef()[patchi],
                pPrime_.boundaryFieldRef()[patchi],
                correlationLength_.boundaryFieldRef()[patchi],
                regime_.boundaryFieldRef()[patchi],
                dissipationRate_.boundaryFieldRef()[patchi]
            };

            const scalarField thetaFaces(Theta_.boundaryField()[patchi]);
            forAll(alphaFaces, facei)
            {
                assign
                (
                    faces, facei,
                    conduction_
                  ? evaluateAt(alphaFaces[facei], gradUFaces[facei], thetaFaces[facei])
                  : evaluate(alphaFaces[facei], gradUFaces[facei]),
                    alphaFaces[facei]
                );
            }

            // No particle-pressure flux through non-coupled boundaries (the
            // solver's flux there is pPrime snGrad(alpha)), as in OpenFOAM's
            // own particle-phase models
            faces.pPrime = 0;
        }
    }
    catch (const ::compliantSpheres::InputError& error)
    {
        // alpha is bounded before the call, so only a non-finite velocity
        // gradient gets here: the flow solution has already failed
        FatalErrorInFunction
            << typeName << ": " << error.what() << nl
            << "    (the particle velocity gradient is not finite)"
            << exit(FatalError);
    }

    counts.reduce();
    Info<< typeName << ": " << counts << endl;

    correctFluxSlope();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::compliantSpheresModel::compliantSpheresModel
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const phaseModel& phase,
    const word& propertiesName,
    const word& type
)
:
    baseModel
    (
        type,
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        phase,
        propertiesName
    ),
    phase_(phase),
    model_(),
    Theta_
    (
        stateField("Theta", U, IOobject::AUTO_WRITE),
        temperatureField(U, conductionIn(this->coeffDict_))
    ),
    pParticle_
    (
        stateField("pParticle", U, IOobject::AUTO_WRITE),
        U.mesh(),
        dimensionedScalar(dimPressure, Zero)
    ),
    pPrime_
    (
        stateField("pPrime", U, IOobject::AUTO_WRITE),
        U.mesh(),
        dimensionedScalar(dimPressure, Zero)
    ),
    pPrimeFlux_
    (
        stateField("pPrimeFlux", U, IOobject::NO_WRITE),
        U.mesh(),
        dimensionedScalar(dimPressure, Zero)
    ),
    correlationLength_
    (
        stateField("correlationLength", U, IOobject::AUTO_WRITE),
        U.mesh(),
        dimensionedScalar(dimLength, Zero)
    ),
    regime_
    (
        stateField("regime", U, IOobject::AUTO_WRITE),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),
    dissipationRate_
    (
        stateField("dissipationRate", U, IOobject::NO_WRITE),
        U.mesh(),
        dimensionedScalar(sqr(dimVelocity)/dimTime, Zero)
    ),
    gs0_
    (
        stateField("gs0", U, IOobject::NO_WRITE),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),
    nuFric_
    (
        stateField("nuFric", U, IOobject::NO_WRITE),
        U.mesh(),
        dimensionedScalar(sqr(dimLength)/dimTime, Zero)
    ),
    kappa_
    (
        stateField
        (
            "kappa", U,
            conductionIn(this->coeffDict_) ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimDensity*sqr(dimLength)/dimTime, Zero)
    ),
    conduction_(conductionIn(this->coeffDict_))
{
    if (type == typeName)
    {
        this->printCoeffs(type);
    }

    readCoefficients();

    // twoPhaseEulerFoam corrects the particle stresses only at the end of
    // a time step, so the first momentum equation would otherwise use the
    // nut read from 0/: start from the state of the initial fields (with
    // conduction, at the T read from 0/: nothing is solved before the run)
    correctState(false);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::RASModels::compliantSpheresModel::read()
{
    if (baseModel::read())
    {
        readCoefficients();
        return true;
    }
    return false;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::compliantSpheresModel::k() const
{
    // Fluctuation energy per unit mass, (3/2) T
    return volScalarField::New
    (
        IOobject::groupName("k", this->U_.group()),
        1.5*Theta_
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::compliantSpheresModel::epsilon() const
{
    return dissipationRate_;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::compliantSpheresModel::pPrime() const
{
    return pPrimeFlux_;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::compliantSpheresModel::pPrimef() const
{
    return fvc::interpolate(pPrimeFlux_);
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::compliantSpheresModel::devRhoReff() const
{
    return particlePhase::devRhoReff
    (
        this->alpha_, this->rho_, this->nut_, this->U_
    );
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::RASModels::compliantSpheresModel::divDevRhoReff
(
    volVectorField& U
) const
{
    // The solver builds the momentum equations after each outer iteration's
    // alpha solve and before the energy equations: a flow that has left the
    // model's domain is stopped here, with its cause, before the gas
    // thermodynamics fails on it (a negative T, without a word about alpha)
    checkAdmissible();

    tmp<fvVectorMatrix> tEqn
    (
        particlePhase::divDevRhoReff(this->alpha_, this->rho_, this->nut_, U)
    );
    if (fullPressureGradient_)
    {
        // The solver applies the force -pPrime grad(alpha) (in its pressure
        // equation, implicitly in alpha); the rest of -grad(p), from the
        // gradients of u' and T at fixed alpha, enters here, explicit (p of
        // the last correct()), as cell-centred gradients. (The same
        // difference built on the faces, snGrad(p) - pPrime snGrad(alpha),
        // cancels the solver's implicit face term explicitly and diverges
        // in the first steps of tutorials/inclinedChute.)
        tEqn.ref() +=
            fvc::grad(pParticle_) - pPrimeFlux_*fvc::grad(this->alpha_);
    }
    return tEqn;
}


void Foam::RASModels::compliantSpheresModel::correct()
{
    baseModel::correct();

    if (!this->turbulence_)
    {
        return;
    }

    checkAdmissible();
    correctNut();
}


// ************************************************************************* //
