/*---------------------------------------------------------------------------*\
    Presets
        Named sets of one closure per family and the closures' constants
        (keyword "closures"): default (MODEL.md's closures and the
        literature's constants) and calibrated (closures and constants
        fitted to monodisperse LAMMPS DEM by `compliant-spheres calibrate`,
        docs/dem.md "Calibration").  The first row is the default; the Python
        twin is compliant_spheres.model.presets.PRESETS (same names, same
        numbers: the cross tests compare them).
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Presets_H
#define compliantSpheres_Presets_H

#include "ClosureConstants.H"
#include "ClosureTable.H"

namespace compliantSpheres
{

//- One preset: name, the closure names of each family, the constants
struct Preset
{
    const char* name;
    const char* radial;
    const char* restitution;
    const char* correlation;
    const char* critical;
    const char* network;
    ClosureConstants constants;
    const char* source;
};

//- The keyword that selects it (coefficient reader, core errors)
const char* const presetKeyword = "closures";

namespace presetConstants
{

//- The output of `compliant-spheres calibrate` (docs/dem.md "Calibration")
inline ClosureConstants calibrated()
{
    ClosureConstants constants;
    constants.radialDense = 0.9046542301085718;
    constants.correlationCoefficient = 1.719752708955305;
    constants.correlationExponent = 1.8880054553379764;
    constants.correlationOnset = 0.37844801210069046;
    constants.phicRough = 0.564412723931948;
    constants.phicFriction = 0.34331081867222557;
    constants.networkRatioSmooth = 0.2416459979491979;
    constants.networkRatioRough = 0.43553303480020633;
    constants.contactDurationDivisor = 4.1134903772677305;
    return constants;
}

} // End namespace presetConstants


//- The family; the first row is the default
const Preset presets[] =
{
    {
        "default", "seed", "JenkinsZhang2002", "BerziVescovi2015",
        "ChialvoSunSundaresan2012", "kinetic", ClosureConstants(), "MODEL.md"
    },
    {
        "calibrated", "ChialvoSundaresan2013Dense", "JenkinsZhang2002",
        "jammingSaturated", "exponential", "exponential", presetConstants::calibrated(),
        "fitted to monodisperse LAMMPS DEM (docs/dem.md 'Calibration', issue 17)"
    },
};

} // End namespace compliantSpheres

#endif
