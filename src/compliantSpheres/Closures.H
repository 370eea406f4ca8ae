/*---------------------------------------------------------------------------*\
    Closures
        The selected closure of each family of MODEL.md "Closures" (the
        tables in closures/): the radial distribution at contact and the
        effective restitution.  Default-constructed, each is its table's
        first row; select() looks them up by name (empty: the default), and
        an unknown name throws InputError listing the table's names.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Closures_H
#define compliantSpheres_Closures_H

#include "closures/EffectiveRestitution.H"
#include "closures/RadialDistribution.H"
#include "InputError.H"

#include <string>

namespace compliantSpheres
{

struct Closures
{
    const RadialDistributionClosure* radial = &radialDistributions[0];
    const EffectiveRestitutionClosure* restitution = &effectiveRestitutions[0];

    //- By name; an empty name keeps the family's default
    static Closures select
    (
        const std::string& radialName,
        const std::string& restitutionName
    )
    {
        Closures closures;
        if (!radialName.empty())
        {
            closures.radial = &selectClosure
            (
                radialDistributions, radialDistributionKeyword, radialName
            );
        }
        if (!restitutionName.empty())
        {
            closures.restitution = &selectClosure
            (
                effectiveRestitutions, effectiveRestitutionKeyword,
                restitutionName
            );
        }
        return closures;
    }

    //- Reject a closure that is not set
    void check() const
    {
        if (!radial || !radial->g0 || !radial->g0Prime)
        {
            throw InputError
            (
                radialDistributionKeyword, "(none)",
                closureNames(radialDistributions)
            );
        }
        if (!restitution || !restitution->epsilon)
        {
            throw InputError
            (
                effectiveRestitutionKeyword, "(none)",
                closureNames(effectiveRestitutions)
            );
        }
    }
};

} // End namespace compliantSpheres

#endif
