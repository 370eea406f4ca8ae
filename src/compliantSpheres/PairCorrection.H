/*---------------------------------------------------------------------------*\
    PairCorrection
        J, the Garzo-Dufty correction of the shear stress in Berzi's dense-limit
        normalisation (MODEL.md "Closures", paper eq. 32):
          J = (1+e)/2 + pi (1+e)^2 (3e - 1)/[96 - 24 (1-e)^2 - 20 (1-e^2)]
        J(0.7) = 0.969406.  [choice] of MODEL.md: the paper's eq. 32 prints
        twice this (its eq. 10 and eq. 42 use two normalisations of one J).
        With the pairDistribution effect off, J = (1+e)/2.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_PairCorrection_H
#define compliantSpheres_PairCorrection_H

#include "Constants.H"

namespace compliantSpheres
{

inline double pairCorrection(double e, bool pairDistribution)
{
    const double base = (1 + e)/2;                            // J with the effect off
    if (!pairDistribution) return base;
    return
        base
      + constants::pi*(1 + e)*(1 + e)*(3*e - 1)
       /(96 - 24*(1 - e)*(1 - e) - 20*(1 - e*e));             // eq. 32, halved
}

} // End namespace compliantSpheres

#endif
