/*---------------------------------------------------------------------------*\
    Closures
        The selected closure of each family (the tables in closures/ and
        CriticalVolumeFraction.H): the radial distribution at contact, the
        effective restitution, the correlation length, the critical
        volume fraction, the contact-network stress ratio and onset, and the
        constants of the parametrised ones.
        Default-constructed, each is its table's first row (MODEL.md's
        closures, the literature's constants); select() starts from a
        preset (closures/Presets.H; empty: the first) and overrides each
        family that is named; an unknown name throws InputError listing the
        table's names.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Closures_H
#define compliantSpheres_Closures_H

#include "closures/ClosureConstants.H"
#include "closures/CorrelationLength.H"
#include "closures/EffectiveRestitution.H"
#include "closures/NetworkOnset.H"
#include "closures/NetworkStressRatio.H"
#include "closures/Presets.H"
#include "closures/RadialDistribution.H"
#include "CriticalVolumeFraction.H"
#include "InputError.H"

#include <string>

namespace compliantSpheres
{

struct Closures
{
    const RadialDistributionClosure* radial = &radialDistributions[0];
    const EffectiveRestitutionClosure* restitution = &effectiveRestitutions[0];
    const CorrelationLengthClosure* correlation = &correlationLengths[0];
    const CriticalVolumeFractionClosure* critical = &criticalVolumeFractions[0];
    const NetworkStressRatioClosure* network = &networkStressRatios[0];
    const NetworkOnsetClosure* onset = &networkOnsets[0];
    ClosureConstants constants;

    //- By name: the preset's closures and constants (empty: the first
    //  preset), then each family that is named (empty: the preset's)
    static Closures select
    (
        const std::string& radialName,
        const std::string& restitutionName,
        const std::string& correlationName = "",
        const std::string& criticalName = "",
        const std::string& presetName = "",
        const std::string& networkName = "",
        const std::string& onsetName = ""
    )
    {
        const Preset& preset =
            presetName.empty()
          ? presets[0]
          : selectClosure(presets, presetKeyword, presetName);
        Closures closures;
        closures.radial = &selectClosure
        (
            radialDistributions, radialDistributionKeyword,
            radialName.empty() ? preset.radial : radialName
        );
        closures.restitution = &selectClosure
        (
            effectiveRestitutions, effectiveRestitutionKeyword,
            restitutionName.empty() ? preset.restitution : restitutionName
        );
        closures.correlation = &selectClosure
        (
            correlationLengths, correlationLengthKeyword,
            correlationName.empty() ? preset.correlation : correlationName
        );
        closures.critical = &selectClosure
        (
            criticalVolumeFractions, criticalVolumeFractionKeyword,
            criticalName.empty() ? preset.critical : criticalName
        );
        closures.network = &selectClosure
        (
            networkStressRatios, networkStressRatioKeyword,
            networkName.empty() ? preset.network : networkName
        );
        closures.onset = &selectClosure
        (
            networkOnsets, networkOnsetKeyword,
            onsetName.empty() ? preset.onset : onsetName
        );
        closures.constants = preset.constants;
        return closures;
    }

    //- Reject a closure that is not set, or constants out of range
    void check() const
    {
        require
        (
            radial && radial->g0 && radial->g0Prime && radial->contact,
            radialDistributionKeyword, radialDistributions
        );
        require
        (
            restitution && restitution->epsilon,
            effectiveRestitutionKeyword, effectiveRestitutions
        );
        require
        (
            correlation && correlation->bracket,
            correlationLengthKeyword, correlationLengths
        );
        require
        (
            critical && critical->phic,
            criticalVolumeFractionKeyword, criticalVolumeFractions
        );
        require(network != nullptr, networkStressRatioKeyword, networkStressRatios);
        require(onset != nullptr, networkOnsetKeyword, networkOnsets);
        constants.check();
    }

private:

    //- Throw the family's InputError (its keyword, its table's names) unless set
    template<class Table>
    static void require(bool set, const char* keyword, const Table& table)
    {
        if (!set)
        {
            throw InputError(keyword, "(none)", closureNames(table));
        }
    }
};

} // End namespace compliantSpheres

#endif
