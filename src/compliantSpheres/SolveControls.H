/*---------------------------------------------------------------------------*\
    SolveControls
        Tolerance and iteration cap of the cubic branch of the T solve
        (MODEL.md "The local T solve", docs/model-notes.md "The T solve"):
          tolerance      Newton stops when |dx| <= tolerance x;
                         default 1e-14, admissible [1e-16, 1e-2]
          maxIterations  default 100, admissible [1, 10000]
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_SolveControls_H
#define compliantSpheres_SolveControls_H

#include "InputError.H"

#include <cmath>

namespace compliantSpheres
{

struct SolveControls
{
    double tolerance = 1e-14;
    int maxIterations = 100;

    //- maxIterations from a real number read from input: checked before the
    //  conversion to int, which could change the value the message reports
    static int iterations(double value)
    {
        if (!(value >= 1 && value <= 10000) || value != std::floor(value))
        {
            throw InputError("maxIterations", value, "an integer in [1, 10000]");
        }
        return static_cast<int>(value);
    }

    void check() const
    {
        if (!(tolerance >= 1e-16 && tolerance <= 1e-2))
        {
            throw InputError("tolerance", tolerance, "1e-16 <= tolerance <= 1e-2");
        }
        if (!(maxIterations >= 1 && maxIterations <= 10000))
        {
            throw InputError
            (
                "maxIterations", maxIterations, "an integer in [1, 10000]"
            );
        }
    }
};

} // End namespace compliantSpheres

#endif
