/*---------------------------------------------------------------------------*\
    Regime
        collisional  phi < phic (paper eqs. 41-43)
        jammed       phi >= phic, compliant spheres (eqs. 44-47)
        inadmissible phi >= phic, rigid spheres: outside the theory
                     (MODEL.md "Beyond random close packing")
        The codes 0, 1, 2 are shared with the Python reference
        (docs/model-notes.md "Regime codes").
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Regime_H
#define compliantSpheres_Regime_H

namespace compliantSpheres
{

enum class Regime { collisional = 0, jammed = 1, inadmissible = 2 };

inline const char* regimeName(Regime regime)
{
    switch (regime)
    {
        case Regime::collisional: return "collisional";
        case Regime::jammed: return "jammed";
        case Regime::inadmissible: return "inadmissible";
    }
    return "inadmissible";
}

} // End namespace compliantSpheres

#endif
