/*---------------------------------------------------------------------------*\
    NetworkStressRatio
        The closure family "contact-network stress ratio": the ratio
        s_el/p_el of the elastic stresses above phic (MODEL.md eqs. 44-46,
        the contactNetwork effect), one row of networkStressRatios per
        closure (the first is the default):

        kinetic (default, MODEL.md eq. 46): the network carries eta =
        c_eta sigma u'/T^(1/2), the collisional s/p at phic, so that s/p of
        the full model is independent of kappa* (MODEL.md check 3).  Its row
        has no function: the Model evaluates eta per state.

        exponential: a rate-independent friction coefficient of the contact
        network that depends on the spheres' friction only,
          mu_el = mu_inf + (mu_0 - mu_inf) exp(-mu/mu_phi),
        mu_0 = constants.networkRatioSmooth, mu_inf = networkRatioRough and
        mu_phi = phicFriction, the friction scale of the exponential phic(mu)
        (the quasi-static stress ratio of sheared frictional DEM depends on mu
        and hardly on e: da Cruz et al. 2005, Chialvo, Sun & Sundaresan 2012;
        docs/model-notes.md "Issue 17").  The Python twin is
        compliant_spheres.model.network_stress_ratio.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_NetworkStressRatio_H
#define compliantSpheres_NetworkStressRatio_H

#include "ClosureConstants.H"
#include "ClosureTable.H"
#include "../CriticalVolumeFraction.H"

namespace compliantSpheres
{

//- One network stress ratio: name, mu_el(mu, constants) (nullptr: the
//  kinetic eta), its source
struct NetworkStressRatioClosure
{
    const char* name;
    double (*ratio)(double mu, const ClosureConstants&);
    const char* source;
};

//- The keyword that selects it (coefficient reader, core errors)
const char* const networkStressRatioKeyword = "networkStressRatio";

namespace networkStressRatioClosures
{

inline double exponential(double mu, const ClosureConstants& constants)
{
    return exponentialInFriction
    (
        mu, constants.networkRatioSmooth, constants.networkRatioRough,
        constants.phicFriction
    );
}

} // End namespace networkStressRatioClosures


//- The family; the first row is the default
const NetworkStressRatioClosure networkStressRatios[] =
{
    {
        "kinetic", nullptr,
        "MODEL.md (paper eqs. 45-46): eta, the collisional s/p at phic"
    },
    {
        "exponential", networkStressRatioClosures::exponential,
        "rate-independent network friction mu_el(mu), exponential in mu (fitted to DEM, issue 17)"
    },
};

} // End namespace compliantSpheres

#endif
