/*---------------------------------------------------------------------------*\
    Constants
        The fixed numbers of the model (MODEL.md); none of them is a tuning
        knob.  User-settable constants live in Limiters.H / SolveControls.H.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_Constants_H
#define compliantSpheres_Constants_H

namespace compliantSpheres
{
namespace constants
{

const double pi = 3.14159265358979323846;

//- sqrt(pi): appears in the collision frequency (paper eq. 13) and in the
//  pressure and shear stress (eqs. 10, 40-46)
const double sqrtPi = 1.77245385090551602730;

//- Random close packing phi_rcp: the correlation length is singular here
//  (MODEL.md "Symbols and inputs", paper eq. 36)
const double randomClosePacking = 0.64;

//- Volume fraction above which collisions become correlated
//  (MODEL.md "Correlation length", paper section 1 and eq. 35)
const double correlationOnset = 0.49;

//- Admissible open interval of the critical volume fraction (MODEL.md)
const double phicLowest = 0.49;
const double phicHighest = 0.64;

} // End namespace constants
} // End namespace compliantSpheres

#endif
