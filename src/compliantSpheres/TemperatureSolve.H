/*---------------------------------------------------------------------------*\
    TemperatureSolve
        The local balance of production and dissipation of fluctuation energy
        (MODEL.md "The local T solve"; paper eq. 14 generalised to compressible
        motion; the elastic stresses do no work):
            s_coll u' - p_coll div(u) = Gamma.
        Every term carries the collision frequency f (or 1/tauc), which
        cancels.  With x = T^(1/2) and
            c = (J/15) sigma^2 u'^2     production
            d = a sigma div(u)          compression work, a = (1+eps) sqrt(pi)/12
            b = (1 - eps^2)/2           dissipation
        the balance is  c - d x = b (sigma/L) x^2,  L/sigma = max(1, F sigma u'/x).
        Algorithm (docs/model-notes.md "The T solve"):
          1. branch L = sigma, the quadratic b x^2 + d x - c = 0, root x_q in
             the form free of cancellation;
          2. if F sigma u' > x_q (strictly; never without correlation), the
             cubic g(x) = b x^3/(F sigma u') + d x - c = 0 on the bracket
             (x_q, F sigma u'): g is convex and g(x_q) < 0 < g(F sigma u'), so
             Newton from above decreases monotonically to the root (start:
             F sigma u', or the pure cubic's root (c F sigma u'/b)^(1/3)
             when div(u) >= 0, which is nearer and still above the root);
             a step leaving the bracket is replaced by bisection; stop when
             |dx| <= tolerance x or after maxIterations;
          3. simple shear (div(u) = 0) in closed form, T = A B (sigma u')^2;
          4. u' = 0 (c = 0) falls out of 1.: x = 0 for div(u) >= 0,
             x = -d/b for div(u) < 0.
\*---------------------------------------------------------------------------*/

#ifndef compliantSpheres_TemperatureSolve_H
#define compliantSpheres_TemperatureSolve_H

#include "SolveControls.H"

#include <cmath>

namespace compliantSpheres
{

struct TemperatureSolution
{
    //- x = T^(1/2)
    double fluctuationVelocity;

    //- L/sigma: 1 on the quadratic branch, F sigma u'/x on the cubic
    double lengthRatio;

    //- Newton iterations (0 on the quadratic branch)
    int iterations;
};


//- The positive root of b x^2 + d x - c = 0 (c >= 0, b > 0), each form
//  free of cancellation (docs/model-notes.md "The T solve" 1.)
inline double quadraticRoot(double production, double compression, double dissipation)
{
    const double root =
        std::sqrt(compression*compression + 4*dissipation*production);
    if (compression > 0)
    {
        return 2*production/(compression + root);
    }
    return (root - compression)/(2*dissipation);
}


//- The root of g(x) = b x^3/upper + d x - c in (lower, upper]
//  (docs/model-notes.md "The T solve" 2.); iterations is set to the number
//  of Newton steps taken.
inline double cubicRoot
(
    double production,
    double compression,
    double dissipation,
    double lower,
    double upper,
    const SolveControls& controls,
    int& iterations
)
{
    const double curvature = dissipation/upper;               // b/(F sigma u')
    double low = lower;
    double high = upper;
    double x = upper;
    // Without compression work (d >= 0) the root of the pure cubic,
    // (c upper/b)^(1/3), bounds the root from above (g there is d x >= 0): a
    // start close to the root, so Newton needs a few steps instead of
    // log(B)/log(3/2) (docs/model-notes.md "The T solve" 2.).
    if (compression >= 0)
    {
        const double pureCubic = std::cbrt(production*upper/dissipation);
        if (pureCubic < x)
        {
            x = pureCubic;
            high = pureCubic;
        }
    }
    iterations = 0;
    for (int iteration = 1; iteration <= controls.maxIterations; ++iteration)
    {
        const double residual =
            (curvature*x*x + compression)*x - production;     // g(x)
        if (residual == 0) break;
        if (residual > 0) high = x; else low = x;
        const double slope = 3*curvature*x*x + compression;   // g'(x)
        double trial = x - residual/slope;
        if (!(trial >= low && trial <= high))                 // also NaN
        {
            trial = 0.5*(low + high);
        }
        const double step = std::fabs(trial - x);
        x = trial;
        iterations = iteration;
        if (step <= controls.tolerance*x) break;
    }
    return x;
}


//- x = T^(1/2) and L/sigma for a general state (steps 1, 2 and 4).
//  correlationScale = F sigma u' with the correlation effect on, 0 off.
inline TemperatureSolution solveFluctuationVelocity
(
    double production,
    double compression,
    double dissipation,
    double correlationScale,
    const SolveControls& controls
)
{
    TemperatureSolution solution;
    const double xq = quadraticRoot(production, compression, dissipation);
    if (correlationScale > xq)
    {
        solution.fluctuationVelocity =
            cubicRoot
            (
                production, compression, dissipation, xq, correlationScale,
                controls, solution.iterations
            );
        solution.lengthRatio =
            correlationScale/solution.fluctuationVelocity;    // L/sigma = F sigma u'/x
    }
    else
    {
        solution.fluctuationVelocity = xq;
        solution.lengthRatio = 1;                             // L = sigma
        solution.iterations = 0;
    }
    return solution;
}


//- Simple shear closed form (step 3): T = A B (sigma u')^2
inline double simpleShearTemperature
(
    double temperatureCoefficient,
    double bracket,
    double sigmaShearRate
)
{
    return temperatureCoefficient*bracket*sigmaShearRate*sigmaShearRate;
}

} // End namespace compliantSpheres

#endif
