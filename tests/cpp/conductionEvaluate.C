// The core at a GIVEN T (Model::evaluateAtTemperature, the state the
// conduction effect's T equation needs) and the conductivity table
// (closures/Conductivity.H), at the states read from stdin, for
// tests/cross/test_conduction_cpp_python.py.  First line: sigma rhoP e mu
// beta0 E effects preset conductivity; then one "phi shearRate T" per line.
// Prints "p s production pCollisional Gamma kappa L f pPrime regime" per
// state (%.17g; regime 0 collisional, 1 jammed, 2 inadmissible), or the
// InputError's message and exit status 1.
#include "compliantSpheres.H"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

int main()
{
    using namespace compliantSpheres;
    Material m;
    std::string modulus, effects, preset, conductivityName;   // E: "nan" for rigid
    if
    (
        !(std::cin >> m.sigma >> m.rhoP >> m.e >> m.mu >> m.beta0
          >> modulus >> effects >> preset >> conductivityName)
    )
    {
        std::cerr << "conductionEvaluate: bad first line\n";
        return 2;
    }
    m.youngsModulus = std::strtod(modulus.c_str(), nullptr);
    try
    {
        const Model model
        (
            m, Effects::parse(effects),
            Closures::select("", "", "", "", preset)
        );
        const double M = selectClosure
        (
            conductivities, conductivityKeyword, conductivityName
        ).coefficient(m.e);
        double phi, rate, T;
        while (std::cin >> phi >> rate >> T)
        {
            Stresses working{0, 0, 0, 0, 0};
            const Result r = model.evaluateAtTemperature(phi, rate, T, &working);
            const bool jammed = r.regime == Regime::jammed;
            const double kappa = conductivity
            (
                M, m.rhoP, m.sigma,
                jammed ? model.criticalVolumeFraction() : phi,
                r.collisionFrequency
            );
            std::printf
            (
                "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d\n",
                r.p, r.s, working.s*rate, working.p, r.Gamma, kappa, r.L,
                r.collisionFrequency, r.pPrime, int(r.regime)
            );
        }
    }
    catch (const InputError& error)
    {
        std::cout << error.what() << "\n";
        return 1;
    }
    return 0;
}
