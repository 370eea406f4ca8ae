/*---------------------------------------------------------------------------*\
    core_throughput
        States per second of compliantSpheres::Model::evaluate on one core:
        1e6 states of the full model (default closures), phi uniform in
        [0, 0.7) (collisional and jammed), u' in [0.1, 100] 1/s, once in simple
        shear (div(u) = 0, closed-form T) and once with div(u) != 0 (uniform in
        [-10, 10] 1/s: quadratic or bracketed-Newton cubic T solve).  The same
        states again with the calibrated preset (closures/Presets.H), and the
        ratio of its cost per state to the default's (issue 17: <= 1.1), and of
        the calibrated preset with the default's g0 (seed) in place of its
        ChialvoSundaresan2013Dense (the share of the excess that is the g0's
        own arithmetic), and with the smoothstep network onset in place of
        its sharp one (what that row would cost).  Each figure is the median of 5 repeats, the two models
        compared interleaved.
        Build and run: core_throughput.sh
\*---------------------------------------------------------------------------*/

#include "benchmarkCore.H"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{

double statesPerSecond
(
    const compliantSpheres::Model& model,
    const std::vector<double>& phi,
    const std::vector<double>& shearRate,
    const std::vector<double>& divU,
    double& checksum
)
{
    return static_cast<double>(phi.size())
       /benchmarkCore::evaluationSeconds(model, phi, shearRate, divU, checksum);
}


//- Median states per second of the default and the calibrated model, in
//  simple shear and with div(u) != 0, the four measurements interleaved
//  over 5 repeats so that load drift hits both presets alike
struct PresetComparison
{
    double shear, calibratedShear, compressible, calibratedCompressible;
};

PresetComparison comparePresets
(
    const compliantSpheres::Model& model,
    const compliantSpheres::Model& calibrated,
    const std::vector<double>& phi,
    const std::vector<double>& shearRate,
    const std::vector<double>& divU,
    double& checksum
)
{
    const std::vector<double> zero(phi.size(), 0.0);
    std::vector<double> shear, calibratedShear, compressible, calibratedCompressible;
    for (int repeat = 0; repeat < 5; ++repeat)
    {
        shear.push_back(statesPerSecond(model, phi, shearRate, zero, checksum));
        calibratedShear.push_back
        (
            statesPerSecond(calibrated, phi, shearRate, zero, checksum)
        );
        compressible.push_back(statesPerSecond(model, phi, shearRate, divU, checksum));
        calibratedCompressible.push_back
        (
            statesPerSecond(calibrated, phi, shearRate, divU, checksum)
        );
    }
    return
    {
        benchmarkCore::median(shear),
        benchmarkCore::median(calibratedShear),
        benchmarkCore::median(compressible),
        benchmarkCore::median(calibratedCompressible)
    };
}


//- One line: the compared model's cost per state over the default's, both paths
void printCosts(const char* label, const PresetComparison& c)
{
    std::printf
    (
        "%s: cost %.3f x default in simple shear, %.3f x with div(u) != 0\n",
        label, c.shear/c.calibratedShear, c.compressible/c.calibratedCompressible
    );
}

} // End anonymous namespace


int main()
{
    using namespace compliantSpheres;

    const Model model(benchmarkCore::material(), Effects::all());
    const Model calibrated
    (
        benchmarkCore::material(), Effects::all(),
        Closures::select("", "", "", "", "calibrated")
    );
    const Model calibratedSeedG0
    (
        benchmarkCore::material(), Effects::all(),
        Closures::select("seed", "", "", "", "calibrated")
    );
    const Model calibratedSmoothOnset
    (
        benchmarkCore::material(), Effects::all(),
        Closures::select("", "", "", "", "calibrated", "", "smoothstep")
    );

    const std::size_t n = 1000000;
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> volumeFraction(0, 0.7);
    std::uniform_real_distribution<double> logShearRate(-1, 2);
    std::uniform_real_distribution<double> divergence(-10, 10);
    std::vector<double> phi(n), shearRate(n), divU(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        phi[i] = volumeFraction(random);
        shearRate[i] = std::pow(10.0, logShearRate(random));
        divU[i] = divergence(random);
    }

    double checksum = 0;
    const PresetComparison full =
        comparePresets(model, calibrated, phi, shearRate, divU, checksum);
    std::printf("compliantSpheres C++ core, %zu states, median of 5 repeats, 1 core\n", n);
    std::printf("simple shear (div(u) = 0):  %.3g states/s\n", full.shear);
    std::printf("div(u) != 0 (T solve):      %.3g states/s\n", full.compressible);
    std::printf
    (
        "calibrated preset: simple shear %.3g states/s (cost %.3f x default),"
        " div(u) != 0 %.3g states/s (cost %.3f x default)\n",
        full.calibratedShear, full.shear/full.calibratedShear,
        full.calibratedCompressible, full.compressible/full.calibratedCompressible
    );
    // The calibrated preset with one family changed, to attribute its cost
    const struct { const char* change; const Model* model; } variants[] =
    {
        {"with the seed g0", &calibratedSeedG0},
        {"with the smoothstep onset", &calibratedSmoothOnset},
    };
    for (const auto& variant : variants)
    {
        printCosts
        (
            (std::string("calibrated preset ") + variant.change).c_str(),
            comparePresets(model, *variant.model, phi, shearRate, divU, checksum)
        );
    }

    // The same comparison on dense states only, phi uniform in [0.45, 0.64]
    // (the range of issue 17's targets and of dense CFD cells)
    std::uniform_real_distribution<double> dense(0.45, 0.64);
    for (std::size_t i = 0; i < n; ++i) phi[i] = dense(random);
    printCosts
    (
        "dense states (0.45 <= phi <= 0.64), calibrated preset",
        comparePresets(model, calibrated, phi, shearRate, divU, checksum)
    );
    for (const auto& variant : variants)
    {
        printCosts
        (
            (std::string("dense states, calibrated preset ") + variant.change).c_str(),
            comparePresets(model, *variant.model, phi, shearRate, divU, checksum)
        );
    }
    std::printf("(checksum %.6g)\n", checksum);
    return 0;
}
