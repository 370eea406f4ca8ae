/*---------------------------------------------------------------------------*\
    compliantSpheres for OpenFOAM v1912 (twoPhaseEulerFoam particle phase)
\*---------------------------------------------------------------------------*/

#include "compliantSpheresCoefficients.H"
#include "wordList.H"
#include "ITstream.H"
#include "OStringStream.H"
#include "Switch.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::compliantSpheresCoefficients::readEffects()
{
    // MODEL.md "The effects"; the full model unless told otherwise.  A word
    // (all, none) or a word list; the core parses and checks the names, as
    // the spelling names joined by '+' that it shares with the Python
    // reference.
    if (!dict_.found("effects", keyType::LITERAL))
    {
        effects_ = ::compliantSpheres::Effects::all();
        return;
    }
    ITstream& is = dict_.lookup("effects", keyType::LITERAL);
    const wordList names =
        is.size() == 1 && is[0].isWord()
      ? wordList(1, is[0].wordToken())
      : dict_.get<wordList>("effects", keyType::LITERAL);
    if (names.empty())
    {
        // The core reads an empty spelling as "all": an empty list is an error
        fail
        (
            "effects",
            "effects = () is out of range; admissible: a list of "
          + std::string(::compliantSpheres::Effects::admissibleSpelling())
        );
    }
    // `conduction` is the one transport effect (issue 30): not a switch of
    // the local core, so it is taken out here; the rest is the core's
    std::string spelling;
    for (const word& name : names)
    {
        if (name == "conduction")
        {
            conduction_ = true;
            continue;
        }
        spelling += (spelling.empty() ? "" : "+") + name;
    }
    if (spelling.empty())
    {
        fail
        (
            "effects",
            "effects = (conduction) is out of range; admissible: conduction "
            "together with the local effects (all, none or their names), "
            "e.g. (all conduction)"
        );
    }
    try
    {
        effects_ = ::compliantSpheres::Effects::parse(spelling);
    }
    catch (const ::compliantSpheres::InputError& error)
    {
        fail("effects", error.what());
    }
}


void Foam::compliantSpheresCoefficients::readClosures()
{
    // The names and the defaults are the core's tables
    // (src/compliantSpheres/closures, CriticalVolumeFraction.H); so is the
    // message that lists the valid names.  `closures` names a preset (its
    // closures and constants; default: the first preset, MODEL.md's
    // closures); each family keyword that is given overrides the preset's.
    const auto nameOf = [this](const char* keyword)
    {
        return std::string
        (
            dict_.getOrDefault<Foam::word>(keyword, "", keyType::LITERAL)
        );
    };
    try
    {
        closures_ = ::compliantSpheres::Closures::select
        (
            nameOf(::compliantSpheres::radialDistributionKeyword),
            nameOf(::compliantSpheres::effectiveRestitutionKeyword),
            nameOf(::compliantSpheres::correlationLengthKeyword),
            nameOf(::compliantSpheres::criticalVolumeFractionKeyword),
            nameOf(::compliantSpheres::presetKeyword),
            nameOf(::compliantSpheres::networkStressRatioKeyword),
            nameOf(::compliantSpheres::networkOnsetKeyword)
        );
    }
    catch (const ::compliantSpheres::InputError& error)
    {
        fail(error.parameter(), error.what());
    }
}


void Foam::compliantSpheresCoefficients::readFullPressureGradient()
{
    // Opt-in, off by default: without it the solver sees the particle
    // pressure only as pPrime grad(alpha) (compliantSpheresModel.H)
    if (!dict_.found("fullPressureGradient", keyType::LITERAL))
    {
        return;
    }
    const char* const admissible =
        "; admissible: on or off (or yes/no, true/false)";
    ITstream& is = dict_.lookup("fullPressureGradient", keyType::LITERAL);
    if (is.size() != 1 || !is[0].isWord())
    {
        OStringStream given;
        forAll(is, i)
        {
            given << (i ? " " : "") << is[i];
        }
        fail
        (
            "fullPressureGradient",
            "fullPressureGradient = " + given.str() + " is out of range"
          + admissible
        );
    }
    const word value = is[0].wordToken();
    const Switch sw(value, true);
    if (!sw.valid())
    {
        fail
        (
            "fullPressureGradient",
            "fullPressureGradient = " + value + " is out of range" + admissible
        );
    }
    fullPressureGradient_ = bool(sw);
}


void Foam::compliantSpheresCoefficients::readConductivity()
{
    // The closure family of kappa (closures/Conductivity.H); read with
    // conduction on only, and refused by name without it (it would do
    // nothing)
    const bool given = dict_.found("conductivity", keyType::LITERAL);
    if (given && !conduction_)
    {
        fail
        (
            "conductivity",
            "conductivity is given but conduction is off; admissible: "
            "conductivity only with conduction in effects, e.g. effects "
            "(all conduction)"
        );
    }
    const std::string name =
        given
      ? std::string(dict_.get<word>("conductivity", keyType::LITERAL))
      : std::string(::compliantSpheres::conductivities[0].name);
    try
    {
        conductivity_ = &::compliantSpheres::selectClosure
        (
            ::compliantSpheres::conductivities,
            ::compliantSpheres::conductivityKeyword, name
        );
    }
    catch (const ::compliantSpheres::InputError& error)
    {
        fail("conductivity", error.what());
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::compliantSpheresCoefficients::compliantSpheresCoefficients
(
    const dictionary& dict,
    const scalar phaseDiameter,
    const scalar phaseDensity
)
:
    // The keywords of compliantSpheresCoeffs; Prt is EddyDiffusivity's
    particleCoefficientReader
    (
        dict,
        {
            "sigma", "rhoP", "e", "mu", "beta0", "kn", "E", "phic", "effects",
            "radialDistribution", "effectiveRestitution", "correlationLength",
            "criticalVolumeFraction", "networkStressRatio", "networkOnset",
            "closures", "rcpGap", "phicGap", "nuMax", "tolerance",
            "maxIterations", "fullPressureGradient", "pressureFlux",
            "conductivity", "Prt"
        }
    ),
    conduction_(false),
    conductivity_(nullptr),
    fullPressureGradient_(false),
    secantPressureFlux_(true)
{
    checkKeywords();
    readEffects();
    readClosures();

    // The spheres (MODEL.md "Symbols and inputs"); the core checks the
    // ranges, kn or E included, when model() constructs it
    material_.sigma = phaseProperty("sigma", phaseDiameter, "diameter", false);
    material_.rhoP = phaseProperty("rhoP", phaseDensity, "density", true);
    material_.e = required("e", "the normal coefficient of restitution, 0 < e < 1");
    material_.mu = required("mu", "the coefficient of sliding friction, mu >= 0");
    material_.beta0 = optional("beta0", material_.beta0);
    material_.kn = optional("kn", material_.kn);
    material_.youngsModulus = optional("E", material_.youngsModulus);
    material_.phic = optional("phic", material_.phic);

    // The CFD limiters and their defaults (docs/model-notes.md "Limiters")
    limiters_ = ::compliantSpheres::Limiters::cfd();
    limiters_.rcpGap = optional("rcpGap", limiters_.rcpGap);
    limiters_.phicGap = optional("phicGap", limiters_.phicGap);
    limiters_.nuMax = optional("nuMax", limiters_.nuMax);

    // The T solve (docs/model-notes.md "The T solve")
    solveControls_.tolerance = optional("tolerance", solveControls_.tolerance);
    try
    {
        solveControls_.maxIterations = ::compliantSpheres::SolveControls::iterations
        (
            optional("maxIterations", solveControls_.maxIterations)
        );
    }
    catch (const ::compliantSpheres::InputError& error)
    {
        fail(error.parameter(), error.what());
    }

    readFullPressureGradient();
    secantPressureFlux_ = readSecantPressureFlux();
    readConductivity();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::autoPtr<::compliantSpheres::Model>
Foam::compliantSpheresCoefficients::model() const
{
    try
    {
        return autoPtr<::compliantSpheres::Model>
        (
            new ::compliantSpheres::Model
            (
                material_, effects_, closures_, limiters_, solveControls_
            )
        );
    }
    catch (const ::compliantSpheres::InputError& error)
    {
        // The core names its parameters with this model's keywords; the
        // effective restitution "epsilon" is derived from e, mu and beta0
        // (its message names them) and is reported on e.
        const word keyword =
            error.parameter() == "epsilon" ? word("e") : word(error.parameter());
        // A value the dictionary does not give (kn with compliance on) is
        // said to be missing, with the core's reason
        const bool given =
            dict_.found(keyword, keyType::LITERAL) || keyword == "sigma"
         || keyword == "rhoP";
        fail
        (
            keyword,
            (given ? "" : "missing keyword " + keyword + ": ") + error.what()
        );
    }
    return nullptr;
}


// ************************************************************************* //
