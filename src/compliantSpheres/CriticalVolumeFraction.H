/*---------------------------------------------------------------------------*\
    CriticalVolumeFraction
        phic(mu) of Chialvo, Sun & Sundaresan (2012, e = 0.7; paper ref. 20,
        MODEL.md "Closures"): linear in mu between the points
        (0, 0.634), (0.1, 0.613), (0.3, 0.596), (0.5, 0.587), (1.0, 0.581),
        constant beyond mu = 1.  The interpolation is written as numpy.interp
        evaluates it (slope*(mu - mu_j) + phic_j with mu_j <= mu < mu_j+1), so
        that the C++ core and the Python reference agree to the last bit.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_CriticalVolumeFraction_H
#define compliantSpheres_CriticalVolumeFraction_H

namespace compliantSpheres
{

//- phic of frictionless spheres, phic(0)
const double frictionlessCriticalVolumeFraction = 0.634;

//- phic(mu), MODEL.md "Closures"
inline double criticalVolumeFraction(double mu)
{
    static const int nPoints = 5;
    static const double friction[nPoints] = {0.0, 0.1, 0.3, 0.5, 1.0};
    static const double phic[nPoints] = {0.634, 0.613, 0.596, 0.587, 0.581};

    if (!(mu > friction[0])) return phic[0];
    if (mu >= friction[nPoints - 1]) return phic[nPoints - 1];
    int j = 0;
    while (!(mu < friction[j + 1])) ++j;
    const double slope =
        (phic[j + 1] - phic[j])/(friction[j + 1] - friction[j]);
    return slope*(mu - friction[j]) + phic[j];
}

} // End namespace compliantSpheres

#endif
