/*---------------------------------------------------------------------------*\
    benchmarkCore
        What the C++ core benchmarks share: the material they evaluate (1 mm
        glass-like beads, rhoP 2500, e 0.7, mu 0.5, kn 1e4), the timed loop
        over a batch of states (every output summed into a checksum, so the
        compiler keeps all the work) and the median of repeats.
\*---------------------------------------------------------------------------*/

#ifndef benchmarkCore_H
#define benchmarkCore_H

#include "compliantSpheres.H"

#include <algorithm>
#include <chrono>
#include <vector>

namespace benchmarkCore
{

//- The benchmarks' material
inline compliantSpheres::Material material()
{
    compliantSpheres::Material material;
    material.sigma = 1e-3;
    material.rhoP = 2500;
    material.e = 0.7;
    material.mu = 0.5;
    material.kn = 1e4;
    return material;
}

//- Wall-clock seconds to evaluate every state once; adds the outputs to checksum
inline double evaluationSeconds
(
    const compliantSpheres::Model& model,
    const std::vector<double>& phi,
    const std::vector<double>& shearRate,
    const std::vector<double>& divU,
    double& checksum
)
{
    const auto start = std::chrono::steady_clock::now();
    double sum = 0;
    for (std::size_t i = 0; i < phi.size(); ++i)
    {
        const compliantSpheres::Result r = model.evaluate(phi[i], shearRate[i], divU[i]);
        sum += r.T + r.p + r.s + r.pPrime + r.nu;   // keep every output alive
    }
    const auto stop = std::chrono::steady_clock::now();
    checksum += sum;
    return std::chrono::duration<double>(stop - start).count();
}

//- The median of repeated measurements
inline double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values[values.size()/2];
}

} // End namespace benchmarkCore

#endif
