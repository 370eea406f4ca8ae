/*---------------------------------------------------------------------------*\
    Stresses
        Pressure, shear stress, collision frequency, pPrime and nu in both
        regimes (MODEL.md "Stresses and dissipation", "Derived quantities";
        docs/model-notes.md "Stresses").  With x = T^(1/2),
        omega = 24 G x/(sqrt(pi) sigma) (1/tau_f, paper eq. 13) and
        f = omega/(1 + omega tauc), never 1/(tau_f + tauc) (tau_f is infinite
        at T = 0 or phi = 0):
          collisional (eqs. 41-42; eqs. 9-10 for tauc = 0)
            p = rhoP phi (1+eps)(sqrt(pi)/12) sigma x f
            s = (J/15) rhoP phi sigma^2 u' f
          jammed (eqs. 44-46, compliance on)
            p = rhoP phic (1+eps)(sqrt(pi)/12) sigma x/tauc + p_el
            s = (J/15) rhoP phic sigma^2 u'/tauc + c_eta r p_el   (kinetic)
              or ... + mu_el p_el with a network stress ratio mu_el
              (closures/NetworkStressRatio.H)
          contact network (contactNetwork, either regime)
            p_el = (pi/8) E c, c = phi - phic above phic (eq. 44) or the
              compaction of a network onset (closures/NetworkOnset.H)
            c_eta = 4J/(5 sqrt(pi)(1+eps)), r = sigma u'/x  (eq. 46, [choice] 1+eps)
          dissipation rate (MODEL.md "Stresses and dissipation")
            Gamma = (1/2) rhoP phi  (1 - eps^2)(sigma/L) T f      collisional
            Gamma = (1/2) rhoP phic (1 - eps^2)(sigma/L) T/tauc   jammed
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Stresses_H
#define compliantSpheres_Stresses_H

#include "Constants.H"

#include <cmath>
#include <limits>

namespace compliantSpheres
{

//- The per-material factors of the stress formulas, computed once
struct StressCoefficients
{
    double rhoP;
    double sigma;
    double phic;
    double contactDuration;      // tauc (0 for rigid spheres)
    double pressure;             // rhoP (1+eps)(sqrt(pi)/12) sigma
    double shear;                // (J/15) rhoP sigma^2
    double viscosity;            // (J/15) sigma^2
    double frequencyPerSpeed;    // 24/(sqrt(pi) sigma): omega = this G x
    double stressRatio;          // c_eta = 4J/(5 sqrt(pi)(1+eps))
    double dissipation;          // (1/2) rhoP (1 - eps^2)
    double elasticModulus;       // (pi/8) E with contactNetwork, else 0
    double jammedPressure;       // rhoP phic (1+eps)(sqrt(pi)/12) sigma/tauc
    double jammedShear;          // (J/15) rhoP phic sigma^2/tauc
    double jammedViscosity;      // (J/15) phic sigma^2/tauc
    double jammedFrequency;      // 1/tauc
    bool kineticNetwork;         // s_el = c_eta r p_el (MODEL.md), else mu_el p_el
    double networkRatio;         // mu_el (NaN when kinetic)

    StressCoefficients
    (
        double rhoP_,
        double sigma_,
        double epsilon,
        double pairCorrection,
        double phic_,
        double contactDuration_,
        double youngsModulus,
        bool contactNetwork,
        double networkRatio_ = std::numeric_limits<double>::quiet_NaN()
    )
    :
        rhoP(rhoP_),
        sigma(sigma_),
        phic(phic_),
        contactDuration(contactDuration_),
        pressure(rhoP_*(1 + epsilon)*constants::sqrtPi/12*sigma_),   // eq. 41
        shear(pairCorrection/15*rhoP_*sigma_*sigma_),                // eq. 42
        viscosity(pairCorrection/15*sigma_*sigma_),
        frequencyPerSpeed(24/(constants::sqrtPi*sigma_)),            // eq. 13
        stressRatio(4*pairCorrection/(5*constants::sqrtPi*(1 + epsilon))), // eq. 46
        dissipation(0.5*rhoP_*(1 - epsilon*epsilon)),
        elasticModulus(contactNetwork ? constants::pi/8*youngsModulus : 0),  // eq. 44
        jammedPressure(0),
        jammedShear(0),
        jammedViscosity(0),
        jammedFrequency(0),
        kineticNetwork(std::isnan(networkRatio_)),
        networkRatio(networkRatio_)
    {
        if (contactDuration > 0)
        {
            jammedPressure = pressure*phic/contactDuration;          // eq. 44
            jammedShear = shear*phic/contactDuration;                // eq. 45
            jammedViscosity = viscosity*phic/contactDuration;
            jammedFrequency = 1/contactDuration;
        }
    }
};


struct Stresses
{
    double p;
    double s;
    double collisionFrequency;
    double pPrime;
    double nu;
};


//- phi < phic (eqs. 41-43).  g0, g0Prime at the (possibly limited) phi_g;
//  pPrime = dp/dphi at fixed T, u' = rhoP (1+eps)(sqrt(pi)/12) sigma x
//  [f + phi k G'/(1 + omega tauc)^2], k = 24 x/(sqrt(pi) sigma),
//  G' = g0 + phi g0'; nu = (J/15) sigma^2 f = s/(rhoP phi u').
inline Stresses collisionalStresses
(
    const StressCoefficients& c,
    double phi,
    double shearRate,
    double fluctuationVelocity,
    double g0,
    double g0Prime
)
{
    const double frequencyPerCrowding = c.frequencyPerSpeed*fluctuationVelocity; // k
    const double crowding = phi*g0;                                   // G = phi g0
    const double omega = frequencyPerCrowding*crowding;               // eq. 13
    const double lengthening = 1 + omega*c.contactDuration;           // (tau_f + tauc)/tau_f
    const double frequency = omega/lengthening;                       // f
    const double pressureScale = c.pressure*fluctuationVelocity;

    Stresses stresses;
    stresses.p = pressureScale*phi*frequency;                         // eq. 41
    stresses.s = c.shear*phi*shearRate*frequency;                     // eq. 42
    stresses.collisionFrequency = frequency;
    stresses.pPrime =
        pressureScale
       *(
            frequency
          + phi*frequencyPerCrowding*(g0 + phi*g0Prime)
           /(lengthening*lengthening)
        );
    stresses.nu = c.viscosity*frequency;
    return stresses;
}


//- phic <= phi, compliant spheres: the collisional parts of eqs. 44-47
//  (addNetworkStresses adds the contact network's); nu = s/(rhoP phi u') =
//  (J/15) phic sigma^2/(phi tauc)
inline Stresses jammedStresses
(
    const StressCoefficients& c,
    double phi,
    double shearRate,
    double fluctuationVelocity
)
{
    Stresses stresses;
    stresses.p = c.jammedPressure*fluctuationVelocity;                // eq. 44
    stresses.s = c.jammedShear*shearRate;                             // eq. 45
    stresses.collisionFrequency = c.jammedFrequency;                  // 1/tauc
    stresses.pPrime = 0;
    stresses.nu = c.jammedViscosity/phi;
    return stresses;
}

//- The contact network's elastic stresses, either regime (the
//  contactNetwork effect): p_el = (pi/8) E c with the network's compaction
//  c and its slope dc/dphi (closures/NetworkOnset.H; c = phi - phic above
//  phic in eq. 44), s_el = eta p_el with eta = c_eta r, r = sigma u'/x
//  (eq. 46; its simple-shear limit where x = 0) or mu_el p_el, pPrime
//  gains (pi/8) E dc/dphi, and nu gains s_el/(rhoP phi u') =
//  c_eta (sigma/x) p_el/(rhoP phi) (kinetic) or mu_el p_el/(rhoP phi u'),
//  +inf where its rate vanishes (a yield stress)
inline void addNetworkStresses
(
    const StressCoefficients& c,
    double phi,
    double shearRate,
    double fluctuationVelocity,
    double fluctuationRatio,
    double compaction,
    double compactionSlope,
    Stresses& stresses
)
{
    const double elasticPressure = c.elasticModulus*compaction;       // (pi/8) E c
    stresses.p += elasticPressure;                                    // eq. 44
    const double networkRatio =
        c.kineticNetwork ? c.stressRatio*fluctuationRatio : c.networkRatio;
    stresses.s += networkRatio*elasticPressure;                       // eqs. 45-46
    stresses.pPrime += c.elasticModulus*compactionSlope;

    if (elasticPressure > 0)
    {
        const double rate = c.kineticNetwork ? fluctuationVelocity : shearRate;
        stresses.nu +=
            rate > 0
          ? (c.kineticNetwork ? c.stressRatio*c.sigma : c.networkRatio)/rate
           *elasticPressure/(c.rhoP*phi)
          : std::numeric_limits<double>::infinity();
    }
}

//- Gamma, both regimes: (1/2) rhoP (1 - eps^2) phiShare (sigma/L) T f, with
//  phiShare = phi and f = omega/(1 + omega tauc) collisional, phiShare =
//  phic and f = 1/tauc jammed (MODEL.md "Stresses and dissipation"); the
//  local T solve makes it equal to s u' - p_coll div(u)
inline double dissipationRate
(
    const StressCoefficients& c,
    double phiShare,
    double lengthRatio,          // L/sigma >= 1
    double temperature,
    double collisionFrequency
)
{
    return c.dissipation*phiShare*temperature*collisionFrequency/lengthRatio;
}

} // End namespace compliantSpheres

#endif
