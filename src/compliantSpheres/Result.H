/*---------------------------------------------------------------------------*\
    Result
        The outputs at one state (MODEL.md "Symbols and inputs", "Derived
        quantities for a CFD model"), SI units:
          T                   granular temperature [m^2/s^2]
          p, s                pressure, shear stress [Pa]
          ratio               s/p (finite also where p = 0)
          L                   correlation length [m]
          collisionFrequency  f = omega/(1 + omega tauc), or 1/tauc jammed [1/s]
          pPrime              dp/dphi at fixed T and u' [Pa]
          nu                  s/(rhoP phi u'), capped at nuMax [m^2/s]
          Gamma               dissipation rate of fluctuation energy
                              [W/m^3 = Pa/s] (MODEL.md "Stresses and
                              dissipation"; = s u' - p_coll div(u))
          regime              collisional | jammed | inadmissible (NaN outputs)
          rcpLimited          B evaluated at 0.64 - rcpGap
          rigidLimited        g0 evaluated at phic - phicGap (CFD mode)
          nuCapped            nu was capped at nuMax
          iterations          Newton iterations of the cubic branch (0 otherwise)
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Result_H
#define compliantSpheres_Result_H

#include "Regime.H"

#include <limits>

namespace compliantSpheres
{

struct Result
{
    double T;
    double p;
    double s;
    double ratio;
    double L;
    double collisionFrequency;
    double pPrime;
    double nu;
    double Gamma;
    Regime regime;
    bool rcpLimited;
    bool rigidLimited;
    bool nuCapped;
    int iterations;

    //- Rigid spheres at phi >= phic (MODEL.md): NaN outputs
    static Result inadmissible()
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        Result result;
        result.T = nan;
        result.p = nan;
        result.s = nan;
        result.ratio = nan;
        result.L = nan;
        result.collisionFrequency = nan;
        result.pPrime = nan;
        result.nu = nan;
        result.Gamma = nan;
        result.regime = Regime::inadmissible;
        result.rcpLimited = false;
        result.rigidLimited = false;
        result.nuCapped = false;
        result.iterations = 0;
        return result;
    }
};

} // End namespace compliantSpheres

#endif
