/*---------------------------------------------------------------------------*\
    NetworkOnset
        The closure family "contact-network onset": the network's compaction
        c(phi), with p_el = (pi/8) E c and pPrime's elastic part (pi/8) E
        dc/dphi (MODEL.md eq. 44, the contactNetwork effect; the elastic
        stresses do no work, so T does not depend on it), one row of
        networkOnsets per closure (the first is the default):

        sharp (default, MODEL.md eq. 44): c = phi - phic in the jammed
        regime, 0 below phic.  Its row has no function: the Model uses
        phi - phic where jammed and skips the network below phic.

        smoothstep: the network sets in over phic -+ w, w =
        constants.networkOnsetWidth; with t = (phi - phic + w)/(2w),
          dc/dphi = t^2 (3 - 2t)   (the smoothstep),
          c = w t^3 (2 - t)        for |phi - phic| < w,
        0 below phic - w and phi - phic above phic + w, written
          c = w t^3 (2 - t) + max(phi - phic - w, 0), t clipped to [0, 1]
        (c and dc/dphi are continuous; c -> the sharp c as w -> 0).  In
        sheared frictional DEM
        part of the load rides on enduring contacts below the steady
        shear's phic (Chialvo, Sun & Sundaresan 2012; docs/dem.md
        "Calibration"; the calibrated preset keeps sharp: the row's cost
        per state and its overshoot at large kappa*).  The Python twin is
        compliant_spheres.model.network_onset.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_NetworkOnset_H
#define compliantSpheres_NetworkOnset_H

#include "ClosureConstants.H"
#include "ClosureTable.H"

#include <algorithm>

namespace compliantSpheres
{

//- One onset: name, c(delta = phi - phic, w, 1/(2w)) with dc/dphi in
//  slope, called where phi > phic - w (nullptr: the sharp onset), whether
//  c > 0 below phic, its source
struct NetworkOnsetClosure
{
    const char* name;
    double (*compaction)
    (
        double delta, double width, double halfInverseWidth, double& slope
    );
    bool reachesBelowPhic;
    const char* source;
};

//- The keyword that selects it (coefficient reader, core errors)
const char* const networkOnsetKeyword = "networkOnset";

namespace networkOnsetClosures
{

//- Branch-free (min, max): a branch on phi is mispredicted for fields
//  without order (benchmarks/core_throughput.sh)
inline double smoothstep
(
    double delta,
    double width,
    double halfInverseWidth,
    double& slope
)
{
    const double t = std::min(std::max(0.5 + delta*halfInverseWidth, 0.0), 1.0);
    const double t2 = t*t;
    slope = t2*(3 - 2*t);
    return width*t2*t*(2 - t) + std::max(delta - width, 0.0);
}

} // End namespace networkOnsetClosures


//- The family; the first row is the default
const NetworkOnsetClosure networkOnsets[] =
{
    {
        "sharp", nullptr, false,
        "MODEL.md (paper eq. 44): p_el = (pi/8) E (phi - phic) above phic"
    },
    {
        "smoothstep", networkOnsetClosures::smoothstep, true,
        "the network sets in over phic +- w, dp_el/dphi = (pi/8) E smoothstep (tried on DEM, issue 17)"
    },
};

} // End namespace compliantSpheres

#endif
