/*---------------------------------------------------------------------------*\
    core_solve_profile
        Where the C++ core's time goes when div(u) != 0: the states of
        core_throughput.C (same material, seed and ranges) split by the
        branch of the T solve (docs/model-notes.md "The T solve"):
          - quadratic (L = sigma: no cubic to solve),
          - cubic with d >= 0 (expansion: the closed-form root, no Newton
            step),
          - cubic with d < 0 (compression: bracketed Newton from an upper
            bound of the root),
        with each group's share of the states, its mean Newton iterations
        and its own states/second (median of 5 repeats).
        Build and run: core_solve_profile.sh [states]  (default 1e6; fewer
        states for an instruction profile: see docs/performance.md)
\*---------------------------------------------------------------------------*/

#include "benchmarkCore.H"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace
{

struct Group
{
    const char* name;
    std::vector<double> phi, shearRate, divU;
    double iterations;
};

double statesPerSecond(const compliantSpheres::Model& model, const Group& group, double& checksum)
{
    return static_cast<double>(group.phi.size())
       /benchmarkCore::evaluationSeconds(model, group.phi, group.shearRate, group.divU, checksum);
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    using namespace compliantSpheres;

    // The material and the states of core_throughput.C
    const Model model(benchmarkCore::material(), Effects::all());

    const long requested = argc > 1 ? std::atol(argv[1]) : 1000000;
    if (requested < 1)
    {
        std::fprintf(stderr, "states = %s is out of range; admissible: an integer >= 1\n", argv[1]);
        return 1;
    }
    const std::size_t n = static_cast<std::size_t>(requested);
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> volumeFraction(0, 0.7);
    std::uniform_real_distribution<double> logShearRate(-1, 2);
    std::uniform_real_distribution<double> divergence(-10, 10);

    Group groups[3] =
    {
        {"quadratic", {}, {}, {}, 0}, {"cubic, d >= 0", {}, {}, {}, 0}, {"cubic, d < 0", {}, {}, {}, 0}
    };
    for (std::size_t i = 0; i < n; ++i)
    {
        const double phi = volumeFraction(random);
        const double shearRate = std::pow(10.0, logShearRate(random));
        const double divU = divergence(random);
        const Result result = model.evaluate(phi, shearRate, divU);
        const int iterations = result.iterations;
        // The cubic branch is where clusters are larger than a sphere (L > sigma)
        const bool cubic = result.L > model.material().sigma;
        Group& group = groups[!cubic ? 0 : divU >= 0 ? 1 : 2];
        group.phi.push_back(phi);
        group.shearRate.push_back(shearRate);
        group.divU.push_back(divU);
        group.iterations += iterations;
    }

    double checksum = 0;
    std::printf("compliantSpheres C++ core, div(u) != 0 states of core_throughput, by T-solve branch\n");
    std::printf("%-16s %8s %12s %14s\n", "branch", "share", "iterations", "states/s");
    for (const Group& group : groups)
    {
        std::vector<double> rates;
        for (int repeat = 0; repeat < 5 && !group.phi.empty(); ++repeat)
        {
            rates.push_back(statesPerSecond(model, group, checksum));
        }
        const double count = static_cast<double>(group.phi.size());
        std::printf
        (
            "%-16s %7.1f%% %12.2f %14.3g\n",
            group.name, 100*count/n, count > 0 ? group.iterations/count : 0.0, rates.empty() ? 0.0 : benchmarkCore::median(rates)
        );
    }
    std::printf("(checksum %.6g)\n", checksum);
    return 0;
}
