/*---------------------------------------------------------------------------*\
    ContactDuration
        The duration of a compliant contact (MODEL.md "Closures", paper eq. 38):
          tauc = (sigma/d)(rhoP/E)^(1/2),  E = 4 kn/(pi sigma), d = 5,
        i.e. tauc u' = (sqrt(pi)/10) kappa*^(-1/2).  [choice] of MODEL.md:
        kept as printed (the paper's calibration) although the binary contact
        time of a linear spring is about 9 times longer.  d is a closure
        constant (contactDurationDivisor; the calibrated preset fits it to
        DEM, docs/dem.md "Calibration").  Rigid spheres
        (compliance off) have tauc = 0.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_ContactDuration_H
#define compliantSpheres_ContactDuration_H

#include "Constants.H"

#include <cmath>

namespace compliantSpheres
{

//- E = 4 kn/(pi sigma) (MODEL.md symbols table)
inline double youngsModulusFromStiffness(double kn, double sigma)
{
    return 4*kn/(constants::pi*sigma);
}

//- tauc = (sigma/d)(rhoP/E)^(1/2), eq. 38 (d = 5)
inline double contactDuration
(
    double sigma,
    double rhoP,
    double youngsModulus,
    double divisor = 5
)
{
    return sigma/divisor*std::sqrt(rhoP/youngsModulus);
}

} // End namespace compliantSpheres

#endif
