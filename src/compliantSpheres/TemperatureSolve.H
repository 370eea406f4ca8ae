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
             Newton converges to it from a start near the root (the cubic's
             closed-form root when div(u) >= 0, no step needed; when
             div(u) < 0 the closed-form root if it is the only real one,
             polished by Newton, else an upper bound of the root, from which
             Newton decreases monotonically);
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
    // 1/k = F sigma u'/b: one division for both P = d/k and Q = c/k, off the
    // path to the root (5 % of the cubic branches' time, core_solve_profile)
    const double inverseCurvature = upper/dissipation;        // (F sigma u')/b
    double low = lower;
    double high = upper;
    double x = upper;
    // The start (docs/model-notes.md "The T solve" 2.): with b x^3/upper =
    // k x^3, the cubic is x^3 + P x - Q = 0, P = d/k, Q = c/k.
    //  - d >= 0 (P >= 0): its one real root in closed form (Cardano), free of
    //    cancellation: x = Q/(w^2 + P/3 + (P/(3w))^2),
    //    w = (Q/2 + sqrt(Q^2/4 + P^3/27))^(1/3), accurate to a few ulp, so
    //    no Newton step follows.
    //  - d < 0 (P < 0) and Q^2/4 + P^3/27 >= 0: one real root, Cardano's
    //    w - P/(3w), a sum of positive terms; Newton polishes it (one or two
    //    steps where the upper bound below took six on average).
    //  - d < 0, three real roots: k x^3 = c + |d| x <= 2 max(c, |d| x)
    //    bounds the root by max((2Q)^(1/3), (2|P|)^(1/2)) from above: Newton
    //    from there decreases monotonically to it, in fewer steps than from
    //    upper.
    const double cubicP = compression*inverseCurvature;
    const double cubicQ = production*inverseCurvature;
    if (compression >= 0)
    {
        const double w =
            std::cbrt(0.5*cubicQ + std::sqrt(0.25*cubicQ*cubicQ + cubicP*cubicP*cubicP/27));
        const double v = cubicP/(3*w);
        iterations = 0;
        // Accurate to a few ulp (every term positive): no iteration needed
        return std::fmin(std::fmax(cubicQ/(w*w + cubicP/3 + v*v), lower), upper);
    }
    const double discriminant = 0.25*cubicQ*cubicQ + cubicP*cubicP*cubicP/27;
    double start;                                             // see above
    if (discriminant >= 0)
    {
        const double w = std::cbrt(0.5*cubicQ + std::sqrt(discriminant));
        start = w - cubicP/(3*w);
    }
    else
    {
        start = std::fmax(std::cbrt(2*cubicQ), std::sqrt(-2*cubicP));
    }
    const double curvature = dissipation/upper;               // k = b/(F sigma u')
    if (start > low && start < x)
    {
        x = start;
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
