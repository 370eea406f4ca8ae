/*---------------------------------------------------------------------------*\
    CorrelationLength (closure family)
        The closure family "correlation length": the bracket B(phi_B) of
        L/sigma = max(1, F sigma u'/T^(1/2)), F = A^(1/2) B^(3/2) (in simple
        shear L/sigma = B), at phi_B = min(phi, 0.64 - rcpGap).  One row of
        correlationLengths per closure; slope = k (1 - eps)^n, the onset
        phi_0 and the limit B_inf come from ClosureConstants
        (docs/model-notes.md "Closure tables"):

        BerziVescovi2015 (default; MODEL.md, paper eqs. 35-36, k = 26/15,
        n = 1, phi_0 = 0.49):
          B = 1 + k (1 - eps)^n (phi - phi_0)/(0.64 - phi) above phi_0, 1 below
        saturating:
          B = min(B_BerziVescovi2015, B_inf): the clusters stop growing at
          L = B_inf sigma, so that s/p = c_eta (A B)^(-1/2) stays finite at
          random close packing (the DEM's s/p does, docs/dem.md)
        jammingSaturated:
          B = B_BerziVescovi2015(min(phi, phic)): the clusters stop growing
          where the contact network spans the flow (phic), so that s/p is
          finite at rcp and its jammed value depends on mu through phic(mu)
        softenedJammingSaturated:
          B = B_BerziVescovi2015(min(phi, phic) (1 - a tauc u')), tauc of
          MODEL.md eq. 38:
          jammingSaturated at the effective volume fraction of compliant
          spheres, phi (1 - delta/sigma)^3 ~ phi (1 - 3 delta/sigma) with the
          overlap delta = sigma u' tauc of neighbours one diameter apart in
          shear during a contact (a = correlationSoftening = 3), so that
          softer spheres (smaller kappa*) form smaller clusters, as the DEM's
          T* and s/p show below phic (docs/model-notes.md)
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_closures_CorrelationLength_H
#define compliantSpheres_closures_CorrelationLength_H

#include "ClosureConstants.H"
#include "ClosureTable.H"
#include "../Constants.H"

#include <cmath>

namespace compliantSpheres
{

//- One correlation length: name, B(phi_B, phic, slope, softening, constants),
//  its source; softening = a tauc u' (a = correlationSoftening)
struct CorrelationLengthClosure
{
    const char* name;
    double (*bracket)
    (
        double phiB, double phic, double slope, double softening,
        const ClosureConstants&
    );
    const char* source;
};

//- The keyword that selects it (coefficient reader, core errors)
const char* const correlationLengthKeyword = "correlationLength";

namespace correlationLength
{

//- max(x, 0) without a branch, and exactly (x + |x| is 2x or 0, no
//  rounding).  Why: over a batch of states (cells) phi - phi_0 changes sign
//  unpredictably, so a branch on it is mispredicted often and costs more
//  than the division it would skip: on random states 10 % of a simple-shear
//  state with the default onset 0.49, 20 % with the calibrated 0.39, whose
//  branch is nearer an even split (benchmarks/core_throughput.sh;
//  docs/dem.md "Calibration", **Cost**)
inline double positivePart(double x)
{
    return 0.5*(x + std::fabs(x));
}

//- B = 1 + slope (phi_B - phi_0)^+/(0.64 - phi_B): 1 at or below the onset
inline double berziVescovi2015
(
    double phiB,
    double,
    double slope,
    double,
    const ClosureConstants& constants
)
{
    return
        1
      + slope*positivePart(phiB - constants.correlationOnset)
       /(constants::randomClosePacking - phiB);
}

inline double saturating
(
    double phiB,
    double phic,
    double slope,
    double,
    const ClosureConstants& constants
)
{
    const double bracket = berziVescovi2015(phiB, phic, slope, 0, constants);
    return bracket < constants.correlationLimit ? bracket : constants.correlationLimit;
}

inline double jammingSaturated
(
    double phiB,
    double phic,
    double slope,
    double,
    const ClosureConstants& constants
)
{
    return berziVescovi2015(phiB < phic ? phiB : phic, phic, slope, 0, constants);
}

//- softening = a tauc u' (Model premultiplies a tauc).  No clamp at 0 is
//  needed: where a tauc u' > 1 the product is negative, below phi_0, and B is
//  1 as it is at phi = 0
inline double softenedJammingSaturated
(
    double phiB,
    double phic,
    double slope,
    double softening,
    const ClosureConstants& constants
)
{
    return berziVescovi2015
    (
        (phiB < phic ? phiB : phic)*(1 - softening), phic, slope, 0, constants
    );
}

} // End namespace correlationLength


//- The family; the first row is the default
const CorrelationLengthClosure correlationLengths[] =
{
    {
        "BerziVescovi2015", correlationLength::berziVescovi2015,
        "Berzi & Vescovi 2015, Phys. Fluids 27, 013302; MODEL.md (paper eqs. 35-36)"
    },
    {
        "saturating", correlationLength::saturating,
        "Berzi & Vescovi 2015 capped at B_inf (docs/model-notes.md; fitted to DEM, issue 17)"
    },
    {
        "jammingSaturated", correlationLength::jammingSaturated,
        "Berzi & Vescovi 2015 held at phic above it (docs/model-notes.md; issue 17)"
    },
    {
        "softenedJammingSaturated", correlationLength::softenedJammingSaturated,
        "jammingSaturated at the effective phi(1 - 3 u' tauc) of compliant spheres"
        " (docs/model-notes.md)"
    },
};

} // End namespace compliantSpheres

#endif
