/*---------------------------------------------------------------------------*\
    EffectiveRestitution
        The closure family "effective restitution": eps(e, mu, beta0) of
        frictional spheres (MODEL.md "Closures", paper eqs. 33-34), one row
        of effectiveRestitutions per closure:

        JenkinsZhang2002 (default; eqs. 33-34 are its limits):
          mu0 = (7/2) mu (1+e)/(1+beta0);  A_t = 1 - (2/pi) atan mu0
          a1 = (mu/mu0) [pi mu0 A_t + 2 mu0^2/(1+mu0^2) (1 - 2 mu/mu0)]
          a2 = (5/2)(mu/mu0) [(pi/2) mu0 A_t + (mu0^2 - mu0^4)/(1+mu0^2)^2]
          b1 = mu^2/(1+mu0^2);  b2 = (1/2)(mu/mu0) [(pi/2) mu0 A_t + mu0^2/(1+mu0^2)]
          eps = e - (a1 - a2 b1/b2)/2;   eps(0.7, 0.5, 0) = 0.446085
        ChialvoSundaresan2013:
          eps = e - (3/2) mu exp(-3 mu);  eps(0.7, 0.5) = 0.532652

        eps must lie in (-1, 1), else the inputs are outside the model.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_EffectiveRestitution_H
#define compliantSpheres_EffectiveRestitution_H

#include "ClosureTable.H"
#include "../Constants.H"
#include "../InputError.H"

#include <cmath>
#include <limits>
#include <string>

namespace compliantSpheres
{

//- One effective restitution: name, eps(e, mu, beta0), its source
struct EffectiveRestitutionClosure
{
    const char* name;
    double (*epsilon)(double e, double mu, double beta0);
    const char* source;
};

//- The keyword that selects it (coefficient reader, core errors)
const char* const effectiveRestitutionKeyword = "effectiveRestitution";


//- Jenkins & Zhang (2002), full form (MODEL.md "Closures").
//  Written without overflow or cancellation but algebraically as printed:
//    (pi/2) mu0 A_t = mu0 atan(1/mu0)           (A_t = (2/pi) atan(1/mu0))
//    s = mu0^2/(1+mu0^2), (mu0^2 - mu0^4)/(1+mu0^2)^2 = s (1 - 2 s)
//    b1 = mu^2/(1+mu0^2) = (mu/mu0)^2 s
//  Limits: mu = 0 (no friction) and beta0 = -1 (mu0 infinite, no tangential
//  impulse) both give eps = e, the limit of the formula.
inline double jenkinsZhang2002(double e, double mu, double beta0)
{
    if (mu == 0 || 1 + beta0 == 0) return e;

    double mu0 = 3.5*mu*(1 + e)/(1 + beta0);
    // mu/mu0 = 2 (1+beta0)/(7 (1+e)) does not depend on mu
    const double ratio =
        std::isfinite(mu0) ? mu/mu0 : (1 + beta0)/(3.5*(1 + e));
    // Beyond 1e150 every term below equals its mu0 -> infinity limit in double
    if (!(mu0 < 1e150)) mu0 = 1e150;

    const double sticking = mu0*std::atan(1/mu0);             // (pi/2) mu0 A_t
    const double s =
        mu0 <= 1 ? mu0*mu0/(1 + mu0*mu0) : 1/(1 + 1/(mu0*mu0));

    const double a1 = ratio*(2*sticking + 2*s*(1 - 2*ratio));
    const double a2 = 2.5*ratio*(sticking + s*(1 - 2*s));
    const double b1 = ratio*ratio*s;
    const double b2 = 0.5*ratio*(sticking + s);

    return e - 0.5*(a1 - a2*b1/b2);
}


//- Chialvo & Sundaresan (2013): eps = e - (3/2) mu exp(-3 mu); beta0 unused
inline double chialvoSundaresan2013(double e, double mu, double = 0)
{
    return e - 1.5*mu*std::exp(-3*mu);
}


//- The family; the first row is the default
const EffectiveRestitutionClosure effectiveRestitutions[] =
{
    {
        "JenkinsZhang2002", jenkinsZhang2002,
        "Jenkins & Zhang 2002, Phys. Fluids 14, 1228; limits: paper eqs. 33-34"
    },
    {
        "ChialvoSundaresan2013", chialvoSundaresan2013,
        "Chialvo & Sundaresan 2013, Phys. Fluids 25, 070603"
    },
};


//- eps must lie in (-1, 1) (MODEL.md "Closures"); otherwise the inputs are
//  outside the model's range and the error names them.
inline void checkEffectiveRestitution
(
    double epsilon,
    double e,
    double mu,
    double beta0
)
{
    if (!(epsilon > -1 && epsilon < 1))
    {
        throw InputError
        (
            "epsilon", epsilon, "-1 < epsilon < 1",
            "the inputs e = " + formatNumber(e) + ", mu = " + formatNumber(mu)
          + ", beta0 = " + formatNumber(beta0) + " are outside the model's range"
        );
    }
}

} // End namespace compliantSpheres

#endif
