/*---------------------------------------------------------------------------*\
    RadialDistribution
        The closure family "radial distribution at contact": g0(phi) and its
        slope g0'(phi) for 0 <= phi < phic (MODEL.md "Closures",
        docs/model-notes.md "Closure tables").  One row of
        radialDistributions per closure; a new closure is a new row.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_RadialDistribution_H
#define compliantSpheres_RadialDistribution_H

#include "ClosureConstants.H"
#include "ClosureTable.H"
#include "../Constants.H"

#include <cmath>

namespace compliantSpheres
{

//- One radial distribution: name, g0(phi, phic, constants), dg0/dphi, its
//  source (a closure without a constant ignores them)
struct RadialDistributionClosure
{
    const char* name;
    double (*g0)(double phi, double phic, const ClosureConstants&);
    double (*g0Prime)(double phi, double phic, const ClosureConstants&);
    //- Both at once (what Model::evaluate calls: one call, shared terms);
    //  the same numbers as g0 and g0Prime to round-off
    void (*contact)
    (
        double phi, double phic, const ClosureConstants&,
        double& g0, double& g0Prime
    );
    const char* source;
};

//- contact() of a row whose g0 and g0Prime share nothing worth sharing
template
<
    double (*g0)(double, double, const ClosureConstants&),
    double (*g0Prime)(double, double, const ClosureConstants&)
>
inline void separateContact
(
    double phi,
    double phic,
    const ClosureConstants& constants,
    double& value,
    double& slope
)
{
    value = g0(phi, phic, constants);
    slope = g0Prime(phi, phic, constants);
}

//- The keyword that selects it (coefficient reader, core errors)
const char* const radialDistributionKeyword = "radialDistribution";

namespace radialDistribution
{

//- Paper eq. 7 with 0.64 replaced by phic (section 4): g0 = 0.85/(phic - phi)
const double seedContactValue = 0.85;

inline double seed(double phi, double phic, const ClosureConstants& = {})
{
    return seedContactValue/(phic - phi);
}

inline double seedPrime(double phi, double phic, const ClosureConstants& = {})
{
    const double gap = phic - phi;
    return seedContactValue/(gap*gap);
}

inline void seedContact
(
    double phi,
    double phic,
    const ClosureConstants&,
    double& g0,
    double& g0Prime
)
{
    const double gap = phic - phi;
    g0 = seedContactValue/gap;
    g0Prime = g0/gap;
}


//- Torquato (1995): Carnahan-Starling g_CS = (2 - phi)/(2 (1 - phi)^3) below
//  0.49, g_CS(0.49) (phic - 0.49)/(phic - phi) above.  g_CS(0.49) is the
//  dilute branch's own expression, 5.6916269... exactly, so that g0 is
//  continuous at 0.49 (MODEL.md, corrected 2026-12-16)
const double torquatoFreezingValue =
    (2.0 - 0.49)/(2.0*(1.0 - 0.49)*(1.0 - 0.49)*(1.0 - 0.49));

inline double carnahanStarling(double phi)
{
    const double gap = 1 - phi;
    return (2 - phi)/(2*gap*gap*gap);
}

inline double carnahanStarlingPrime(double phi)
{
    const double gap = 1 - phi;
    return (5 - 2*phi)/(2*gap*gap*gap*gap);
}

inline double torquato(double phi, double phic, const ClosureConstants& = {})
{
    if (phi < constants::correlationOnset) return carnahanStarling(phi);
    return torquatoFreezingValue*(phic - constants::correlationOnset)/(phic - phi);
}

inline double torquatoPrime
(
    double phi,
    double phic,
    const ClosureConstants& = {}
)
{
    if (phi < constants::correlationOnset) return carnahanStarlingPrime(phi);
    const double gap = phic - phi;
    return torquatoFreezingValue*(phic - constants::correlationOnset)/(gap*gap);
}


//- Chialvo & Sundaresan (2013) eq. 31, their g0: g_CS plus a dense term that
//  diverges as (phic - phi)^(-3/2),
//      g0 = (2 - phi)/(2 (1 - phi)^3) + c phi^2/(phic - phi)^(3/2),
//  c = constants.radialDense (0.58 in the paper; docs/model-notes.md
//  "Closure tables" on the source)
const double chialvoSundaresanDenseCoefficient = ClosureConstants().radialDense;

inline double chialvoSundaresan2013
(
    double phi,
    double phic,
    const ClosureConstants& constants = {}
)
{
    const double gap = phic - phi;
    return
        carnahanStarling(phi)
      + constants.radialDense*phi*phi/(gap*std::sqrt(gap));
}

//- d/dphi [c phi^2 gap^(-3/2)] = c phi gap^(-5/2) (2 gap + (3/2) phi)
inline double chialvoSundaresan2013Prime
(
    double phi,
    double phic,
    const ClosureConstants& constants = {}
)
{
    const double gap = phic - phi;
    return
        carnahanStarlingPrime(phi)
      + constants.radialDense*phi*(2*gap + 1.5*phi)
       /(gap*gap*std::sqrt(gap));
}

//- Both, with one square root and one division, independent of each other
//  (so that they overlap): with a = phic - phi, b = 1 - phi, r = a^(1/2)
//  and q = 1/(a b^4): a^(-1) = q b^4, a^(-3/2) = a^(-2) r, b^(-4) = q a
inline void chialvoSundaresan2013Contact
(
    double phi,
    double phic,
    const ClosureConstants& constants,
    double& g0,
    double& g0Prime
)
{
    const double gap = phic - phi;
    const double root = std::sqrt(gap);
    const double solid = 1 - phi;
    const double solid2 = solid*solid;
    const double solid4 = solid2*solid2;
    const double q = 1/(gap*solid4);
    const double inverseGap = q*solid4;
    const double inverseSolid4 = q*gap;
    const double dense = constants.radialDense*phi*inverseGap*inverseGap*root;   // c phi a^(-3/2)
    g0 = (1 - 0.5*phi)*inverseSolid4*solid + dense*phi;
    g0Prime = (2.5 - phi)*inverseSolid4 + dense*(2 + 1.5*phi*inverseGap);
}


//- The dense limit of Chialvo & Sundaresan (2013) eq. 31: its divergent term
//  with phi^2 held at phic^2, the term's value where it diverges (the
//  Carnahan-Starling part stays finite there),
//      g0 = c phic^2/(phic - phi)^(3/2),
//  c = constants.radialDense, the same constant as the full row's.  A form
//  for dense flows only (like the seed, eq. 7, the dense limit of the
//  Torquato row): g0(0) = c phic^(1/2), not 1.  Why it exists: it fits the
//  DEM as well as the full row (docs/dem.md "Calibration") at the seed's
//  cost, where the full row costs 12-21 % more per simple-shear state
inline double chialvoSundaresan2013Dense
(
    double phi,
    double phic,
    const ClosureConstants& constants = {}
)
{
    const double gap = phic - phi;
    return constants.radialDense*phic*phic/(gap*std::sqrt(gap));
}

//- d/dphi [c phic^2 gap^(-3/2)] = (3/2) c phic^2 gap^(-5/2)
inline double chialvoSundaresan2013DensePrime
(
    double phi,
    double phic,
    const ClosureConstants& constants = {}
)
{
    const double gap = phic - phi;
    return 1.5*constants.radialDense*phic*phic/(gap*gap*std::sqrt(gap));
}

//- Both, from a^(1/2) and 1/a, a = phic - phi, independent of each other so
//  that they overlap: g0 = (c phic^2/a)(r/a).  Why not one division, 1/(a r):
//  it waits for the root, and that latency costs 4 % of a simple-shear state
//  (benchmarks/core_throughput.sh, docs/dem.md "Calibration", **Cost**)
inline void chialvoSundaresan2013DenseContact
(
    double phi,
    double phic,
    const ClosureConstants& constants,
    double& g0,
    double& g0Prime
)
{
    const double scale = constants.radialDense*phic*phic;
    const double gap = phic - phi;
    const double root = std::sqrt(gap);
    const double inverse = 1/gap;
    g0 = (scale*inverse)*(inverse*root);                          // c phic^2 a^(-3/2)
    g0Prime = 1.5*g0*inverse;                                     // (3/2) g0/a
}


//- The constants with the dense coefficient c (Chialvo & Sundaresan 2013
//  eq. 31; eps: MODEL.md "Effective restitution") replaced by c (1 - eps)^beta,
//  beta = radialInelasticityExponent: one material's own, computed once by
//  Model.  At a given T, DEM spheres collide the more often, against the
//  molecular chaos of kinetic theory, the more dissipative they are
//  (docs/model-notes.md "Inelastic contact value").  pow(x, 0) is 1 exactly, so with the
//  literature's beta = 0 every row is unchanged to the last bit
inline ClosureConstants inelasticDenseConstants
(
    double epsilon,
    const ClosureConstants& constants
)
{
    ClosureConstants scaled = constants;
    scaled.radialDense *= std::pow(1 - epsilon, constants.radialInelasticityExponent);
    return scaled;
}

} // End namespace radialDistribution


//- The family; the first row is the default
const RadialDistributionClosure radialDistributions[] =
{
    {
        "seed", radialDistribution::seed, radialDistribution::seedPrime,
        radialDistribution::seedContact,
        "Jenkins & Berzi eq. 7 with 0.64 -> phic (section 4)"
    },
    {
        "Torquato", radialDistribution::torquato, radialDistribution::torquatoPrime,
        separateContact
        <
            radialDistribution::torquato, radialDistribution::torquatoPrime
        >,
        "Torquato 1995, Phys. Rev. E 51, 3170 (paper ref. 8)"
    },
    {
        "ChialvoSundaresan2013",
        radialDistribution::chialvoSundaresan2013,
        radialDistribution::chialvoSundaresan2013Prime,
        radialDistribution::chialvoSundaresan2013Contact,
        "Chialvo & Sundaresan 2013, Phys. Fluids 25, 070603, eq. 31"
    },
    {
        "ChialvoSundaresan2013Dense",
        radialDistribution::chialvoSundaresan2013Dense,
        radialDistribution::chialvoSundaresan2013DensePrime,
        radialDistribution::chialvoSundaresan2013DenseContact,
        "Chialvo & Sundaresan 2013, eq. 31, its dense limit c phic^2/(phic - phi)^(3/2)"
    },
};

} // End namespace compliantSpheres

#endif
