/*---------------------------------------------------------------------------*\
    Conductivity
        The closure family "conductivity of fluctuation energy" (issue 30,
        the effect conduction; docs/model-notes.md "Conduction"): kappa in
        q = -kappa grad(T), written as the model writes its other
        collisional coefficients, a per-collision quantity times the
        collision frequency f = omega/(1 + omega tauc) (1/tauc jammed):

            kappa = (M/6) rhoP phi sigma^2 f     (phi -> phic jammed)

        For rigid spheres this is (4M/sqrt(pi)) rhoP sigma phi G T^(1/2),
        the dense-limit conductivity of the Jenkins & Berzi extensions
        (Jenkins & Berzi 2010, Granular Matter 12, 151; Berzi, di Prisco &
        Vescovi 2011, Phys. Rev. E 84, 031301).  One row per closure:

        GarzoDufty1999Dense (default):
          M = (1+e)/2 + (9 pi/8)(1+e)^2 (2e-1)/(9+7e);  M(0.9) = 1.61713...
        elastic:
          M = 1 + 9 pi/32 (the row above at e = 1; Lun et al. 1984)

        The Python twin is compliant_spheres.model.conductivity
        (CONDUCTIVITIES), row for row.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Conductivity_H
#define compliantSpheres_Conductivity_H

#include "ClosureTable.H"
#include "../Constants.H"

namespace compliantSpheres
{

//- One conductivity: name, M(e), its source
struct ConductivityClosure
{
    const char* name;
    double (*coefficient)(double e);
    const char* source;
};

//- The keyword that selects it (coefficient reader, core errors)
const char* const conductivityKeyword = "conductivity";


//- The dense limit of Garzo & Dufty 1999's kappa (first Sonine
//  approximation, c* = 0): bulk (1+e)/2 plus contact part
inline double garzoDufty1999Dense(double e)
{
    return 0.5*(1 + e) + 9*constants::pi/8*(1 + e)*(1 + e)*(2*e - 1)/(9 + 7*e);
}


//- The dense Enskog conductivity of elastic spheres, whatever e
inline double elasticConductivity(double)
{
    return 1 + 9*constants::pi/32;
}


//- The family; the first row is the default
const ConductivityClosure conductivities[] =
{
    {
        "GarzoDufty1999Dense", garzoDufty1999Dense,
        "Garzo & Dufty 1999, Phys. Rev. E 59, 5895, dense limit (c* = 0), as "
        "used by Jenkins & Berzi 2010 and Berzi, di Prisco & Vescovi 2011"
    },
    {
        "elastic", elasticConductivity,
        "dense Enskog limit for elastic spheres, 1 + 9 pi/32 (Lun et al. 1984, "
        "JFM 140, 223, e = 1)"
    },
};


//- kappa = (M/6) rhoP phiShare sigma^2 f [kg/(m s)]: phiShare is phi
//  (phic jammed), f the collision frequency of the state (1/tauc jammed)
inline double conductivity
(
    double coefficient,
    double rhoP,
    double sigma,
    double phiShare,
    double frequency
)
{
    return coefficient/6*rhoP*phiShare*sigma*sigma*frequency;
}

} // End namespace compliantSpheres

#endif
