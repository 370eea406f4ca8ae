/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)

Class
    Foam::compliantSpheresCoefficients

Description
    Reads the `compliantSpheresCoeffs` dictionary of the particle phase's
    turbulenceProperties into the inputs of the pure C++ core
    (src/compliantSpheres: Material, Effects, Closures, Limiters,
    SolveControls) and constructs the core model from them.

    Every error is a FatalIOError on the dictionary that names the keyword,
    the value given and the admissible range (MODEL.md "Symbols and
    inputs"); the core's InputError is converted, so the words are the
    same as those of the Python reference.  The reader only reads: the
    ranges (kn or E included), the effect names, the closure names and the
    CFD defaults (Limiters::cfd()) are the core's.  What stays here is what
    only a dictionary has: unknown keywords, missing required keywords, the
    phase's diameter and density as defaults, and the fullPressureGradient
    switch; the first three and the word pressureFlux are read by the base
    particleCoefficientReader, which muICoefficients shares.  (Foam::Enum is not used for the closures: it maps a compile-time
    enum, and the core's tables are the one list of names.)

    Keywords (SI units; MODEL.md symbols):
    \table
        Keyword              | Meaning                          | Default
        sigma                | sphere diameter [m]              | phase's d
        rhoP                 | material density [kg/m^3]        | phase's rho
        e                    | normal restitution, 0 < e < 1    | required
        mu                   | sliding friction, >= 0           | required
        beta0                | tangential restitution, [-1, 1]  | 0
        kn                   | contact stiffness [N/m], > 0     | (kn or E)
        E                    | Young's modulus [Pa], > 0        | (kn or E)
        phic                 | critical volume fraction         | phic(mu)
        effects              | word list or all/none            | all
        closures             | a preset: default or calibrated  | default
        radialDistribution   | a name of its closure table      | preset's
        effectiveRestitution | a name of its closure table      | preset's
        correlationLength    | a name of its closure table      | preset's
        criticalVolumeFraction | a name of its closure table    | preset's
        networkStressRatio   | a name of its closure table      | preset's
        networkOnset         | a name of its closure table      | preset's
        rcpGap               | delta below 0.64 for B           | 1e-4
        phicGap              | gap below phic for rigid g0      | 1e-3
        nuMax                | cap on nu [m^2/s]                | 1e3
        fullPressureGradient | also apply grad(p) - pPrime grad(alpha) | off
        pressureFlux         | slope of the solver's particle-pressure flux: secant or tangent (pPrime) | secant
        tolerance            | T-solve tolerance                | 1e-14
        maxIterations        | T-solve iteration cap            | 100
    \endtable
    The closure and preset names are those of the core's tables
    (src/compliantSpheres/closures; MODEL.md "Closures"); a wrong name is
    an error (FatalIOError) naming the keyword and listing them.  The
    preset sets the closures' constants; a family keyword overrides its
    closure only.
    kn or E (exactly one) is required when `compliance` is on. `Prt` is
    accepted too (read by OpenFOAM's EddyDiffusivity); any other keyword is
    an error, so that a misspelt optional keyword cannot pass unnoticed.

    The CFD limiter `limitRigid` is always on (docs/model-notes.md
    "Limiters"): rigid spheres at phi >= phic - phicGap are limited and
    counted, not rejected.

SourceFiles
    compliantSpheresCoefficients.C

\*---------------------------------------------------------------------------*/

#ifndef compliantSpheresCoefficients_H
#define compliantSpheresCoefficients_H

#include "dictionary.H"
#include "autoPtr.H"
#include "particleCoefficientReader.H"

#include "compliantSpheres.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                Class compliantSpheresCoefficients Declaration
\*---------------------------------------------------------------------------*/

class compliantSpheresCoefficients
:
    public particleCoefficientReader
{
    // Private Data

        ::compliantSpheres::Material material_;
        ::compliantSpheres::Effects effects_;
        ::compliantSpheres::Closures closures_;
        ::compliantSpheres::Limiters limiters_;
        ::compliantSpheres::SolveControls solveControls_;

        //- The transport effect conduction (issue 30): T from its balance
        bool conduction_;

        //- Its conductivity closure (closures/Conductivity.H)
        const ::compliantSpheres::ConductivityClosure* conductivity_;

        //- Add the part of grad(p) the solver misses (compliantSpheresModel.H)
        bool fullPressureGradient_;
        bool secantPressureFlux_;


    // Private Member Functions

        // (fail, checkKeywords, required, optional, phaseProperty and the
        // word pressureFlux: particleCoefficientReader, shared with muI)

        //- The `effects` entry: a word list, or one of the words all, none
        void readEffects();

        //- The two closure selections
        void readClosures();

        //- The switch fullPressureGradient (on/off; default off)
        void readFullPressureGradient();

        //- The conductivity closure (conduction on only)
        void readConductivity();


public:

    // Constructors

        //- Read from compliantSpheresCoeffs. `phaseDiameter` and
        //  `phaseDensity` are the particle phase's (uniform) diameter and
        //  density, NaN where they are not uniform.
        compliantSpheresCoefficients
        (
            const dictionary& dict,
            const scalar phaseDiameter,
            const scalar phaseDensity
        );


    // Member Functions

        //- Construct the core model; its validation errors (InputError)
        //  become FatalIOErrors naming the keyword
        autoPtr<::compliantSpheres::Model> model() const;

        const ::compliantSpheres::Material& material() const
        {
            return material_;
        }

        const ::compliantSpheres::Effects& effects() const
        {
            return effects_;
        }

        const ::compliantSpheres::Closures& closures() const
        {
            return closures_;
        }

        const ::compliantSpheres::Limiters& limiters() const
        {
            return limiters_;
        }

        const ::compliantSpheres::SolveControls& solveControls() const
        {
            return solveControls_;
        }

        //- conduction in effects: T solved from its balance (issue 30)
        bool conduction() const
        {
            return conduction_;
        }

        //- The conductivity closure (the default row without conduction)
        const ::compliantSpheres::ConductivityClosure& conductivity() const
        {
            return *conductivity_;
        }

        bool fullPressureGradient() const
        {
            return fullPressureGradient_;
        }

        //- pressureFlux secant (true) or tangent (false)
        bool secantPressureFlux() const
        {
            return secantPressureFlux_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
