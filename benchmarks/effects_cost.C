/*---------------------------------------------------------------------------*\
    effects_cost
        What each effect costs in the C++ core: states per second of
        compliantSpheres::Model::evaluate on one core, for the full model and
        for effects sets with effects switched off, side by side in one run
        (the repeats of all sets interleaved, so that a change of the
        machine's load hits every set alike). 1e6 states, phi uniform in
        [0, 0.63), u' log-uniform in [0.1, 100] 1/s, simple shear and
        div(u) uniform in [-10, 10] 1/s; CFD limiters (rigid spheres limited
        at phic - phicGap, as in the OpenFOAM model). Each figure is the
        median of 7 repeats; "x all" is the speed relative to the full model.
        Build and run: benchmarks/effects_cost.sh
\*---------------------------------------------------------------------------*/

#include "benchmarkCore.H"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{

//- The sets compared: the full model, each effect dropped alone (compliance
//  takes contactNetwork with it), the planner's choice for glass beads in
//  a fluidised bed (tutorials/fluidisedBed) and the simplest kinetic theory
const char* const spellings[] =
{
    "all",
    "pairDistribution+friction+correlation+compliance",
    "pairDistribution+friction+correlation",
    "pairDistribution+friction+compliance+contactNetwork",
    "pairDistribution+correlation+compliance+contactNetwork",
    "friction+correlation+compliance+contactNetwork",
    "none"
};

} // End anonymous namespace


int main()
{
    using namespace compliantSpheres;

    const Material material = benchmarkCore::material();
    Limiters limiters;
    limiters.limitRigid = true;
    limiters.nuMax = 1e3;

    std::vector<Model> models;
    for (const char* spelling : spellings)
    {
        models.emplace_back
        (
            material, Effects::parse(spelling), Closures(), limiters
        );
    }

    const std::size_t n = 1000000;
    const int repeats = 7;
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> volumeFraction(0, 0.63);
    std::uniform_real_distribution<double> logShearRate(-1, 2);
    std::uniform_real_distribution<double> divergence(-10, 10);
    std::vector<double> phi(n), shearRate(n), zero(n, 0.0), divU(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        phi[i] = volumeFraction(random);
        shearRate[i] = std::pow(10.0, logShearRate(random));
        divU[i] = divergence(random);
    }

    const std::size_t m = models.size();
    std::vector<std::vector<double>> shear(m), compressible(m);
    double checksum = 0;
    for (int repeat = 0; repeat < repeats; ++repeat)
    {
        for (std::size_t k = 0; k < m; ++k)
        {
            shear[k].push_back(benchmarkCore::evaluationSeconds(models[k], phi, shearRate, zero, checksum));
            compressible[k].push_back
            (
                benchmarkCore::evaluationSeconds(models[k], phi, shearRate, divU, checksum)
            );
        }
    }

    std::printf
    (
        "compliantSpheres C++ core: cost of the effects, %zu states, median of"
        " %d interleaved repeats, 1 core\n", n, repeats
    );
    std::printf
    (
        "%-54s %14s %7s %14s %7s\n", "effects", "shear [st/s]", "x all",
        "div u [st/s]", "x all"
    );
    const double shearAll = benchmarkCore::median(shear[0]);
    const double compressibleAll = benchmarkCore::median(compressible[0]);
    for (std::size_t k = 0; k < m; ++k)
    {
        const double s = benchmarkCore::median(shear[k]);
        const double c = benchmarkCore::median(compressible[k]);
        std::printf
        (
            "%-54s %14.3g %7.2f %14.3g %7.2f\n", spellings[k],
            n/s, shearAll/s, n/c, compressibleAll/c
        );
    }
    std::printf("(checksum %.6g)\n", checksum);
    return 0;
}
