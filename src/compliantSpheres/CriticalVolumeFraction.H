/*---------------------------------------------------------------------------*\
    CriticalVolumeFraction
        The closure family "critical volume fraction" phic(mu), one row of
        criticalVolumeFractions per closure (the first is the default):

        ChialvoSunSundaresan2012 (default): phic(mu) of Chialvo, Sun &
        Sundaresan (2012, e = 0.7; paper ref. 20, MODEL.md "Closures"):
        linear in mu between the points
        (0, 0.634), (0.1, 0.613), (0.3, 0.596), (0.5, 0.587), (1.0, 0.581),
        constant beyond mu = 1.  The interpolation is written as numpy.interp
        evaluates it (slope*(mu - mu_j) + phic_j with mu_j <= mu < mu_j+1), so
        that the C++ core and the Python reference agree to the last bit.

        exponential: phic = phi_inf + (phic(0) - phi_inf) exp(-mu/mu_phi),
        phic(0) = 0.634 (frictionless), phi_inf = constants.phicRough,
        mu_phi = constants.phicFriction (fitted to DEM, docs/dem.md).
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_CriticalVolumeFraction_H
#define compliantSpheres_CriticalVolumeFraction_H

#include "closures/ClosureConstants.H"
#include "closures/ClosureTable.H"

#include <cmath>

namespace compliantSpheres
{

//- phic of frictionless spheres, phic(0)
const double frictionlessCriticalVolumeFraction = 0.634;

//- phic(mu), MODEL.md "Closures"
inline double criticalVolumeFraction(double mu)
{
    static const int nPoints = 5;
    static const double friction[nPoints] = {0.0, 0.1, 0.3, 0.5, 1.0};
    static const double phic[nPoints] = {0.634, 0.613, 0.596, 0.587, 0.581};

    if (!(mu > friction[0])) return phic[0];
    if (mu >= friction[nPoints - 1]) return phic[nPoints - 1];
    int j = 0;
    while (!(mu < friction[j + 1])) ++j;
    const double slope =
        (phic[j + 1] - phic[j])/(friction[j + 1] - friction[j]);
    return slope*(mu - friction[j]) + phic[j];
}


//- rough + (smooth - rough) exp(-mu/scale): smooth at mu = 0, rough for very
//  rough spheres (phic's exponential row; the network stress ratio's too)
inline double exponentialInFriction
(
    double mu,
    double smooth,
    double rough,
    double scale
)
{
    return rough + (smooth - rough)*std::exp(-mu/scale);
}


//- One critical volume fraction: name, phic(mu, constants), its source
struct CriticalVolumeFractionClosure
{
    const char* name;
    double (*phic)(double mu, const ClosureConstants&);
    const char* source;
};

//- The keyword that selects it (coefficient reader, core errors)
const char* const criticalVolumeFractionKeyword = "criticalVolumeFraction";

namespace criticalVolumeFractionClosures
{

inline double chialvoSunSundaresan2012(double mu, const ClosureConstants&)
{
    return criticalVolumeFraction(mu);
}

inline double exponential(double mu, const ClosureConstants& constants)
{
    return exponentialInFriction
    (
        mu, frictionlessCriticalVolumeFraction, constants.phicRough,
        constants.phicFriction
    );
}

} // End namespace criticalVolumeFractionClosures


//- The family; the first row is the default
const CriticalVolumeFractionClosure criticalVolumeFractions[] =
{
    {
        "ChialvoSunSundaresan2012",
        criticalVolumeFractionClosures::chialvoSunSundaresan2012,
        "Chialvo, Sun & Sundaresan 2012, Phys. Rev. E 85, 021305 (paper ref. 20)"
    },
    {
        "exponential", criticalVolumeFractionClosures::exponential,
        "exponential interpolation in mu between phic(0) and phi_inf (fitted to DEM, issue 17)"
    },
};

} // End namespace compliantSpheres

#endif
