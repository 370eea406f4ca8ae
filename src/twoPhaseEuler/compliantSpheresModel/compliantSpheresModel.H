/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)

Class
    Foam::RASModels::compliantSpheresModel

Description
    The particle-phase stress model of twoPhaseEulerFoam for the Jenkins &
    Berzi rheology of dense, collisional flows of compliant spheres
    (MODEL.md; the paper's eqs. 41-47). The theory is local: in every cell
    the granular temperature T follows from the balance of production and
    dissipation (MODEL.md "The local T solve"), so there is no transport
    equation; the pure C++ core (src/compliantSpheres) evaluates the state.

    Per cell, from the particle velocity U and volume fraction alpha:
        D = symm(grad U),  u' = sqrt(2 D':D'),  div u = tr(D),  phi = alpha
    and the core (CFD mode: limitRigid) returns T, the pressure p, the
    effective kinematic viscosity nu = s/(rhoP phi u') (capped at nuMax),
    pPrime = dp/dphi at fixed T and u', the correlation length L and the
    regime.

    What the solver gets:
        nut, nuEff   nu (no molecular part: the phase's laminar viscosity is
                     not part of the granular stress)
        stress       the deviatoric viscous stress alpha rho nu dev(twoSymm(
                     grad U)), whose shear component in simple shear is
                     rho phi nu u' = s; bulk viscosity lambda = 0 (MODEL.md
                     "Derived quantities")
        pPrime       dp/dphi [Pa]: twoPhaseEulerFoam's particle-pressure
                     force is pPrime grad(alpha) (zero on non-coupled
                     boundaries, as for OpenFOAM's own particle models)
        k            (3/2) T,  epsilon  Gamma/(rhoP phi)
    Fields written (group of the phase, e.g. .particles):
        Theta              T [m^2/s^2]
        pParticle          p [Pa]
        pPrime             dp/dphi [Pa]
        correlationLength  L [m]
        regime             0 collisional, 1 jammed, 2 inadmissible
    Each correct() logs one line of counts (cells, jammed, rcpLimited,
    rigidLimited, nuCapped, the most T-solve iterations).

    With `conduction` in effects (issue 30, off by default;
    docs/model-notes.md "Conduction"), T is no longer the local solve's: it
    obeys the balance of fluctuation energy
        (3/2) rhoP [ddt(alpha T) + div(alpha U T) - T (ddt(alpha) +
        div(alpha U))] = div(kappa grad T) + s_coll u' - p_coll div(u) - Gamma
    solved as an fvScalarMatrix in correct(), before the stresses, which
    the core then evaluates at that T (Model::evaluateAtTemperature).
    kappa = (M/6) rhoP phi sigma^2 f (closures/Conductivity.H, keyword
    conductivity), written as kappa.<phase> (the name Debian's
    JohnsonJacksonParticleTheta looks up). Conduction and dissipation are
    implicit (Gamma/T and, where the flow expands, p_coll div(u)/T at the
    last iterate; production explicit), so the steady state is the
    balance's exactly; T is read from 0/Theta.<phase>, whose patches give
    its boundary conditions (bumpyBaseTemperature, JohnsonJacksonParticleTheta,
    zeroGradient at a free surface). A line per correct() counts the cells
    whose T departs from the local solve's by more than 1 % (conduction-set).

Usage
    constant/turbulenceProperties.particles:
    \verbatim
    simulationType  RAS;
    RAS
    {
        RASModel        compliantSpheres;
        turbulence      on;
        printCoeffs     on;
        compliantSpheresCoeffs
        {
            e       0.7;
            mu      0.5;
            kn      1e5;
            effects (pairDistribution friction correlation compliance contactNetwork);
        }
    }
    \endverbatim
    and libs ("libcompliantSpheres.so"); in system/controlDict. See
    compliantSpheresCoefficients.H for every keyword. The explicit part of
    the stress needs a divergence scheme in system/fvSchemes, e.g.
    \verbatim
    div((alphaRhoNu.particles*dev2(T(grad(U.particles)))))  Gauss linear;
    \endverbatim
    0/nut.particles and 0/alphat.particles must exist (OpenFOAM's base
    classes read them); Theta and the other state fields are not read.

    For dense and jammed flows: twoPhaseEulerFoam applies the particle
    pressure only as pPrime grad(alpha), so gradients of p at uniform alpha
    (from gradients of u' or T) do not act on the flow; set the phase's
    alphaMax in phaseProperties above the largest alpha expected (above
    phic in jammed flows) and use implicitPhasePressure yes.
    With `fullPressureGradient on;` in compliantSpheresCoeffs (default
    off) divDevRhoReff also returns the explicit term
    grad(p) - pPrime grad(alpha), so that the particles feel the whole
    grad(p): the solver's pPrime grad(alpha) plus the part from the
    gradients of u' and T at fixed alpha (in a chute flow at uniform alpha
    it is all of the weight's support; tutorials/inclinedChute).

SourceFiles
    compliantSpheresModel.C

\*---------------------------------------------------------------------------*/

#ifndef compliantSpheresModel_H
#define compliantSpheresModel_H

#include "RASModel.H"
#include "eddyViscosity.H"
#include "phaseCompressibleTurbulenceModel.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"

#include "compliantSpheres.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

/*---------------------------------------------------------------------------*\
                    Class compliantSpheresModel Declaration
\*---------------------------------------------------------------------------*/

class compliantSpheresModel
:
    public eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
{
    // Private Data

        //- The particle phase
        const phaseModel& phase_;

        //- The core model, constructed from compliantSpheresCoeffs
        autoPtr<::compliantSpheres::Model> model_;

        //- fullPressureGradient: add grad(p) - pPrime grad(alpha) to the
        //  particle momentum (see Description)
        bool fullPressureGradient_ = false;

        //- pressureFlux secant: the solver's particle-pressure flux uses
        //  the secant slope of p across faces (pPrimeFlux_); tangent: pPrime
        bool secantFlux_ = true;


        // Fields of the local state (see Description)

            volScalarField Theta_;
            volScalarField pParticle_;
            volScalarField pPrime_;

            //- The slope the solver's particle-pressure flux
            //  interpolate(rAU pPrime) snGrad(alpha) is given (pPrime()):
            //  with pressureFlux secant (the default), the |delta alpha|-
            //  weighted mean over the cell's faces of their slopes: pPrime
            //  between two jammed cells, else the secant of p, so that the
            //  face flux carries the jump of p across a jammed free
            //  surface, not pPrime's (correctFluxSlope); with tangent,
            //  pPrime itself. Not written.
            volScalarField pPrimeFlux_;
            volScalarField correlationLength_;
            volScalarField regime_;

            //- Dissipation rate of fluctuation energy per unit mass,
            //  Gamma/(rhoP phi) [m^2/s^3] (for epsilon(); not written)
            volScalarField dissipationRate_;

            //- The fields Debian's JohnsonJacksonParticleSlip and
            //  JohnsonJacksonParticleTheta wall conditions look up, so that
            //  they run with this model: the radial distribution at
            //  contact (held below phic, Model::contactValue) and the
            //  frictional viscosity, which this model does not split off
            //  (0: the conditions then use the whole nut). Not written.
            volScalarField gs0_;
            volScalarField nuFric_;

            //- kappa, the conductivity of fluctuation energy [kg/(m s)]
            //  (conduction on: written; off: 0, not written)
            volScalarField kappa_;

        //- conduction in effects: T from its balance (see Description)
        bool conduction_ = false;

        //- M of the conductivity closure (kappa = (M/6) rhoP phi sigma^2 f)
        scalar conductivityCoefficient_ = 0;


    // Private Member Functions

        //- Read compliantSpheresCoeffs and construct the core model
        void readCoefficients();

        //- The core's state at volume fraction alpha and velocity gradient
        //  gradU
        ::compliantSpheres::Result evaluate
        (
            const scalar alpha,
            const tensor& gradU
        ) const;

        //- The core's state at volume fraction alpha, velocity gradient
        //  gradU and a given T (conduction)
        ::compliantSpheres::Result evaluateAt
        (
            const scalar alpha,
            const tensor& gradU,
            const scalar T
        ) const;

        //- Solve the balance of fluctuation energy for Theta_ (conduction
        //  on; see Description) and set kappa_
        void correctTemperature(const volTensorField& gradU);

        //- Evaluate the core in every cell and on every non-coupled
        //  boundary face; set nut and the state fields (with conduction,
        //  after solving for T when solveTemperature)
        void correctState(const bool solveTemperature);

        //- correctState(true)
        void correctNut();

        //- Set pPrimeFlux_ from p and alpha (pressureFlux secant) or to
        //  pPrime (tangent)
        void correctFluxSlope();

        //- Whether the solver corrects the model after its last outer
        //  corrector only (PIMPLE turbOnFinalIterOnly, true by default):
        //  then every alpha solve of a step uses the last step's pPrime
        bool correctedOnFinalIterationOnly() const;

        //- Warn, once, where the grains' contact network is stiffer than
        //  the time step resolves (Delta t above the time its elastic wave
        //  takes to cross a cell) while the model is corrected after the
        //  last outer corrector only: a packed bed then blows up or never
        //  comes to rest (docs/hard-cases.md section 5a)
        void warnStiffUnderFinalCorrection() const;

        //- Stop the run, before anything is written (as each outer
        //  iteration builds the momentum equations, and in correct()), where the flow
        //  solution has left the model's domain: alpha outside
        //  [0, 1) (MODEL.md) or a non-finite alpha or U. The message names
        //  the cell, the field and, from the elastic wave speed
        //  c = (pPrime/rhoP)^1/2 of the last step, the likely cause
        void checkAdmissible() const;

        //- No copy construct
        compliantSpheresModel(const compliantSpheresModel&) = delete;

        //- No copy assignment
        void operator=(const compliantSpheresModel&) = delete;


public:

    //- The base of OpenFOAM's particle-phase RAS models
    typedef eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    > baseModel;

    //- Runtime type information: the name in turbulenceProperties
    TypeName("compliantSpheres");


    // Constructors

        //- Construct from components (the RAS selection table's signature)
        compliantSpheresModel
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const phaseModel& phase,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~compliantSpheresModel() = default;


    // Member Functions

        //- Re-read compliantSpheresCoeffs (the file was modified)
        virtual bool read();

        //- The effective kinematic viscosity: nu alone
        virtual tmp<volScalarField> nuEff() const
        {
            return this->nut();
        }

        //- The effective kinematic viscosity on a patch: nu alone
        virtual tmp<scalarField> nuEff(const label patchi) const
        {
            return this->nut(patchi);
        }

        //- Fluctuation energy per unit mass, (3/2) T
        virtual tmp<volScalarField> k() const;

        //- Its dissipation rate per unit mass, Gamma/(rhoP phi)
        virtual tmp<volScalarField> epsilon() const;

        //- dp/dphi at fixed T and u' [Pa]
        virtual tmp<volScalarField> pPrime() const;

        //- pPrime interpolated to the faces
        virtual tmp<surfaceScalarField> pPrimef() const;

        //- The deviatoric particle stress, -alpha rho nu dev(twoSymm(grad U))
        virtual tmp<volSymmTensorField> devRhoReff() const;

        //- Its divergence in the particle momentum equation (implicit in U)
        virtual tmp<fvVectorMatrix> divDevRhoReff(volVectorField& U) const;

        //- Evaluate the local rheology for the current U and alpha
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace RASModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
