/*---------------------------------------------------------------------------*\
    ContactDuration
        The duration of a compliant contact (MODEL.md "Closures", paper eq. 38):
          tauc = (sigma/5)(rhoP/E)^(1/2),  E = 4 kn/(pi sigma),
        i.e. tauc u' = (sqrt(pi)/10) kappa*^(-1/2).  [choice] of MODEL.md:
        kept as printed (the paper's calibration) although the binary contact
        time of a linear spring is about 9 times longer.  Rigid spheres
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

//- tauc = (sigma/5)(rhoP/E)^(1/2), eq. 38
inline double contactDuration(double sigma, double rhoP, double youngsModulus)
{
    return sigma/5*std::sqrt(rhoP/youngsModulus);
}

} // End namespace compliantSpheres

#endif
