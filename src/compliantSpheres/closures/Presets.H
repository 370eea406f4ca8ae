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
    const char* onset;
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
    constants.radialDense = 0.8694852213647606;
    constants.correlationCoefficient = 2.0687686000473393;
    constants.correlationExponent = 1.790223915380898;
    constants.correlationOnset = 0.40131859505385736;
    constants.phicRough = 0.5656630131069;
    constants.phicFriction = 0.33448740433650215;
    constants.networkRatioSmooth = 0.23480762022187596;
    constants.networkRatioRough = 0.43748000549394056;
    constants.contactDurationDivisor = 4.246038001470654;
    return constants;
}

} // End namespace presetConstants


//- The family; the first row is the default
const Preset presets[] =
{
    {
        "default", "seed", "JenkinsZhang2002", "BerziVescovi2015",
        "ChialvoSunSundaresan2012", "kinetic", "sharp", ClosureConstants(), "MODEL.md"
    },
    {
        "calibrated", "ChialvoSundaresan2013Dense", "JenkinsZhang2002",
        "softenedJammingSaturated", "exponential", "exponential", "sharp",
        presetConstants::calibrated(),
        "fitted to monodisperse LAMMPS DEM (docs/dem.md 'Calibration', issue 17)"
    },
};

} // End namespace compliantSpheres

#endif
