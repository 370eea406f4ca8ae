/*---------------------------------------------------------------------------*\
    Limiters
        Where the model is singular or unbounded, how it is limited
        (MODEL.md "Beyond random close packing", "Derived quantities";
        docs/model-notes.md "Limiters"); documented, user-settable constants:
          rcpGap      delta: B (so L and T) is evaluated at min(phi, 0.64 - delta);
                      default 1e-4, admissible (0, 0.15)
          phicGap     rigid spheres in CFD mode: g0, g0' at phic - phicGap for
                      phi > phic - phicGap; default 1e-3, admissible (0, 0.1)
          nuMax       cap on nu = s/(rhoP phi u'); default +inf (uncapped),
                      admissible > 0
          limitRigid  CFD mode: rigid spheres at phi >= phic are limited (and
                      reported collisional) instead of marked inadmissible
        Limiters::cfd() are the defaults of a CFD model (the OpenFOAM
        adapter): limitRigid on, nuMax = 1e3 m^2/s.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Limiters_H
#define compliantSpheres_Limiters_H

#include "InputError.H"

#include <cmath>
#include <limits>

namespace compliantSpheres
{

struct Limiters
{
    double rcpGap = 1e-4;
    double phicGap = 1e-3;
    double nuMax = std::numeric_limits<double>::infinity();
    bool limitRigid = false;

    //- The CFD model's defaults (docs/model-notes.md "Limiters"): rigid
    //  spheres limited, not rejected; nu capped at 1e3 m^2/s, so that a
    //  yield stress at rest (nu -> inf as u' -> 0) stays a finite viscosity
    static Limiters cfd()
    {
        Limiters limiters;
        limiters.nuMax = 1e3;
        limiters.limitRigid = true;
        return limiters;
    }

    void check() const
    {
        if (!(rcpGap > 0 && rcpGap < 0.15))
        {
            throw InputError("rcpGap", rcpGap, "0 < rcpGap < 0.15");
        }
        if (!(phicGap > 0 && phicGap < 0.1))
        {
            throw InputError("phicGap", phicGap, "0 < phicGap < 0.1");
        }
        if (!(nuMax > 0))
        {
            throw InputError("nuMax", nuMax, "nuMax > 0 [m^2/s] (inf: uncapped)");
        }
    }
};

} // End namespace compliantSpheres

#endif
