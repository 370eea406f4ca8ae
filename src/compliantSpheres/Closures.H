/*---------------------------------------------------------------------------*\
    Closures
        The selectable closures of MODEL.md "Closures": the radial
        distribution at contact (seed | Torquato) and the effective
        restitution (JenkinsZhang2002 | ChialvoSundaresan2013).
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Closures_H
#define compliantSpheres_Closures_H

#include "EffectiveRestitution.H"
#include "InputError.H"
#include "RadialDistribution.H"

namespace compliantSpheres
{

struct Closures
{
    RadialDistribution radial = RadialDistribution::seed;
    EffectiveRestitutionModel restitution =
        EffectiveRestitutionModel::JenkinsZhang2002;

    //- Reject enum values that name no closure (e.g. from a bad cast)
    void check() const
    {
        if (!isRadialDistribution(radial))
        {
            throw InputError
            (
                "radialDistribution", static_cast<double>(radial),
                "seed or Torquato"
            );
        }
        if (!isEffectiveRestitutionModel(restitution))
        {
            throw InputError
            (
                "effectiveRestitution", static_cast<double>(restitution),
                "JenkinsZhang2002 or ChialvoSundaresan2013"
            );
        }
    }
};

} // End namespace compliantSpheres

#endif
