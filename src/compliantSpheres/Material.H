/*---------------------------------------------------------------------------*\
    Material
        The spheres (MODEL.md "Symbols and inputs"), SI units:
          sigma          diameter [m]                              > 0
          rhoP           material density [kg/m^3]                 > 0
          e              normal coefficient of restitution         0 < e < 1
          mu             coefficient of sliding friction           >= 0
          beta0          tangential restitution of sticking        -1 <= beta0 <= 1
          kn             contact stiffness (pi/4) E sigma [N/m]    > 0
          youngsModulus  E = 4 kn/(pi sigma) [Pa]                  > 0
          phic           critical volume fraction, optional        0.49 < phic < 0.64
        Give kn or E, not both; one of them is required when compliance is
        on.  Unset values are NaN, so a forgotten field is reported by name.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Material_H
#define compliantSpheres_Material_H

#include "Constants.H"
#include "Effects.H"
#include "InputError.H"

#include <cmath>
#include <limits>

namespace compliantSpheres
{

struct Material
{
    double sigma = std::numeric_limits<double>::quiet_NaN();
    double rhoP = std::numeric_limits<double>::quiet_NaN();
    double e = std::numeric_limits<double>::quiet_NaN();
    double mu = std::numeric_limits<double>::quiet_NaN();
    double beta0 = 0;
    double kn = std::numeric_limits<double>::quiet_NaN();
    double youngsModulus = std::numeric_limits<double>::quiet_NaN();
    double phic = std::numeric_limits<double>::quiet_NaN();

    bool hasStiffness() const
    {
        return !std::isnan(kn) || !std::isnan(youngsModulus);
    }

    bool hasCriticalVolumeFraction() const { return !std::isnan(phic); }

    //- E = 4 kn/(pi sigma) (MODEL.md symbols table), or E as given
    double resolvedYoungsModulus() const
    {
        if (!std::isnan(youngsModulus)) return youngsModulus;
        return 4*kn/(constants::pi*sigma);
    }

    //- kn = (pi/4) E sigma (MODEL.md symbols table), or kn as given
    double resolvedStiffness() const
    {
        if (!std::isnan(kn)) return kn;
        return constants::pi/4*youngsModulus*sigma;
    }

    //- Check every field against MODEL.md's admissible range; throws
    //  InputError naming the first bad one.
    void check(const Effects& effects) const
    {
        if (!(sigma > 0 && std::isfinite(sigma)))
        {
            throw InputError("sigma", sigma, "sigma > 0 [m]");
        }
        if (!(rhoP > 0 && std::isfinite(rhoP)))
        {
            throw InputError("rhoP", rhoP, "rhoP > 0 [kg/m^3]");
        }
        if (!(e > 0 && e < 1))
        {
            throw InputError("e", e, "0 < e < 1");
        }
        if (!(mu >= 0 && std::isfinite(mu)))
        {
            throw InputError("mu", mu, "mu >= 0");
        }
        if (!(beta0 >= -1 && beta0 <= 1))
        {
            throw InputError("beta0", beta0, "-1 <= beta0 <= 1");
        }
        const bool knGiven = !std::isnan(kn);
        const bool youngsGiven = !std::isnan(youngsModulus);
        if (knGiven && youngsGiven)
        {
            throw InputError
            (
                "E", youngsModulus, "give kn or E, not both",
                "kn = " + formatNumber(kn) + " is given too"
            );
        }
        if (knGiven && !(kn > 0 && std::isfinite(kn)))
        {
            throw InputError("kn", kn, "kn > 0 [N/m]");
        }
        if (youngsGiven && !(youngsModulus > 0 && std::isfinite(youngsModulus)))
        {
            throw InputError("E", youngsModulus, "E > 0 [Pa]");
        }
        if (effects.compliance && !knGiven && !youngsGiven)
        {
            throw InputError
            (
                "kn", kn, "kn > 0 [N/m] (or E > 0 [Pa])",
                "the contact stiffness is needed when compliance is on"
            );
        }
        if
        (
            hasCriticalVolumeFraction()
         && !(phic > constants::phicLowest && phic < constants::phicHighest)
        )
        {
            throw InputError("phic", phic, "0.49 < phic < 0.64");
        }
    }
};

} // End namespace compliantSpheres

#endif
