/*---------------------------------------------------------------------------*\
    testCompliantSpheres
        Checks of the C++ core against MODEL.md "Checks every implementation
        must pass" 1-6, the closure values quoted in MODEL.md, the input
        errors (each InputError names its parameter) and robustness (no NaN
        or Inf for admissible inputs).  Plain C++11, no framework:

            g++ -std=c++11 -O2 -Wall -Wextra -Werror -Isrc/compliantSpheres \
                tests/cpp/testCompliantSpheres.C -o testCompliantSpheres
            ./testCompliantSpheres        # prints "N passed, N failed"

        Exits 0 only when every check passed.
\*---------------------------------------------------------------------------*/

#include "compliantSpheres.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

using namespace compliantSpheres;

namespace
{

int nPassed = 0;
int nFailed = 0;

void check(bool ok, const std::string& what)
{
    if (ok)
    {
        ++nPassed;
    }
    else
    {
        ++nFailed;
        std::printf("FAILED: %s\n", what.c_str());
    }
}

std::string num(double value)
{
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", value);
    return text;
}

double relativeDifference(double a, double b)
{
    if (a == b) return 0;
    return std::fabs(a - b)/std::max(std::fabs(a), std::fabs(b));
}

//- |value - quoted| within one unit of the last of `figures` significant
//  figures of the quoted value.  (One unit, not half: the table's entries
//  may be double-rounded, e.g. 3.48335 -> 3.4834; see the report.)
bool agreesTo(double value, double quoted, int figures)
{
    const double magnitude = std::floor(std::log10(std::fabs(quoted)));
    const double unit = std::pow(10.0, magnitude - (figures - 1));
    return std::fabs(value - quoted) <= unit*(1 + 1e-9);
}

//- The dimensionless material of MODEL.md check 6: rhoP = sigma = 1, kn = kappa*
Material dimensionless(double kappaStar, double e = 0.7, double mu = 0.5)
{
    Material material;
    material.sigma = 1;
    material.rhoP = 1;
    material.e = e;
    material.mu = mu;
    if (kappaStar > 0) material.kn = kappaStar;
    return material;
}

Effects effectsFromBits(int bits)
{
    Effects effects;
    effects.pairDistribution = bits & 1;
    effects.friction = bits & 2;
    effects.correlation = bits & 4;
    effects.compliance = bits & 8;
    effects.contactNetwork = bits & 16;
    return effects;
}


// ---------------------------------------------------------------------------
// MODEL.md's closure values

void testClosureValues()
{
    check(agreesTo(pairCorrection(0.7, true), 0.969406, 6), "J(0.7) = 0.969406");
    check(pairCorrection(0.7, false) == 0.85, "J = (1+e)/2 with pairDistribution off");
    check
    (
        agreesTo(jenkinsZhang2002(0.7, 0.5, 0), 0.446085, 6),
        "eps_JZ(0.7, 0.5, 0) = 0.446085, got " + num(jenkinsZhang2002(0.7, 0.5, 0))
    );
    check
    (
        agreesTo(chialvoSundaresan2013(0.7, 0.5), 0.532652, 6),
        "eps_CS(0.7, 0.5) = 0.532652"
    );
    // eq. 33: small mu, eps = e - (pi/2) mu + (9/2) mu^2 + O(mu^3)
    for (double mu : {1e-3, 3e-3, 1e-2})
    {
        const double series = 0.7 - constants::pi/2*mu + 4.5*mu*mu;
        check
        (
            std::fabs(jenkinsZhang2002(0.7, mu, 0) - series) < 20*mu*mu*mu,
            "eq. 33 small-mu limit at mu = " + num(mu)
        );
    }
    // limits: mu = 0 and beta0 = -1 give eps = e, continuously
    check(jenkinsZhang2002(0.7, 0, 0) == 0.7, "eps_JZ(mu = 0) = e");
    check(jenkinsZhang2002(0.7, 0.5, -1) == 0.7, "eps_JZ(beta0 = -1) = e");
    check
    (
        std::fabs(jenkinsZhang2002(0.7, 0.5, -1 + 1e-12) - 0.7) < 1e-10,
        "eps_JZ continuous at beta0 -> -1"
    );
    check
    (
        std::isfinite(jenkinsZhang2002(0.7, 1e300, 0))
     && std::isfinite(jenkinsZhang2002(0.7, 1e-300, 0)),
        "eps_JZ finite for extreme mu"
    );
    // phic(mu) table
    const double points[][2] =
        {{0, 0.634}, {0.1, 0.613}, {0.3, 0.596}, {0.5, 0.587}, {1.0, 0.581}, {2.0, 0.581}};
    for (const auto& point : points)
    {
        check
        (
            criticalVolumeFraction(point[0]) == point[1],
            "phic(" + num(point[0]) + ") = " + num(point[1])
        );
    }
    check
    (
        std::fabs(criticalVolumeFraction(0.2) - 0.6045) < 1e-15,
        "phic linear between points"
    );
    // Torquato: continuous at 0.49 (MODEL.md: the dense branch starts at
    // the dilute branch's value 1.51/(2 0.51^3) = 5.6916269...)
    const RadialDistributionClosure& torquato =
        selectClosure(radialDistributions, "radialDistribution", "Torquato");
    check
    (
        relativeDifference
        (
            torquato.g0(0.49 - 1e-12, 0.587, ClosureConstants()), torquato.g0(0.49, 0.587, ClosureConstants())
        ) < 1e-10,
        "Torquato g0 continuous at 0.49"
    );
    // Chialvo & Sundaresan (2013): g_CS + 0.58 phi^2/(phic - phi)^(3/2)
    const RadialDistributionClosure& chialvo =
        selectClosure(radialDistributions, "radialDistribution", "ChialvoSundaresan2013");
    check(chialvo.g0(0, 0.6, ClosureConstants()) == 1, "ChialvoSundaresan2013 g0(0) = 1 (dilute limit)");
    check
    (
        agreesTo(chialvo.g0(0.5, 0.6, ClosureConstants()), 10.5853026, 9),
        "ChialvoSundaresan2013 g0(0.5; phic 0.6) = 6 + 0.145/0.1^1.5 = 10.5853026, got "
      + num(chialvo.g0(0.5, 0.6, ClosureConstants()))
    );
    // g0' is the derivative of g0, for every row of the table
    for (const RadialDistributionClosure& closure : radialDistributions)
    {
        for (double phi : {0.1, 0.3, 0.45, 0.52, 0.57})
        {
            const double h = 1e-6;
            const double difference =
                (closure.g0(phi + h, 0.587, ClosureConstants()) - closure.g0(phi - h, 0.587, ClosureConstants()))/(2*h);
            check
            (
                relativeDifference(difference, closure.g0Prime(phi, 0.587, ClosureConstants())) < 1e-7,
                std::string("g0' of ") + closure.name + " at phi = " + num(phi)
            );
        }
    }

    // contact() (what Model calls) is g0 and g0' to round-off, for every row,
    // with the literature's and with the calibrated preset's constants
    for (const Preset& preset : presets)
    {
        for (const RadialDistributionClosure& closure : radialDistributions)
        {
            for (double phi : {0.0, 0.1, 0.3, 0.45, 0.49, 0.52, 0.57, 0.586999})
            {
                double g0 = 0, g0Prime = 0;
                closure.contact(phi, 0.587, preset.constants, g0, g0Prime);
                check
                (
                    relativeDifference(g0, closure.g0(phi, 0.587, preset.constants)) < 1e-14
                 && relativeDifference
                    (
                        g0Prime, closure.g0Prime(phi, 0.587, preset.constants)
                    ) < 1e-14,
                    std::string("contact() of ") + closure.name + " (" + preset.name
                  + ") at phi = " + num(phi)
                );
            }
        }
    }
}


// ---------------------------------------------------------------------------
// Check 1: all effects off, tauc = 0: s/p = (2/(5 sqrt(pi))) (15(1-e))^(1/2)

void testCheck1()
{
    for (double e : {0.05, 0.3, 0.7, 0.9, 0.999})
    {
        const Model model(dimensionless(0, e, 0.5), Effects::none());
        const double expectedRatio =
            2/(5*constants::sqrtPi)*std::sqrt(15*(1 - e));
        const double exactT = 1/(15*(1 - e));           // exact balance
        const double paperT = 2/(15*(1 - e*e));          // eq. 15, 1+e -> 2
        bool ratioOk = true;
        bool temperatureOk = true;
        for (int i = 0; i <= 63; ++i)
        {
            const double phi = 0.01*i;                   // up to 0.63 < phic(0)
            const Result r = model.evaluate(phi, 1, 0);
            if (phi > 0)
            {
                ratioOk = ratioOk && relativeDifference(r.s/r.p, expectedRatio) < 1e-13;
            }
            ratioOk = ratioOk && relativeDifference(r.ratio, expectedRatio) < 1e-13;
            // 1 - e^2 vs 1 - e: round-off of order 1e-16/(1 - e)
            temperatureOk = temperatureOk && relativeDifference(r.T, exactT) < 1e-12;
        }
        check(ratioOk, "check 1: s/p independent of phi, e = " + num(e));
        check(temperatureOk, "check 1: T* = 1/(15(1-e)), e = " + num(e));
        check
        (
            relativeDifference(paperT/exactT, 2/(1 + e)) < 1e-12,
            "check 1: eq. 15 over the exact T* is 2/(1+e), e = " + num(e)
        );
        std::printf
        (
            "check 1, e = %g: s/p = %.10g, T* exact = %.10g, eq. 15 = %.10g, "
            "ratio = %.10g = 2/(1+e)\n",
            e, expectedRatio, exactT, paperT, paperT/exactT
        );
    }
}


// ---------------------------------------------------------------------------
// Check 6: the table (e = 0.7, mu = 0.5, beta0 = 0, full model)

void testCheck6()
{
    struct Row
    {
        double kappaStar, phi, p, s, ratio, T;
        bool alternative;  // Torquato + ChialvoSundaresan2013
    };
    const Row rows[] =
    {
        {1e1,  0.55, 0.8965, 0.52728, 0.58815, 0.26465, false},
        {1e3,  0.58, 10.684, 5.1516,  0.48218, 0.39376, false},
        {1e5,  0.60, 821.44, 324.29,  0.39478, 0.58742, false},
        {1e11, 0.50, 1.2181, 0.88755, 0.72865, 0.17243, false},
        {1e4,  0.55, 3.4834, 1.8864,  0.54154, 0.2779,  true},
    };
    for (const Row& row : rows)
    {
        const Closures closures =
            row.alternative
          ? Closures::select("Torquato", "ChialvoSundaresan2013")
          : Closures();
        const Model model(dimensionless(row.kappaStar), Effects::all(), closures);
        const Result r = model.evaluate(row.phi, 1, 0);
        const std::string where =
            "check 6: kappa* = " + num(row.kappaStar) + ", phi = " + num(row.phi);
        check(agreesTo(r.p, row.p, 5), where + ": p* = " + num(r.p) + " vs " + num(row.p));
        check(agreesTo(r.s, row.s, 5), where + ": s* = " + num(r.s) + " vs " + num(row.s));
        check
        (
            agreesTo(r.s/r.p, row.ratio, 5),
            where + ": s/p = " + num(r.s/r.p) + " vs " + num(row.ratio)
        );
        check(agreesTo(r.T, row.T, 5), where + ": T* = " + num(r.T) + " vs " + num(row.T));
        std::printf
        (
            "check 6: kappa* = %g, phi = %.2f: p* = %.6g s* = %.6g s/p = %.6g "
            "T* = %.6g (%s)\n",
            row.kappaStar, row.phi, r.p, r.s, r.s/r.p, r.T, regimeName(r.regime)
        );
    }
    check
    (
        Model(dimensionless(1e5), Effects::all()).evaluate(0.60, 1, 0).regime
     == Regime::jammed,
        "check 6: kappa* = 1e5, phi = 0.60 is jammed (phic = 0.587)"
    );

    // Rigid row: compliance (and so contactNetwork) off, phi = 0.55
    const Effects rigid = Effects::parse("pairDistribution+friction+correlation");
    const Result r = Model(dimensionless(0), rigid).evaluate(0.55, 1, 0);
    check(agreesTo(r.p, 5.3191, 5), "check 6 rigid: p* = " + num(r.p));
    check(agreesTo(r.s, 3.1285, 5), "check 6 rigid: s* = " + num(r.s));
    check(agreesTo(r.T, 0.26465, 5), "check 6 rigid: T* = " + num(r.T));
    std::printf("check 6 rigid, phi = 0.55: p* = %.6g s* = %.6g T* = %.6g\n", r.p, r.s, r.T);
}


// ---------------------------------------------------------------------------
// Check 2: rigid limit kappa* -> infinity below phic

void testCheck2()
{
    const Effects rigidEffects = Effects::parse("pairDistribution+friction+correlation");
    const Model rigid(dimensionless(0), rigidEffects);
    for (double phi : {0.3, 0.5, 0.55, 0.58})
    {
        const Result reference = rigid.evaluate(phi, 1, 0);
        double previous = std::numeric_limits<double>::infinity();
        bool decreasing = true;
        double last = 0;
        for (double kappaStar = 1e6; kappaStar <= 1e18; kappaStar *= 100)
        {
            const Result r = Model(dimensionless(kappaStar), Effects::all()).evaluate(phi, 1, 0);
            const double difference =
                std::max
                (
                    relativeDifference(r.p, reference.p),
                    relativeDifference(r.s, reference.s)
                );
            decreasing = decreasing && difference < previous;
            previous = difference;
            last = difference;
        }
        check(decreasing, "check 2: p*, s* approach the rigid values, phi = " + num(phi));
        check
        (
            last < 1e-6,
            "check 2: within 1e-6 of rigid at kappa* = 1e18, phi = " + num(phi)
          + " (" + num(last) + ")"
        );
    }
}


// ---------------------------------------------------------------------------
// Check 3: s/p of the full model is independent of kappa*

void testCheck3()
{
    for (double phi : {0.0, 0.3, 0.5, 0.55, 0.58, 0.6, 0.62, 0.65, 0.7})
    {
        const Model reference(dimensionless(1e1), Effects::all());
        const Result r0 = reference.evaluate(phi, 1, 0);
        bool same = true;
        for (double kappaStar = 1e1; kappaStar <= 1e11; kappaStar *= 10)
        {
            const Result r = Model(dimensionless(kappaStar), Effects::all()).evaluate(phi, 1, 0);
            if (phi > 0)
            {
                same = same && relativeDifference(r.s/r.p, r0.s/r0.p) < 1e-13;
            }
            same = same && relativeDifference(r.ratio, r0.ratio) < 1e-15;
        }
        check(same, "check 3: s/p independent of kappa*, phi = " + num(phi));
    }
}


// ---------------------------------------------------------------------------
// Check 4: continuity of T, p, s at phic for every kappa*

void testCheck4()
{
    for (const NetworkOnsetClosure& onset : networkOnsets)
    for (const RadialDistributionClosure& closure : radialDistributions)
    {
        Closures closures;
        closures.radial = &closure;
        closures.onset = &onset;
        for (double kappaStar = 1e1; kappaStar <= 1e11; kappaStar *= 10)
        {
            const Model model(dimensionless(kappaStar), Effects::all(), closures);
            const double phic = model.criticalVolumeFraction();
            const Result atPhic = model.evaluate(phic, 1, 0);
            bool jammedAtPhic = atPhic.regime == Regime::jammed;
            double previous = std::numeric_limits<double>::infinity();
            bool decreasing = true;
            double gapDifference = 0;
            for (double gap = 1e-4; gap > 5e-14; gap /= 10)
            {
                const Result below = model.evaluate(phic - gap, 1, 0);
                const Result above = model.evaluate(phic + gap, 1, 0);
                const double difference =
                    std::max
                    (
                        {
                            relativeDifference(below.T, atPhic.T),
                            relativeDifference(below.p, atPhic.p),
                            relativeDifference(below.s, atPhic.s),
                            relativeDifference(above.p, atPhic.p),
                            relativeDifference(above.s, atPhic.s)
                        }
                    );
                decreasing =
                    decreasing && below.regime == Regime::collisional
                 && above.regime == Regime::jammed && difference <= previous;
                previous = difference;
                gapDifference = difference;
            }
            const std::string where =
                std::string("check 4 (") + closure.name + ", " + onset.name
              + "): kappa* = " + num(kappaStar);
            check(jammedAtPhic, where + ": phi = phic is jammed");
            check(decreasing, where + ": the jump at phic shrinks with the gap");
            check
            (
                gapDifference < 1e-6,
                where + ": T, p, s continuous within 1e-6 (gap 1e-13: "
              + num(gapDifference) + ")"
            );
        }
    }
}


// ---------------------------------------------------------------------------
// Check 5: the T solve with div(u) != 0 against an independent bisection on
// the full balance s_coll u' - p_coll div(u) = Gamma (eqs. 41-43, 44-47),
// written here from MODEL.md without the core's solver

struct BalanceState
{
    double sigma, rhoP, e, mu, kn, phi, shearRate, divU;
    bool correlation;
};

double fullBalance(const BalanceState& st, double T)
{
    const double J = pairCorrection(st.e, true);
    const double eps = jenkinsZhang2002(st.e, st.mu, 0);
    const double phic = criticalVolumeFraction(st.mu);
    const double E = 4*st.kn/(constants::pi*st.sigma);
    const double tauc = st.sigma/5*std::sqrt(st.rhoP/E);
    const double A = 2*J/(15*(1 - eps*eps));
    const double phiB = std::min(st.phi, 0.64 - 1e-4);
    const double B =
        st.correlation && phiB > 0.49
      ? 1 + 26.0/15.0*(1 - eps)*(phiB - 0.49)/(0.64 - phiB) : 1;
    const double F = std::sqrt(A)*std::pow(B, 1.5);
    const double sqrtT = std::sqrt(T);
    const double L =
        st.correlation
      ? st.sigma*std::max(1.0, F*st.sigma*st.shearRate/sqrtT) : st.sigma;

    double phiEff, frequency;   // phi and f (collisional) or phic and 1/tauc (jammed)
    if (st.phi < phic)
    {
        const double G = st.phi*0.85/(phic - st.phi);
        const double omega = 24*G*sqrtT/(std::sqrt(constants::pi)*st.sigma);
        phiEff = st.phi;
        frequency = omega/(1 + omega*tauc);
    }
    else
    {
        phiEff = phic;
        frequency = 1/tauc;
    }
    const double s =
        J/15*st.rhoP*phiEff*st.sigma*st.sigma*st.shearRate*frequency;
    const double p =
        st.rhoP*phiEff*(1 + eps)*std::sqrt(constants::pi)/12*st.sigma*sqrtT*frequency;
    const double Gamma =
        0.5*st.rhoP*phiEff*(1 - eps*eps)*st.sigma/L*T*frequency;
    return s*st.shearRate - p*st.divU - Gamma;
}

double bisectTemperature(const BalanceState& st)
{
    // The balance is positive below the root and negative above it
    double high = 1e-300;
    while (fullBalance(st, high) > 0) high *= 2;
    double low = high/2;
    for (int i = 0; i < 200 && high - low > 1e-16*high; ++i)
    {
        const double middle = 0.5*(low + high);
        if (fullBalance(st, middle) > 0) low = middle; else high = middle;
    }
    return 0.5*(low + high);
}

void testCheck5()
{
    int nStates = 0;
    double worst = 0;
    int maxIterations = 0;
    bool allOk = true;
    for (bool correlation : {true, false})
    for (double kappaStar : {1e1, 1e5, 1e11})
    for (double phi : {0.1, 0.5, 0.55, 0.58, 0.6, 0.63, 0.66})
    for (double shearRate : {1e-12, 1e-3, 1.0, 1e4})
    for (double divU : {-1e3, -10.0, -0.3, -1e-6, 1e-6, 0.3, 10.0, 1e3})
    {
        BalanceState st;
        st.sigma = 2e-3;
        st.rhoP = 2500;
        st.e = 0.7;
        st.mu = 0.5;
        st.kn = kappaStar*st.rhoP*std::pow(st.sigma, 3);   // kappa* at u' = 1
        st.phi = phi;
        st.shearRate = shearRate;
        st.divU = divU;
        st.correlation = correlation;

        Material material;
        material.sigma = st.sigma;
        material.rhoP = st.rhoP;
        material.e = st.e;
        material.mu = st.mu;
        material.kn = st.kn;
        Effects effects = Effects::all();
        effects.correlation = correlation;
        const Model model(material, effects);
        const Result r = model.evaluate(phi, shearRate, divU);
        const double reference = bisectTemperature(st);
        const double difference = relativeDifference(r.T, reference);
        worst = std::max(worst, difference);
        maxIterations = std::max(maxIterations, r.iterations);
        ++nStates;
        if (!(difference <= 1e-12))
        {
            allOk = false;
            std::printf
            (
                "  T solve: phi = %g u' = %g div(u) = %g corr = %d: T = %.17g, "
                "bisection %.17g\n",
                phi, shearRate, divU, correlation, r.T, reference
            );
        }
    }
    check(allOk, "check 5: T solve with div(u) != 0 agrees with bisection to 1e-12");
    check(maxIterations < 100, "check 5: Newton converged before the iteration cap");
    std::printf
    (
        "check 5: %d states, worst relative difference %.3g, max Newton "
        "iterations %d\n", nStates, worst, maxIterations
    );

    // Simple shear closed form against the same bisection
    BalanceState st = {1e-3, 1000, 0.7, 0.5, 1e3, 0.6, 50, 0, true};
    Material material = dimensionless(0);
    material.sigma = st.sigma;
    material.rhoP = st.rhoP;
    material.kn = st.kn;
    const Result r = Model(material, Effects::all()).evaluate(st.phi, st.shearRate, 0);
    check
    (
        relativeDifference(r.T, bisectTemperature(st)) < 1e-12,
        "check 5: simple-shear closed form T = A B (sigma u')^2 solves the balance"
    );

    // u' = 0: T = 0 for div(u) >= 0; x = -a sigma div(u)/b under compression
    const Model model(dimensionless(1e5), Effects::all());
    const double eps = model.effectiveRestitution();
    for (double divU : {0.0, 1.0})
    {
        const Result still = model.evaluate(0.55, 0, divU);
        check(still.T == 0 && still.p == 0 && still.s == 0, "u' = 0, div(u) = " + num(divU) + ": T = 0");
        check
        (
            relativeDifference(still.L, model.correlationBracket(0.55)) < 1e-15,
            "u' = 0, div(u) >= 0: L = B sigma"
        );
        const Result jammed = model.evaluate(0.62, 0, divU);
        const double elastic = constants::pi/8*model.youngsModulus()*(0.62 - model.criticalVolumeFraction());
        check
        (
            relativeDifference(jammed.p, elastic) < 1e-14
         && relativeDifference(jammed.s, jammed.ratio*elastic) < 1e-14 && jammed.s > 0,
            "u' = 0 jammed: p = p_el and a yield stress s = eta p_el > 0"
        );
        check(jammed.nu == std::numeric_limits<double>::infinity(), "u' = 0 jammed: nu = inf (uncapped)");
    }
    const Result compressed = model.evaluate(0.55, 0, -2);
    const double a = (1 + eps)*constants::sqrtPi/12;
    const double b = 0.5*(1 - eps*eps);
    const double x = -a*1*(-2)/b;
    check
    (
        relativeDifference(compressed.T, x*x) < 1e-14 && compressed.L == 1,
        "u' = 0, div(u) < 0: x = -a sigma div(u)/b, L = sigma"
    );
}


// ---------------------------------------------------------------------------
// pPrime = dp/dphi at fixed T and u': finite differences where T does not
// depend on phi (correlation off, or phi < 0.49)

void testPressureSlope()
{
    for (const NetworkOnsetClosure& onset : networkOnsets)
    for (const RadialDistributionClosure& closure : radialDistributions)
    for
    (
        const char* spelling :
        {
            "all", "pairDistribution+friction+compliance",
            "pairDistribution+friction+compliance+contactNetwork", "none"
        }
    )
    for (double phi : {0.2, 0.45, 0.52, 0.57, 0.58, 0.592, 0.6, 0.62})
    {
        Closures closures;
        closures.radial = &closure;
        closures.onset = &onset;
        const Effects effects = Effects::parse(spelling);
        const Model model(dimensionless(1e4), effects, closures);
        if (effects.correlation && phi > 0.49) continue;
        const double phic = model.criticalVolumeFraction();
        const double h = 1e-7;
        if (std::fabs(phi - phic) < 2*h) continue;
        if (!effects.compliance && phi + h >= phic) continue;
        const Result r = model.evaluate(phi, 3, 0.5);
        const double difference =
            (model.evaluate(phi + h, 3, 0.5).p - model.evaluate(phi - h, 3, 0.5).p)/(2*h);
        check
        (
            relativeDifference(r.pPrime, difference) < 1e-6,
            std::string("pPrime = dp/dphi (") + spelling + ", "
          + closure.name + ", " + onset.name + ", phi = " + num(phi) + "): "
          + num(r.pPrime) + " vs " + num(difference)
        );
    }
}


// ---------------------------------------------------------------------------
// Limiters, regimes, nu

void testLimiters()
{
    const Model full(dimensionless(1e5), Effects::all());
    const Result beyond = full.evaluate(0.68, 1, 0);
    check(beyond.rcpLimited && beyond.regime == Regime::jammed, "phi > 0.64 - rcpGap is rcp-limited");
    const Result atLimit = full.evaluate(0.64 - 1e-4, 1, 0);
    check(!atLimit.rcpLimited && atLimit.T == beyond.T, "B and T frozen at 0.64 - rcpGap");
    check(beyond.p > atLimit.p, "the elastic pressure keeps the true phi");

    const Effects rigidEffects = Effects::parse("pairDistribution+friction+correlation");
    const Model rigid(dimensionless(0), rigidEffects);
    const Result outside = rigid.evaluate(0.6, 1, 0);
    check
    (
        outside.regime == Regime::inadmissible && std::isnan(outside.T)
     && std::isnan(outside.p) && std::isnan(outside.s) && std::isnan(outside.pPrime)
     && std::isnan(outside.nu) && std::isnan(outside.L),
        "rigid spheres at phi >= phic: inadmissible, NaN outputs"
    );
    Limiters cfd;
    cfd.limitRigid = true;
    cfd.nuMax = 1e3;
    const Model rigidCfd(dimensionless(0), rigidEffects, Closures(), cfd);
    const double phic = rigidCfd.criticalVolumeFraction();
    const Result limited = rigidCfd.evaluate(0.62, 1, 0);
    const Result atGap = rigidCfd.evaluate(phic - cfd.phicGap, 1, 0);
    check
    (
        limited.regime == Regime::collisional && limited.rigidLimited
     && std::isfinite(limited.p) && !atGap.rigidLimited,
        "limitRigid: g0 limited at phic - phicGap, reported collisional"
    );
    check
    (
        relativeDifference
        (
            limited.p/(0.62*0.62*limited.T),
            atGap.p/((phic - cfd.phicGap)*(phic - cfd.phicGap)*atGap.T)
        ) < 1e-13,
        "limitRigid: g0 frozen, p proportional to T phi G = T phi^2 g0(phic - phicGap)"
    );

    Limiters capped;
    capped.nuMax = 1e-3;
    const Model cappedModel(dimensionless(1e5), Effects::all(), Closures(), capped);
    const Result still = cappedModel.evaluate(0.62, 0, 0);
    check(still.nu == 1e-3 && still.nuCapped, "nu capped at nuMax");
    const Result moving = full.evaluate(0.3, 2, 0);
    check
    (
        relativeDifference(moving.nu, moving.s/(0.3*2)) < 1e-14,
        "nu = s/(rhoP phi u') collisional"
    );
    const Result jammedMoving = full.evaluate(0.62, 2, 0);
    check
    (
        relativeDifference(jammedMoving.nu, jammedMoving.s/(0.62*2)) < 1e-14,
        "nu = s/(rhoP phi u') jammed"
    );
    const Result empty = full.evaluate(0, 1, 0);
    check
    (
        empty.p == 0 && empty.s == 0 && std::isfinite(empty.ratio) && empty.nu == 0,
        "phi = 0: p = s = 0, ratio finite"
    );
    check
    (
        relativeDifference(full.evaluate(0.2, 1, 0).L, 1) < 1e-15
     && relativeDifference(full.evaluate(0.6, 1, 0).L, full.correlationBracket(0.6, 1)) < 1e-14,
        "simple shear: L = B sigma"
    );
}


// ---------------------------------------------------------------------------
// No NaN/Inf for admissible inputs

void testRobustness()
{
    long nStates = 0;
    long nBad = 0;
    int maxIterations = 0;
    std::string firstBad;
    const double kappas[] = {1e1, 1e3, 1e5, 1e7, 1e9, 1e11};
    const double es[] = {0.05, 0.3, 0.7, 0.999};
    const double mus[] = {0, 0.1, 0.5, 2};
    const double beta0s[] = {-1, 0, 1};
    const double shearRates[] = {0, 1e-12, 1e-6, 1, 1e4};
    const double divUs[] = {-1e3, -1, -1e-9, 0, 1e-9, 1, 1e3};
    // Every pair of the first two tables, then the other presets and the
    // other network onsets (with the default's closures and constants)
    std::vector<Closures> closureSets;
    for (const RadialDistributionClosure& radial : radialDistributions)
    for (const EffectiveRestitutionClosure& restitution : effectiveRestitutions)
    {
        Closures closures;
        closures.radial = &radial;
        closures.restitution = &restitution;
        closureSets.push_back(closures);
    }
    for (const Preset& preset : presets)
    {
        if (&preset != &presets[0]) closureSets.push_back(Closures::select("", "", "", "", preset.name));
    }
    for (const NetworkOnsetClosure& onset : networkOnsets)
    {
        if (&onset != &networkOnsets[0])
        {
            closureSets.push_back(Closures::select("", "", "", "", "", "", onset.name));
        }
    }
    for (int bits = 0; bits < 32; ++bits)
    {
        const Effects effects = effectsFromBits(bits);
        if (effects.contactNetwork && !effects.compliance) continue;
        for (const Closures& closures : closureSets)
        for (double kappaStar : kappas)
        for (double e : es)
        for (double mu : mus)
        for (double beta0 : beta0s)
        {
            if (!effects.compliance && kappaStar != kappas[0]) continue;
            Material material = dimensionless(effects.compliance ? kappaStar : 0, e, mu);
            material.beta0 = beta0;
            Limiters limiters;
            limiters.limitRigid = (bits & 1);   // both modes for rigid spheres
            const Model model(material, effects, closures, limiters);
            for (int i = 0; i <= 70; i += 2)
            for (double shearRate : shearRates)
            for (double divU : divUs)
            {
                const double phi = 0.01*i;
                const Result r = model.evaluate(phi, shearRate, divU);
                ++nStates;
                maxIterations = std::max(maxIterations, r.iterations);
                if (r.regime == Regime::inadmissible) continue;
                // on the contact network at rest (p = p_el > 0), or unsheared
                // with a rate-independent network ratio mu_el: a yield stress
                const bool yield =
                    effects.contactNetwork && r.p > 0
                 && (r.T == 0 || (shearRate == 0 && closures.network->ratio));
                const bool ok =
                    std::isfinite(r.T) && std::isfinite(r.p) && std::isfinite(r.s)
                 && std::isfinite(r.ratio) && std::isfinite(r.L)
                 && std::isfinite(r.collisionFrequency) && std::isfinite(r.pPrime)
                 && (std::isfinite(r.nu) || (yield && r.nu > 0))
                 && r.T >= 0 && r.p >= 0 && r.s >= 0 && r.L >= material.sigma;
                if (!ok)
                {
                    if (firstBad.empty())
                    {
                        firstBad =
                            effects.str() + " phi = " + num(phi) + " u' = "
                          + num(shearRate) + " div(u) = " + num(divU) + " e = " + num(e)
                          + " mu = " + num(mu) + " beta0 = " + num(beta0);
                    }
                    ++nBad;
                }
            }
        }
    }
    check(nBad == 0, "robustness: no NaN/Inf at admissible states (first: " + firstBad + ")");
    check(maxIterations < 100, "robustness: Newton below the iteration cap");
    std::printf
    (
        "robustness: %ld states, %ld with NaN/Inf, max Newton iterations %d\n",
        nStates, nBad, maxIterations
    );
}


// ---------------------------------------------------------------------------
// Input errors: each InputError names its parameter and its range

template<class Action>
void expectError(const std::string& parameter, Action action)
{
    try
    {
        action();
        check(false, "InputError(" + parameter + ") expected, none thrown");
    }
    catch (const InputError& error)
    {
        const std::string what = error.what();
        check
        (
            error.parameter() == parameter
         && what.compare(0, parameter.size() + 3, parameter + " = ") == 0
         && what.find("admissible: ") != std::string::npos
         && !error.admissibleRange().empty(),
            "InputError names " + parameter + ": got '" + what + "'"
        );
    }
}

void testErrors()
{
    const Material good = dimensionless(1e5);
    const Effects all = Effects::all();
    auto withMaterial = [&](void (*edit)(Material&))
    {
        Material material = good;
        edit(material);
        return material;
    };
    expectError("sigma", [&]{ Model(withMaterial([](Material& m){ m.sigma = -1; }), all); });
    expectError("sigma", [&]{ Model(withMaterial([](Material& m){ m.sigma = std::nan(""); }), all); });
    expectError("rhoP", [&]{ Model(withMaterial([](Material& m){ m.rhoP = 0; }), all); });
    expectError("e", [&]{ Model(withMaterial([](Material& m){ m.e = 1; }), all); });
    expectError("e", [&]{ Model(withMaterial([](Material& m){ m.e = 0; }), all); });
    expectError("mu", [&]{ Model(withMaterial([](Material& m){ m.mu = -0.1; }), all); });
    expectError("beta0", [&]{ Model(withMaterial([](Material& m){ m.beta0 = 1.5; }), all); });
    expectError("kn", [&]{ Model(withMaterial([](Material& m){ m.kn = -5; }), all); });
    expectError("kn", [&]{ Model(withMaterial([](Material& m){ m.kn = std::nan(""); }), all); });
    expectError("E", [&]{ Model(withMaterial([](Material& m){ m.youngsModulus = 1e9; }), all); });
    expectError("E", [&]{
        Model(withMaterial([](Material& m){ m.kn = std::nan(""); m.youngsModulus = -1; }), all); });
    expectError("phic", [&]{ Model(withMaterial([](Material& m){ m.phic = 0.65; }), all); });
    expectError("phic", [&]{ Model(withMaterial([](Material& m){ m.phic = 0.49; }), all); });
    expectError("effects", [&]{ Effects::parse("friction+elasticity"); });
    expectError("effects", [&]{ Model(good, Effects::parse("contactNetwork")); });
    expectError("radialDistribution", [&]{ Closures::select("Carnahan", ""); });
    expectError("effectiveRestitution", [&]{ Closures::select("", "Walton"); });
    expectError("radialDistribution", [&]{ Closures none; none.radial = nullptr; none.check(); });
    expectError("networkStressRatio", [&]{ Closures::select("", "", "", "", "", "Coulomb"); });
    expectError("networkStressRatio", [&]{ Closures none; none.network = nullptr; none.check(); });
    expectError("contactDurationDivisor", [&]{
        Closures closures; closures.constants.contactDurationDivisor = 0; closures.check(); });
    expectError("correlationSoftening", [&]{
        Closures closures; closures.constants.correlationSoftening = -1; closures.check(); });
    expectError("radialInelasticityExponent", [&]{
        Closures closures; closures.constants.radialInelasticityExponent = -0.5; closures.check(); });
    expectError("networkOnset", [&]{ Closures::select("", "", "", "", "", "", "gradual"); });
    expectError("networkOnset", [&]{ Closures none; none.onset = nullptr; none.check(); });
    expectError("networkOnsetWidth", [&]{
        Closures closures; closures.constants.networkOnsetWidth = 0; closures.check(); });
    {
        // The smoothstep onset: p - p_sharp = (pi/8) E (c - max(phi - phic, 0)) with
        // c = w t^3 (2 - t), t = (phi - phic + w)/(2w), inside phic -+ w; the sharp
        // onset's p outside it; T unchanged (the elastic stresses do no work)
        const Closures sharp = Closures::select("", "", "", "", "calibrated");
        const Closures smooth = Closures::select("", "", "", "", "calibrated", "", "smoothstep");
        const Model a(good, all, sharp), b(good, all, smooth);
        const double phic = a.criticalVolumeFraction();
        const double w = smooth.constants.networkOnsetWidth;
        const double modulus = constants::pi/8*a.youngsModulus();
        bool agree = std::string(smooth.onset->name) == "smoothstep";
        for (double delta : {-1.5*w, -w, -0.5*w, 0.0, 0.25*w, w, 2*w})
        {
            const double t = std::min(std::max(0.5*(1 + delta/w), 0.0), 1.0);
            const double c = delta >= w ? delta : w*t*t*t*(2 - t);
            const Result ra = a.evaluate(phic + delta, 50.0, -3.0);
            const Result rb = b.evaluate(phic + delta, 50.0, -3.0);
            const double expected = ra.p + modulus*(c - std::max(delta, 0.0));
            agree = agree && rb.T == ra.T && std::fabs(rb.p - expected) <= 1e-12*rb.p
             && std::fabs(rb.pPrime - ra.pPrime - modulus*(t*t*(3 - 2*t) - (delta >= 0)))
             <= 1e-9*rb.pPrime;
        }
        check(agree, "smoothstep network onset: p_el = (pi/8) E w t^3 (2 - t), T unchanged");
    }
    {
        // The exponential network stress ratio: s - s_kinetic = (mu_el - eta) p_el
        // above phic, p unchanged, s/p = s/p of the outputs (docs/model-notes.md)
        const Closures kinetic = Closures::select("", "", "", "", "calibrated", "kinetic");
        const Closures network = Closures::select("", "", "", "", "calibrated");
        const Model a(good, all, kinetic), b(good, all, network);
        const double phi = a.criticalVolumeFraction() + 0.02;
        const Result ra = a.evaluate(phi, 50.0), rb = b.evaluate(phi, 50.0);
        const double muEl = networkStressRatioClosures::exponential(good.mu, network.constants);
        const double elastic = constants::pi/8*a.youngsModulus()*(phi - a.criticalVolumeFraction());
        check
        (
            rb.p == ra.p
         && std::fabs(rb.s - (ra.s + (muEl - ra.ratio)*elastic)) <= 1e-12*rb.s
         && rb.ratio == rb.s/rb.p && std::string(network.network->name) == "exponential",
            "exponential network stress ratio: s = s_kinetic + (mu_el - eta) p_el"
        );
    }
    expectError("epsilon", [&]{ checkEffectiveRestitution(-1.2, 0.05, 3, 1); });
    expectError("maxIterations", [&]{ SolveControls::iterations(2.5); });
    expectError("maxIterations", [&]{ SolveControls::iterations(0); });
    check(SolveControls::iterations(7) == 7, "maxIterations 7 read as the integer 7");
    check
    (
        Limiters::cfd().nuMax == 1e3 && Limiters::cfd().limitRigid
     && Limiters::cfd().rcpGap == Limiters().rcpGap,
        "CFD limiters: nuMax 1e3, limitRigid, other defaults kept"
    );
    auto withLimiters = [&](void (*edit)(Limiters&))
    {
        Limiters limiters;
        edit(limiters);
        return limiters;
    };
    expectError("rcpGap", [&]{ Model(good, all, Closures(), withLimiters([](Limiters& l){ l.rcpGap = 0; })); });
    expectError("rcpGap", [&]{ Model(good, all, Closures(), withLimiters([](Limiters& l){ l.rcpGap = 0.2; })); });
    expectError("phicGap", [&]{ Model(good, all, Closures(), withLimiters([](Limiters& l){ l.phicGap = 0.1; })); });
    expectError("nuMax", [&]{ Model(good, all, Closures(), withLimiters([](Limiters& l){ l.nuMax = 0; })); });
    expectError("nuMax", [&]{
        Model(good, all, Closures(), withLimiters([](Limiters& l){ l.nuMax = std::nan(""); })); });
    SolveControls loose;
    loose.tolerance = 0.1;
    expectError("tolerance", [&]{ Model(good, all, Closures(), Limiters(), loose); });
    SolveControls endless;
    endless.maxIterations = 0;
    expectError("maxIterations", [&]{ Model(good, all, Closures(), Limiters(), endless); });
    const Model model(good, all);
    expectError("phi", [&]{ model.evaluate(1.0, 1, 0); });
    expectError("phi", [&]{ model.evaluate(-0.1, 1, 0); });
    expectError("phi", [&]{ model.evaluate(std::nan(""), 1, 0); });
    expectError("shearRate", [&]{ model.evaluate(0.5, -1, 0); });
    expectError("shearRate", [&]{ model.evaluate(0.5, std::numeric_limits<double>::infinity(), 0); });
    expectError("divU", [&]{ model.evaluate(0.5, 1, std::nan("")); });

    // The message spells value and range (MODEL.md / the Python reference's words)
    try
    {
        Model(withMaterial([](Material& m){ m.e = 1.5; }), all);
    }
    catch (const InputError& error)
    {
        check
        (
            std::string(error.what()) == "e = 1.5 is out of range; admissible: 0 < e < 1"
         && error.value() == 1.5,
            std::string("InputError message: ") + error.what()
        );
    }
    // compliance off needs no stiffness; kn or E alone are both fine
    Material rigid = good;
    rigid.kn = std::nan("");
    check
    (
        Model(rigid, Effects::parse("friction+correlation")).contactDuration() == 0,
        "compliance off: no stiffness needed, tauc = 0"
    );
    Material byModulus = rigid;
    byModulus.youngsModulus = 4e5/constants::pi;
    check
    (
        relativeDifference(Model(byModulus, all).contactStiffness(), 1e5) < 1e-15,
        "E alone: kn = (pi/4) E sigma"
    );
    check(Effects::parse(" none ").str() == "none" && Effects::parse("").str() == "all", "effects all/none/empty");
    check
    (
        Effects::parse("compliance+friction").str() == "friction+compliance",
        "effects spelled in MODEL.md's order"
    );
}

} // End anonymous namespace


int main()
{
    testClosureValues();
    testCheck1();
    testCheck2();
    testCheck3();
    testCheck4();
    testCheck5();
    testCheck6();
    testPressureSlope();
    testLimiters();
    testRobustness();
    testErrors();
    std::printf("%d passed, %d failed\n", nPassed, nFailed);
    return nFailed == 0 ? 0 : 1;
}
