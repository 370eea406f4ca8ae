/*---------------------------------------------------------------------------*\
    RadialDistribution
        The radial distribution at contact g0(phi) and its slope g0'(phi)
        for phi < phic (MODEL.md "Closures", docs/model-notes.md "Stresses"):
          seed      g0 = 0.85/(phic - phi)       (paper eq. 7, 0.64 -> phic as
                                                  section 4 says)
          Torquato  g0 = (2 - phi)/(2 (1 - phi)^3) for phi < 0.49,
                    g0 = g_CS(0.49) (phic - 0.49)/(phic - phi) above, with
                    g_CS(0.49) = 1.51/(2 0.51^3) = 5.6916269... exactly, so
                    g0 is continuous at 0.49 (MODEL.md, corrected 2026-12-16)
                    (Torquato 1995, paper ref. 8)
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_RadialDistribution_H
#define compliantSpheres_RadialDistribution_H

#include "Constants.H"
#include "InputError.H"

#include <string>

namespace compliantSpheres
{

enum class RadialDistribution { seed, Torquato };

//- Coefficient of the seed form, paper eq. 7
const double seedContactValue = 0.85;

//- g0 of Torquato's dilute branch at phi = 0.49 (Torquato 1995), the same
//  expression as the branch itself (and as the Python reference, term by term)
const double torquatoFreezingValue =
    (2.0 - 0.49)/(2.0*(1.0 - 0.49)*(1.0 - 0.49)*(1.0 - 0.49));

inline const char* radialDistributionName(RadialDistribution closure)
{
    return closure == RadialDistribution::Torquato ? "Torquato" : "seed";
}

//- "seed" or "Torquato"; anything else throws InputError("radialDistribution")
inline RadialDistribution parseRadialDistribution(const std::string& name)
{
    if (name == "seed") return RadialDistribution::seed;
    if (name == "Torquato") return RadialDistribution::Torquato;
    throw InputError("radialDistribution", name, "seed or Torquato");
}

inline bool isRadialDistribution(RadialDistribution closure)
{
    return
        closure == RadialDistribution::seed
     || closure == RadialDistribution::Torquato;
}

//- g0(phi) for 0 <= phi < phic (MODEL.md "Closures")
inline double g0(RadialDistribution closure, double phi, double phic)
{
    if (closure == RadialDistribution::seed)
    {
        return seedContactValue/(phic - phi);                 // eq. 7, 0.64 -> phic
    }
    if (phi < constants::correlationOnset)
    {
        const double gap = 1 - phi;
        return (2 - phi)/(2*gap*gap*gap);                     // Torquato, dilute
    }
    return
        torquatoFreezingValue*(phic - constants::correlationOnset)
       /(phic - phi);                                         // Torquato, dense
}

//- dg0/dphi of g0 (docs/model-notes.md "Stresses")
inline double g0Prime(RadialDistribution closure, double phi, double phic)
{
    if (closure == RadialDistribution::seed)
    {
        const double gap = phic - phi;
        return seedContactValue/(gap*gap);
    }
    if (phi < constants::correlationOnset)
    {
        const double gap = 1 - phi;
        return (5 - 2*phi)/(2*gap*gap*gap*gap);
    }
    const double gap = phic - phi;
    return
        torquatoFreezingValue*(phic - constants::correlationOnset)/(gap*gap);
}

} // End namespace compliantSpheres

#endif
