"""libcompliantSpheres.so in Debian's own /usr/bin/twoPhaseEulerFoam.

The real solver runs the real library on a 1 x 20-cell plane Couette flow of particles in
air (tests/cases/couette: periodic along the flow, walls 20 sigma apart, no gravity,
uniform phi, started from the steady linear profile). In simple shear the local theory
has closed forms (MODEL.md "The local T solve", "Stresses and dissipation"): the fields
the model writes are checked against them, written out here from MODEL.md independently
of both the C++ core and the Python reference. Bad compliantSpheresCoeffs must stop the
solver with a FatalIOError that names the keyword.

Needs ./Allwmake (./Alltest runs it first).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import pytest
from cross_helpers import FIELD_TOLERANCE
from foam_helpers import (
    add_entry,
    all_finite,
    copy_case,
    latest_time,
    read_internal_field,
    run,
    set_entry,
)

from compliant_spheres.model import (
    CORRELATION_MODELS,
    NETWORK_MODELS,
    PRESET_NAMES,
    PRESETS,
    RADIAL_MODELS,
    Closures,
    CompliantSpheres,
    Material,
)

CELLS = 20
WALL_SPEED = 0.2  # m/s, the top wall (tests/cases/couette/0/U.*)
GAP = 0.02  # m, between the walls
SHEAR_RATE = WALL_SPEED / GAP  # u' = 10 1/s
TIME_STEPS = 20  # endTime / deltaT of the case
RELATIVE_TOLERANCE = FIELD_TOLERANCE  # fields vs the reference at the nominal state (cross_helpers.py)

# compliantSpheresCoeffs of the case (constant/turbulenceProperties.particles)
SIGMA = 1e-3  # the phase's diameter, the default of sigma
RHO_P = 2500.0  # the phase's density, the default of rhoP
RESTITUTION = 0.7
FRICTION = 0.5
STIFFNESS = 1e3  # kn, N/m
FULL_MODEL = "(pairDistribution friction correlation compliance contactNetwork)"
RIGID_MODEL = "(pairDistribution friction correlation)"


# --------------------------------------------------------------------------------------
# MODEL.md in simple shear (div u = 0), e = 0.7, mu = 0.5, beta0 = 0
# --------------------------------------------------------------------------------------


def effective_restitution(e: float, mu: float, beta0: float = 0.0) -> float:
    """MODEL.md "Closures", JenkinsZhang2002, full form."""
    mu0 = 3.5 * mu * (1 + e) / (1 + beta0)
    a_t = 1 - (2 / math.pi) * math.atan(mu0)
    a1 = (mu / mu0) * (math.pi * mu0 * a_t + 2 * mu0**2 / (1 + mu0**2) * (1 - 2 * mu / mu0))
    a2 = 2.5 * (mu / mu0) * ((math.pi / 2) * mu0 * a_t + (mu0**2 - mu0**4) / (1 + mu0**2) ** 2)
    b1 = mu**2 / (1 + mu0**2)
    b2 = 0.5 * (mu / mu0) * ((math.pi / 2) * mu0 * a_t + mu0**2 / (1 + mu0**2))
    return e - (a1 - a2 * b1 / b2) / 2


@dataclass(frozen=True)
class SimpleShear:
    T: float
    p: float
    nu: float
    pPrime: float
    L: float
    regime: int


def simple_shear(phi: float, compliance: bool, nu_max: float = 1e3, shear: float = SHEAR_RATE) -> SimpleShear:
    """The state of MODEL.md's full model (or without compliance/contactNetwork) at phi, u'."""
    e, mu, sigma, rho_p = RESTITUTION, FRICTION, SIGMA, RHO_P
    eps = effective_restitution(e, mu)
    assert abs(eps - 0.446085) < 5e-7  # MODEL.md's value
    j = (1 + e) / 2 + math.pi * (1 + e) ** 2 * (3 * e - 1) / (96 - 24 * (1 - e) ** 2 - 20 * (1 - e**2))
    phic = 0.587  # phic(mu = 0.5), MODEL.md's table
    a = 2 * j / (15 * (1 - eps**2))
    phi_b = min(phi, 0.64 - 1e-4)  # rcpGap default
    b = 1 + (26 / 15) * (1 - eps) * (phi_b - 0.49) / (0.64 - phi_b) if phi_b > 0.49 else 1.0
    temperature = a * b * (sigma * shear) ** 2  # T = A B (sigma u')^2
    x = math.sqrt(temperature)
    youngs = 4 * STIFFNESS / (math.pi * sigma)
    tauc = sigma / 5 * math.sqrt(rho_p / youngs) if compliance else 0.0
    pressure_factor = rho_p * (1 + eps) * math.sqrt(math.pi) / 12 * sigma

    if phi >= phic and compliance:  # jammed, with the contact network
        elastic = math.pi / 8 * youngs * (phi - phic)
        eta = 4 * j / (5 * math.sqrt(math.pi) * (1 + eps)) * sigma * shear / x
        p = pressure_factor * phic * x / tauc + elastic
        s = j / 15 * rho_p * phic * sigma**2 * shear / tauc + eta * elastic
        nu = s / (rho_p * phi * shear)
        p_prime = math.pi / 8 * youngs
        regime = 1
    else:  # collisional; rigid spheres have g0, g0' limited at phic - phicGap
        phi_g = min(phi, phic - 1e-3) if not compliance else phi
        g0 = 0.85 / (phic - phi_g)
        g0_prime = 0.85 / (phic - phi_g) ** 2
        g = phi * g0
        omega = 24 * g * x / (math.sqrt(math.pi) * sigma)
        f = omega / (1 + omega * tauc)
        p = pressure_factor * phi * x * f
        nu = j / 15 * sigma**2 * f
        k = 24 * x / (math.sqrt(math.pi) * sigma)
        p_prime = pressure_factor * x * (f + phi * k * (g0 + phi * g0_prime) / (1 + omega * tauc) ** 2)
        regime = 0
    return SimpleShear(temperature, p, min(nu, nu_max), p_prime, b * sigma, regime)


# --------------------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------------------


def particle_coefficients(case: Path) -> Path:
    return case / "constant" / "turbulenceProperties.particles"


def set_volume_fraction(case: Path, phi: float) -> None:
    for name, value in (("alpha.particles", phi), ("alpha.air", 1 - phi)):
        path = case / "0" / name
        path.write_text(re.sub(r"uniform [0-9.eE+-]+;", f"uniform {value!r};", path.read_text()))


def couette(tmp_path: Path, foam_env: dict[str, str], phi: float = 0.5) -> Path:
    """A meshed copy of the Couette case at volume fraction phi."""
    case = copy_case("couette", tmp_path)
    set_volume_fraction(case, phi)
    mesh = run(["blockMesh"], case, foam_env)
    assert mesh.returncode == 0, mesh.describe()
    return case


@pytest.fixture(scope="session")
def library(project_root: Path, foam_env: dict[str, str]) -> Path:
    path = Path(foam_env["FOAM_USER_LIBBIN"]) / "libcompliantSpheres.so"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run ./Allwmake")
    return path


# --------------------------------------------------------------------------------------
# The library
# --------------------------------------------------------------------------------------


def test_library_resolves_every_symbol(tmp_path: Path, library: Path, foam_env: dict[str, str]) -> None:
    linked = run(["ldd", "-r", str(library)], tmp_path, foam_env)
    assert linked.returncode == 0, linked.describe()
    assert "undefined symbol" not in linked.output, linked.output
    # ... against Debian's libraries (the selection table lives in this one)
    debian_library = r"libphaseCompressibleTurbulenceModels\.so => (/usr)?/lib/"
    assert re.search(debian_library, linked.stdout), linked.stdout


def test_solver_selects_the_model(tmp_path: Path, foam_env: dict[str, str], library: Path) -> None:
    case = couette(tmp_path, foam_env)
    set_entry(case / "system" / "controlDict", "endTime", "0.002")
    solver = run(["/usr/bin/twoPhaseEulerFoam"], case, foam_env)
    assert solver.returncode == 0, solver.describe()
    assert "Selecting RAS turbulence model compliantSpheres" in solver.stdout
    assert "compliantSpheres: phase particles, sigma 0.001, rhoP 2500" in solver.stdout


@pytest.mark.parametrize("with_library", [True, False], ids=["library", "no-library"])
def test_unknown_model_name_lists_valid_types(
    tmp_path: Path, foam_env: dict[str, str], library: Path, with_library: bool
) -> None:
    case = couette(tmp_path, foam_env)
    set_entry(particle_coefficients(case), "RASModel", "noSuchModel")
    if not with_library:
        set_entry(case / "system" / "controlDict", "libs", None)
    solver = run(["/usr/bin/twoPhaseEulerFoam"], case, foam_env)
    assert solver.returncode != 0, solver.describe()
    assert "Unknown RASModel type noSuchModel" in solver.stderr, solver.describe()
    valid = re.search(r"Valid RASModel types :\s*\d+\s*\(([^)]*)\)", solver.stderr)
    assert valid, solver.describe()
    types = valid.group(1).split()
    assert "kineticTheory" in types  # Debian's own list ...
    assert ("compliantSpheres" in types) == with_library  # ... which the library extends


# --------------------------------------------------------------------------------------
# Plane Couette flow: the fields against MODEL.md's simple-shear values
# --------------------------------------------------------------------------------------

SCENARIOS = {
    # name: (phi, compliance, extra coefficient entries, expected counts)
    "collisional": (0.5, True, {}, dict(jammed=0, rigidLimited=0, nuCapped=0)),
    "jammed": (0.6, True, {}, dict(jammed=CELLS, rigidLimited=0, nuCapped=0)),
    "rigid-limited": (0.6, False, {}, dict(jammed=0, rigidLimited=CELLS, nuCapped=0)),
    "nu-capped": (0.5, True, {"nuMax": "1e-5"}, dict(jammed=0, rigidLimited=0, nuCapped=CELLS)),
}


@pytest.mark.parametrize("scenario", list(SCENARIOS))
def test_couette_fields_match_simple_shear(
    tmp_path: Path, foam_env: dict[str, str], library: Path, scenario: str
) -> None:
    phi, compliance, extra, counts = SCENARIOS[scenario]
    case = couette(tmp_path, foam_env, phi)
    coefficients = particle_coefficients(case)
    if not compliance:
        set_entry(coefficients, "effects", RIGID_MODEL)
        set_entry(coefficients, "kn", None)
    for keyword, value in extra.items():
        set_entry(coefficients, keyword, value)

    solver = run(["/usr/bin/twoPhaseEulerFoam"], case, foam_env)
    assert solver.returncode == 0, solver.describe()

    # One line of limiter counts at construction and after every time step
    count_lines = re.findall(
        r"^compliantSpheres: cells (\d+), jammed (\d+), rcpLimited (\d+), "
        r"rigidLimited (\d+), nuCapped (\d+), maxIterations (\d+)$",
        solver.stdout,
        re.MULTILINE,
    )
    assert len(count_lines) == TIME_STEPS + 1, solver.describe()
    for line in count_lines:
        cells, jammed, rcp, rigid, capped, _ = (int(v) for v in line)
        assert (cells, jammed, rcp, rigid, capped) == (
            CELLS,
            counts["jammed"],
            0,
            counts["rigidLimited"],
            counts["nuCapped"],
        ), line

    nu_max = float(extra.get("nuMax", 1e3))
    expected = simple_shear(phi, compliance, nu_max)
    written = latest_time(case)

    def field(name: str) -> list:
        values = read_internal_field(written / name, CELLS)
        assert all_finite(values), f"{name}: {values}"
        return values

    # The flow stays the steady linear profile (uniform phi, so uniform nu)
    for phase in ("particles", "air"):
        for cell, u in enumerate(field(f"U.{phase}")):
            linear = WALL_SPEED * (cell + 0.5) / CELLS
            assert u[0] == pytest.approx(linear, rel=RELATIVE_TOLERANCE), (phase, cell, u)
            assert abs(u[1]) < 1e-9 * WALL_SPEED and abs(u[2]) < 1e-9 * WALL_SPEED, (phase, cell, u)

    checks = {
        "Theta.particles": expected.T,  # T = A B (sigma u')^2
        "pParticle.particles": expected.p,
        "nut.particles": expected.nu,
        "pPrime.particles": expected.pPrime,
        "correlationLength.particles": expected.L,
        "regime.particles": expected.regime,
    }
    for name, value in checks.items():
        for cell, got in enumerate(field(name)):
            assert got == pytest.approx(value, rel=RELATIVE_TOLERANCE), (name, cell, got, value)
    for cell, alpha in enumerate(field("alpha.particles")):
        assert alpha == pytest.approx(phi, rel=1e-9), (cell, alpha)


def write_velocity(case: Path, phase: str, velocities: list[float]) -> None:
    """Replace the internal field of 0/U.<phase> by (u 0 0) per cell."""
    path = case / "0" / f"U.{phase}"
    cells = "\n".join(f"({u!r} 0 0)" for u in velocities)
    text = re.sub(
        r"internalField\s+nonuniform List<vector>\s*\d+\s*\(.*?\)\s*;",
        lambda _: f"internalField   nonuniform List<vector>\n{len(velocities)}\n(\n{cells}\n)\n;",
        path.read_text(),
        count=1,
        flags=re.DOTALL,
    )
    path.write_text(text)


def test_couette_perturbation_decays_at_the_rate_of_the_stress(
    tmp_path: Path, foam_env: dict[str, str], library: Path
) -> None:
    """The stress magnitude: a small sine perturbation of the linear profile decays as
    exp(-D (pi/H)^2 t), D = d(nu u')/du' at fixed phi (momentum per unit mass of particles:
    d/dt u = d/dy (s/(rhoP phi)), s = rhoP phi nu u'). A stress without the factor alpha
    (as OpenFOAM's kineticTheory, whose nut includes alpha) would halve the rate; nu without
    its dependence on u' (a constant nu) would make it 0.50 times as large.
    The air is made inviscid so that the drag on the particles stays negligible."""
    phi, duration = 0.5, 0.3
    case = couette(tmp_path, foam_env, phi)
    set_entry(case / "system" / "controlDict", "endTime", repr(duration))
    set_entry(case / "system" / "controlDict", "writeInterval", repr(duration))
    set_entry(case / "constant" / "thermophysicalProperties.air", "mu", "1e-12")

    amplitude = 0.01 * WALL_SPEED
    centres = [(cell + 0.5) / CELLS for cell in range(CELLS)]  # y/H
    mode = [math.sin(math.pi * y) for y in centres]
    for phase in ("particles", "air"):
        write_velocity(
            case, phase, [WALL_SPEED * y + amplitude * m for y, m in zip(centres, mode, strict=True)]
        )

    solver = run(["/usr/bin/twoPhaseEulerFoam"], case, foam_env)
    assert solver.returncode == 0, solver.describe()
    velocities = read_internal_field(latest_time(case) / "U.particles", CELLS)
    deviation = [u[0] - WALL_SPEED * y for u, y in zip(velocities, centres, strict=True)]
    final_amplitude = sum(d * m for d, m in zip(deviation, mode, strict=True)) / sum(m * m for m in mode)

    def stress_per_mass(shear: float) -> float:  # s/(rhoP phi) = nu u'
        return simple_shear(phi, True, shear=shear).nu * shear

    step = 1e-4 * SHEAR_RATE
    tangent = (stress_per_mass(SHEAR_RATE + step) - stress_per_mass(SHEAR_RATE - step)) / (2 * step)
    expected_rate = tangent * (math.pi / GAP) ** 2
    rate = -math.log(final_amplitude / amplitude) / duration
    # Discretisation, measured: -0.9 % at dt = 1e-3 (-0.5 % at dt = 2.5e-4): 20 cells
    # (discrete Laplacian -0.2 %, nu from cell-averaged gradients about -0.5 %) and
    # twoPhaseEulerFoam's semi-implicit velocity update.
    assert rate == pytest.approx(expected_rate, rel=0.02), (rate, expected_rate)


def test_parallel_run_matches(tmp_path: Path, foam_env: dict[str, str], library: Path) -> None:
    """Two processors (processor patches, reduced counts) give the serial fields."""
    case = couette(tmp_path, foam_env)
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 2 1); }\n"
    )
    decomposed = run(["decomposePar"], case, foam_env)
    assert decomposed.returncode == 0, decomposed.describe()
    mpirun = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"]
    solver = run([*mpirun, "/usr/bin/twoPhaseEulerFoam", "-parallel"], case, foam_env)
    assert solver.returncode == 0, solver.describe()
    counts = re.findall(r"^compliantSpheres: cells (\d+), jammed", solver.stdout, re.MULTILINE)
    assert counts == [str(CELLS)] * (TIME_STEPS + 1), solver.describe()
    reconstructed = run(["reconstructPar", "-latestTime"], case, foam_env)
    assert reconstructed.returncode == 0, reconstructed.describe()
    expected = simple_shear(0.5, True)
    for cell, temperature in enumerate(read_internal_field(latest_time(case) / "Theta.particles", CELLS)):
        assert temperature == pytest.approx(expected.T, rel=RELATIVE_TOLERANCE), (cell, temperature)


# --------------------------------------------------------------------------------------
# Bad compliantSpheresCoeffs: a FatalIOError naming the keyword
# --------------------------------------------------------------------------------------

# name: (edits of compliantSpheresCoeffs as keyword -> value (None: remove; "+keyword": add),
#        the message on stderr, or a tuple of its admissible spellings)
BAD_COEFFICIENTS = {
    "missing-e": ({"e": None}, "missing keyword e "),
    "e-above-one": ({"e": "1.5"}, "e = 1.5 is out of range; admissible: 0 < e < 1"),
    "negative-mu": ({"mu": "-1"}, "mu = -1 is out of range; admissible: mu >= 0"),
    "missing-kn-with-compliance": (
        {"kn": None},
        "missing keyword kn: kn = nan is out of range; admissible: kn > 0 [N/m] (or E > 0 [Pa])",
    ),
    "phic-above-range": ({"+phic": "0.7"}, "phic = 0.7 is out of range; admissible: 0.49 < phic < 0.64"),
    "unknown-effect": (
        {"effects": "(friction frobnication)"},
        "(unknown effect 'frobnication')",
    ),
    "contactNetwork-without-compliance": (
        {"effects": "(contactNetwork)", "kn": None},
        "effects = 'contactNetwork' is out of range; admissible: contactNetwork only together with"
        " compliance",
    ),
    "unknown-radial-distribution": (
        {"radialDistribution": "CarnahanStarling"},
        "radialDistribution = 'CarnahanStarling' is out of range; admissible: " + " or ".join(RADIAL_MODELS),
    ),
    "unknown-preset": (
        {"+closures": "calibrate"},
        "closures = 'calibrate' is out of range; admissible: " + " or ".join(PRESET_NAMES),
    ),
    "unknown-correlation-length": (
        {"+correlationLength": "Jenkins2007"},
        "correlationLength = 'Jenkins2007' is out of range; admissible: " + " or ".join(CORRELATION_MODELS),
    ),
    "unknown-network-stress-ratio": (
        {"+networkStressRatio": "Coulomb"},
        "networkStressRatio = 'Coulomb' is out of range; admissible: " + " or ".join(NETWORK_MODELS),
    ),
    "unknown-effective-restitution": (
        {"effectiveRestitution": "Walton"},
        "effectiveRestitution = 'Walton' is out of range",
    ),
    "zero-nuMax": ({"nuMax": "0"}, "nuMax = 0 is out of range; admissible: nuMax > 0"),
    "kn-and-E": ({"+E": "1e9"}, "E = 1e+09 is out of range; admissible: give kn or E, not both (kn = "),
    "misspelt-keyword": ({"+nuMAx": "10"}, "unknown keyword nuMAx"),
    # (either spelling: the core's formatNumber currently writes 2600 as 2.6e+03)
    "rhoP-not-the-phase-density": (
        {"+rhoP": "2600"},
        ("rhoP = 2600 is out of range", "rhoP = 2.6e+03 is out of range"),
    ),
    "fractional-maxIterations": ({"+maxIterations": "2.5"}, "maxIterations = 2.5 is out of range"),
    "empty-effects": ({"effects": "()"}, "effects = () is out of range"),
}


@pytest.mark.parametrize("name", list(BAD_COEFFICIENTS))
def test_bad_coefficient_is_a_fatal_io_error(
    tmp_path: Path, foam_env: dict[str, str], library: Path, name: str
) -> None:
    edits, message = BAD_COEFFICIENTS[name]
    case = couette(tmp_path, foam_env)
    coefficients = particle_coefficients(case)
    for keyword, value in edits.items():
        if keyword.startswith("+"):
            add_entry(coefficients, "mu", keyword[1:], value)
        else:
            set_entry(coefficients, keyword, value)

    solver = run(["/usr/bin/twoPhaseEulerFoam"], case, foam_env)
    assert solver.returncode != 0, solver.describe()
    assert "FOAM FATAL IO ERROR" in solver.stderr, solver.describe()
    spellings = (message,) if isinstance(message, str) else message
    assert any(spelling in solver.stderr for spelling in spellings), solver.describe()
    assert not list(case.glob("0.0*")), "the solver wrote time steps before stopping"


def test_missing_coefficient_dictionary_is_a_fatal_io_error(
    tmp_path: Path, foam_env: dict[str, str], library: Path
) -> None:
    case = couette(tmp_path, foam_env)
    coefficients = particle_coefficients(case)
    text = coefficients.read_text()
    coefficients.write_text(text.replace("compliantSpheresCoeffs", "compliantSpheresCoefficients"))
    solver = run(["/usr/bin/twoPhaseEulerFoam"], case, foam_env)
    assert solver.returncode != 0, solver.describe()
    assert "FOAM FATAL IO ERROR" in solver.stderr, solver.describe()
    assert "missing dictionary compliantSpheresCoeffs" in solver.stderr, solver.describe()


# --------------------------------------------------------------------------------------
# The calibrated preset, selected by `closures calibrated;` in the real solver
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("phi", [0.5, 0.6], ids=["collisional", "jammed"])
def test_couette_with_calibrated_closures_matches_the_reference(
    tmp_path: Path, foam_env: dict[str, str], library: Path, phi: float
) -> None:
    case = couette(tmp_path, foam_env, phi)
    coefficients = particle_coefficients(case)
    for keyword in ("radialDistribution", "effectiveRestitution"):  # the case names them: the preset's
        set_entry(coefficients, keyword, None)
    add_entry(coefficients, "mu", "closures", "calibrated")
    solver = run(["/usr/bin/twoPhaseEulerFoam"], case, foam_env)
    assert solver.returncode == 0, solver.describe()
    preset = PRESETS["calibrated"]
    assert (
        f"correlationLength {preset.correlation}, criticalVolumeFraction {preset.critical}" in solver.stdout
    )
    assert f"radialDistribution {preset.radial}, effectiveRestitution {preset.restitution}" in solver.stdout
    assert f"networkStressRatio {preset.network}" in solver.stdout
    material = Material(sigma=SIGMA, rho_p=RHO_P, e=RESTITUTION, mu=FRICTION, kn=STIFFNESS)
    expected = CompliantSpheres(material, "all", Closures.of_preset("calibrated")).evaluate(phi, SHEAR_RATE)
    default = CompliantSpheres(material, "all").evaluate(phi, SHEAR_RATE)
    assert abs(float(expected.p) / float(default.p) - 1) > 0.1  # the preset changes the answer
    written = latest_time(case)
    checks = (
        ("Theta.particles", expected.T),
        ("pParticle.particles", expected.p),
        ("nut.particles", expected.nu),  # jammed: the network's own stress ratio μ_el p_el
    )
    for name, value in checks:
        for cell, got in enumerate(read_internal_field(written / name, CELLS)):
            assert got == pytest.approx(float(value), rel=RELATIVE_TOLERANCE), (name, cell, got, value)
