"""The files of a twoPhaseEulerFoam case with the compliantSpheres particle model that kinds share.

Phases, thermophysics, the particle model's `compliantSpheresCoeffs`, controls, schemes and
solvers (`write_common`); a kind's writer adds its geometry and initial fields
(kinds/homogeneous_shear/case.py) or, like fluidisedBed, writes a case of its own.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PyFoam.Basics.DataStructures import DictProxy

from ..model import Effects
from ..openfoam.foam_files import dimensions, write_dictionary
from .kinds.periodic_column import GAS_PRESSURE, GAS_TEMPERATURE
from .rheologies import rheology
from .schema import GAS_ENERGIES

if TYPE_CHECKING:
    from .schema import Numerics, Scene

LIBRARY = '"libcompliantSpheres.so"'
ALPHA_MAX = 0.65  # the particle phase's alphaMax (MULES bounds α by it)


def effect_words(effects: Effects) -> list[str]:
    """The `effects` word list of compliantSpheresCoeffs: the local ones (or none), then conduction if on."""
    words = list(effects.local().enabled()) or ["none"]
    return [*words, "conduction"] if effects.conduction else words


def model_coefficients(scene: Scene) -> dict[str, Any]:
    """The `compliantSpheresCoeffs` dictionary of a scene (keywords of the C++ model)."""
    m, options = scene.material, scene.model
    closures = options.selected_closures()
    coeffs: dict[str, Any] = {
        "sigma": m.sigma,
        "rhoP": m.rho_p,
        "e": m.e,
        "mu": m.mu,
        "beta0": m.beta0,
        "effects": effect_words(Effects.parse(options.effects)),
        "radialDistribution": closures.radial,
        "effectiveRestitution": closures.restitution,
        "rcpGap": options.rcp_gap,
        "phicGap": options.phic_gap,
        "nuMax": options.nu_max,
        "tolerance": options.tolerance,
        "maxIterations": options.max_iterations,
    }
    if m.kn is not None:
        coeffs["kn"] = m.kn
    if m.youngs_modulus is not None:
        coeffs["E"] = m.youngs_modulus
    if m.phic is not None:
        coeffs["phic"] = m.phic
    if options.closures:  # the preset's constants (its closures are written out by name)
        coeffs["closures"] = options.closures
    if options.closures or options.correlation or options.critical:  # else the C++ defaults, as before
        coeffs["correlationLength"] = closures.correlation
        coeffs["criticalVolumeFraction"] = closures.critical
    if options.closures or options.network:
        coeffs["networkStressRatio"] = closures.network
    if options.closures or options.onset:
        coeffs["networkOnset"] = closures.onset
    if options.full_pressure_gradient == "on":  # written only when on: other cases stay as they were
        coeffs["fullPressureGradient"] = "on"
    if options.pressure_flux != "secant":  # likewise: written only when not the default
        coeffs["pressureFlux"] = options.pressure_flux
    return coeffs


def mu_i_coefficients(scene: Scene) -> dict[str, Any]:
    """The `muICoeffs` dictionary of a scene (src/twoPhaseEuler/muIModel/muICoefficients.H): the
    grains' contact network (E, φc as the compliantSpheres reference evaluates them) and μ(I)'s constants."""
    c = scene.rheology_model().coefficients
    coeffs: dict[str, Any] = {
        "sigma": c.sigma,
        "rhoP": c.rho_p,
        "E": c.youngs_modulus,
        "phic": c.phic,
        "muS": c.mu_s,
        "deltaMu": c.delta_mu,
        "I0": c.i0,
        "nuMax": c.nu_max,
        "shearRateSmall": c.shear_rate_small,
    }
    if c.nu_min > 0:
        coeffs["nuMin"] = c.nu_min
    if scene.model.pressure_flux != "secant":
        coeffs["pressureFlux"] = scene.model.pressure_flux
    return coeffs


# The coefficients dictionary of each rheology (scenes/rheologies.py), by its name
RHEOLOGY_COEFFICIENTS = {"compliantSpheres": model_coefficients, "muI": mu_i_coefficients}


def phase_properties(scene: Scene) -> dict[str, Any]:
    """constant/phaseProperties: particles in the fluid, drag and virtual mass as Debian's fluidisedBed."""
    fluid = scene.fluid.phase
    return {
        "phases": ["particles", fluid],
        "particles": {
            "diameterModel": "constant",
            "constantCoeffs": {"d": scene.material.sigma},
            "alphaMax": ALPHA_MAX,
            "residualAlpha": 1e-6,
        },
        fluid: {"diameterModel": "constant", "constantCoeffs": {"d": 1}, "residualAlpha": 0},
        "blending": {"default": {"type": "none", "continuousPhase": fluid}},
        "sigma": [f"(particles and {fluid})", 0],
        "aspectRatio": [],
        "drag": [
            f"(particles in {fluid})",
            {"type": "GidaspowErgunWenYu", "residualRe": 1e-3, "swarmCorrection": {"type": "none"}},
        ],
        "virtualMass": [f"(particles in {fluid})", {"type": "constantCoefficient", "Cvm": 0.5}],
        "heatTransfer": [f"(particles in {fluid})", {"type": "RanzMarshall", "residualAlpha": 1e-3}],
        "lift": [],
        "wallLubrication": [],
        "turbulentDispersion": [],
        "pMin": 10000,
    }


# A liquid's compressibility ψ = 1/(R T) in OpenFOAM's perfectFluid: R = 3000 J/(kg K) as Debian's
# bubbleColumn tutorial's water (sound speed (R T)^½ ≈ 950 m/s at 300 K); it only keeps the closed
# box's pressure equation regular, like the gas's ψ.
LIQUID_GAS_CONSTANT = 3000.0


def thermophysical_properties(
    equation_of_state: tuple[str, dict[str, float]],
    viscosity: float,
    heat_capacity: float,
    molecular_weight: float = 100.0,
    energy: str = "sensibleInternalEnergy",
) -> dict[str, Any]:
    """A phase with the given equation of state (name, coefficients), constant transport and Cp."""
    equation, coefficients = equation_of_state
    return {
        "thermoType": {
            "type": "heRhoThermo",
            "mixture": "pureMixture",
            "transport": "const",
            "thermo": "hConst",
            "equationOfState": equation,
            "specie": "specie",
            "energy": energy,
        },
        "mixture": {
            "specie": {"molWeight": molecular_weight},
            "equationOfState": coefficients,
            "thermodynamics": {"Cp": heat_capacity, "Hf": 0},
            "transport": {"mu": viscosity, "Pr": 0.7},
        },
    }


def fluid_equation_of_state(density: float | None) -> tuple[str, dict[str, float]]:
    """The perfect gas, or (density given) a liquid of that density at GAS_PRESSURE and
    GAS_TEMPERATURE: perfectFluid's ρ = ρ0 + p/(R T) solved for ρ0."""
    if density is None:
        return "perfectGas", {}
    rho0 = density - GAS_PRESSURE / (LIQUID_GAS_CONSTANT * GAS_TEMPERATURE)
    return "perfectFluid", {"R": LIQUID_GAS_CONSTANT, "rho0": rho0}


def fluid_properties(scene: Scene) -> dict[str, Any]:
    """constant/thermophysicalProperties.<fluid>: the scene's gas or liquid, at 1e5 Pa and 300 K."""
    fluid = scene.fluid
    return thermophysical_properties(
        fluid_equation_of_state(fluid.density),
        fluid.viscosity,
        fluid.heat_capacity,
        fluid.molecular_weight,
        fluid.energy or GAS_ENERGIES[0],
    )


def time_step_controls(numerics: Numerics) -> dict[str, Any]:
    """controlDict's time-step entries: a fixed step, or (max_courant) OpenFOAM's adaptive one, capped
    at the step stability allows, with the written times hit exactly."""
    if not numerics.adaptive:
        return {"writeControl": "runTime", "adjustTimeStep": "no"}
    return {
        "writeControl": "adjustableRunTime",
        "adjustTimeStep": "yes",
        "maxCo": numerics.max_courant,
        "maxDeltaT": numerics.largest_step,
    }


def control_dict(scene: Scene) -> dict[str, Any]:
    """system/controlDict: the time step, full-precision output, our library loaded."""
    n = scene.numerics
    controls = time_step_controls(n)
    return {
        "application": "twoPhaseEulerFoam",
        "libs": [LIBRARY],
        "startFrom": "latestTime",
        "startTime": 0,
        "stopAt": "endTime",
        "endTime": n.end_time,
        "deltaT": n.delta_t,
        "writeControl": controls.pop("writeControl"),
        "writeInterval": n.write_interval or n.end_time,
        "purgeWrite": 0,
        "writeFormat": "ascii",
        "writePrecision": 17,
        "writeCompression": "off",
        "timeFormat": "general",
        "timePrecision": 10,
        "runTimeModifiable": "off",
        **controls,
    }


def fv_schemes(conduction: bool = False) -> dict[str, Any]:
    """system/fvSchemes: second order in space, Euler in time (as Debian's fluidisedBed); with the
    conduction effect, T's advection (upwind: T stays >= 0) and its Laplacian by name."""
    schemes = {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": "Gauss linear"},
        "divSchemes": DictProxy_from(
            [
                ("default", "Gauss linear"),
                ('"div\\(phi,alpha.*\\)"', "Gauss vanLeer"),
                ('"div\\(phir,alpha.*\\)"', "Gauss vanLeer"),
                ('"div\\(alphaRhoPhi.*,U.*\\)"', "Gauss limitedLinearV 1"),
                ('"div\\(phi.*,U.*\\)"', "Gauss limitedLinearV 1"),
                ('"div\\(alphaRhoPhi.*,(h|e).*\\)"', "Gauss limitedLinear 1"),
                ('"div\\(alphaRhoPhi.*,K.*\\)"', "Gauss limitedLinear 1"),
                ('"div\\(alphaPhi.*,p\\)"', "Gauss limitedLinear 1"),
            ]
        ),
        "laplacianSchemes": {"default": "Gauss linear uncorrected", "bounded": "Gauss linear uncorrected"},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": "uncorrected", "bounded": "uncorrected"},
    }
    if conduction:  # the names compliantSpheresModel::correctTemperature gives its terms
        schemes["divSchemes"]["div(alphaRhoPhi,Theta)"] = "Gauss upwind"
        schemes["laplacianSchemes"]["laplacian(kappa,Theta)"] = "Gauss linear uncorrected"
    return schemes


def DictProxy_from(items: list[tuple[str, Any]]) -> DictProxy:
    """An ordered dictionary for PyFoam (regex keys are matched in order by OpenFOAM)."""
    proxy = DictProxy()
    for key, value in items:
        proxy[key] = value
    return proxy


def outer_correctors(numerics: Numerics) -> dict[str, Any]:
    """PIMPLE's outer correctors: the stock 3 (the model corrected after the last only), or the
    scene's `outer_correctors`, each re-evaluating the particle model (turbOnFinalIterOnly false)."""
    if numerics.outer_correctors is None:
        return {"nOuterCorrectors": 3}
    return {"nOuterCorrectors": numerics.outer_correctors, "turbOnFinalIterOnly": "false"}


ALPHA_MAX_ITERATIONS = 1000  # a cap only: 1-D columns need 6–13, the collapse's mesh more


def momentum_form(numerics: Numerics) -> dict[str, Any]:
    """PIMPLE's momentum form: nothing for the cell form (twoPhaseEulerFoam's pU, its default), or
    faceMomentum yes (its pUf) for the scene's `momentum = "face"`."""
    return {"faceMomentum": "yes"} if numerics.momentum == "face" else {}


def fv_solution(numerics: Numerics, max_iterations: int = 50) -> dict[str, Any]:
    """system/fvSolution: capped iterations (uniform fields stall at round-off), pRef for the closed box."""
    smooth = {"solver": "smoothSolver", "smoother": "symGaussSeidel", "relTol": 0, "maxIter": max_iterations}
    return {
        "solvers": DictProxy_from(
            [
                (
                    '"alpha.*"',
                    {
                        # The implicit phase-pressure correction of α is symmetric (ddt + laplacian):
                        # conjugate gradients solve it to round-off, where a smoother capped at
                        # max_iterations left residuals that the particle volume lost or gained
                        # (1e-7..2e-6 a run at glass's stiffness; docs/hard-cases.md section 5a)
                        "solver": "PCG",
                        "preconditioner": "DIC",
                        "relTol": 0,
                        "maxIter": ALPHA_MAX_ITERATIONS,
                        "nAlphaCorr": 1,
                        "nAlphaSubCycles": 2,
                        "smoothLimiter": 0.1,
                        "implicitPhasePressure": "yes",
                        "tolerance": 1e-14,
                        "minIter": 1,
                    },
                ),
                (
                    "p_rgh",
                    {
                        "solver": "GAMG",
                        "smoother": "DIC",
                        "tolerance": 1e-10,
                        "relTol": 0,
                        "maxIter": max_iterations,
                    },
                ),
                (
                    "p_rghFinal",
                    {
                        "solver": "GAMG",
                        "smoother": "DIC",
                        "tolerance": 1e-10,
                        "relTol": 0,
                        "maxIter": max_iterations,
                    },
                ),
                ('"U.*"', {**smooth, "tolerance": 1e-12, "minIter": 0}),
                ('"(h|e).*"', {**smooth, "tolerance": 1e-8, "minIter": 1}),
                ('"(k|epsilon|Theta).*"', {**smooth, "tolerance": 1e-8, "minIter": 1}),
            ]
        ),
        "PIMPLE": {
            **outer_correctors(numerics),
            **momentum_form(numerics),
            "nCorrectors": 1,
            "nNonOrthogonalCorrectors": 0,
            "pRefCell": 0,
            "pRefValue": 1e5,
        },
        "relaxationFactors": {"equations": {'".*"': 1}},
    }


def decompose_par_dict(
    ranks: int, method: str = "simple", cells: tuple[int, int, int] | None = None
) -> dict[str, Any]:
    """system/decomposeParDict: `method` (simple, hierarchical) with the split n = (nx ny nz) that fits
    the mesh's cells (decomposition_split); without them, slabs across the gap (y)."""
    n = decomposition_split(ranks, cells) if cells is not None else (1, ranks, 1)
    coeffs: dict[str, Any] = {"n": f"({n[0]} {n[1]} {n[2]})", "delta": 0.001}
    if method == "hierarchical":
        coeffs["order"] = "xyz"
    return {"numberOfSubdomains": ranks, "method": method, "coeffs": coeffs}


def decomposition_split(ranks: int, cells: tuple[int, int, int]) -> tuple[int, int, int]:
    """The n = (nx ny nz) with nx·ny·nz = ranks for a mesh of cells (cx, cy, cz).

    Each direction is cut at most once per cell (n_i <= c_i, so that no subdomain is empty), and among
    those splits the one with the fewest faces between subdomains, (nx − 1)·cy·cz + (ny − 1)·cx·cz +
    (nz − 1)·cx·cy, is taken: the least MPI traffic a step. Ties go to cuts across y (slabs across the
    gap, the only split before issue 34), then z. No split fits (ranks above the cells): slabs across y.
    """
    cx, cy, cz = cells
    best: tuple[int, int, int] | None = None
    best_key: tuple[int, int, int] | None = None
    for nx in range(1, ranks + 1):
        for ny in range(1, ranks // nx + 1):
            nz, left = divmod(ranks, nx * ny)
            if left or nx > cx or ny > cy or nz > cz:
                continue
            faces = (nx - 1) * cy * cz + (ny - 1) * cx * cz + (nz - 1) * cx * cy
            key = (faces, -ny, -nz)
            if best_key is None or key < best_key:
                best, best_key = (nx, ny, nz), key
    return best or (1, ranks, 1)


BLOCK = re.compile(r"hex\s*\(([\d\s]+)\)\s*\(\s*(\d+)\s+(\d+)\s+(\d+)\s*\)")


def mesh_cells(case: Path) -> tuple[int, int, int] | None:
    """The cells (x, y, z) of a one-block system/blockMeshDict, which every kind writes before the common
    files; None for several blocks (their extent in cells is not the sum of theirs)."""
    path = Path(case) / "system" / "blockMeshDict"
    blocks = BLOCK.findall(path.read_text()) if path.is_file() else []
    if len(blocks) != 1:
        return None
    return int(blocks[0][1]), int(blocks[0][2]), int(blocks[0][3])


def write_common(
    scene: Scene, case: Path, gravity: tuple[float, float, float], wall_slip_alpha_max: float | None = None
) -> None:
    """constant/ and system/ files shared by every scene kind; with `wall_slip_alpha_max`, also the
    `kineticTheoryCoeffs { alphaMax }` entry Debian's JohnsonJacksonParticleSlip reads beside ours."""
    constant, system = case / "constant", case / "system"
    write_dictionary(
        constant / "g",
        {"dimensions": dimensions(length=1, time=-2), "value": f"({gravity[0]} {gravity[1]} {gravity[2]})"},
        foam_class="uniformDimensionedVectorField",
    )
    write_dictionary(constant / "phaseProperties", phase_properties(scene))
    write_dictionary(
        constant / "thermophysicalProperties.particles",
        thermophysical_properties(("rhoConst", {"rho": scene.material.rho_p}), 0.0, 6000.0),
    )
    fluid = scene.fluid.phase
    write_dictionary(constant / f"thermophysicalProperties.{fluid}", fluid_properties(scene))
    write_dictionary(constant / f"turbulenceProperties.{fluid}", {"simulationType": "laminar"})
    ras_model = rheology(scene.model.rheology).ras_model
    ras: dict[str, Any] = {
        "RASModel": ras_model,
        "turbulence": "on",
        "printCoeffs": "on",
        f"{ras_model}Coeffs": RHEOLOGY_COEFFICIENTS[scene.model.rheology](scene),
    }
    if wall_slip_alpha_max is not None:
        ras["kineticTheoryCoeffs"] = {"alphaMax": wall_slip_alpha_max}
    write_dictionary(constant / "turbulenceProperties.particles", {"simulationType": "RAS", "RAS": ras})
    write_dictionary(system / "controlDict", control_dict(scene))
    write_dictionary(system / "fvSchemes", fv_schemes(Effects.parse(scene.model.effects).conduction))
    write_dictionary(system / "fvSolution", fv_solution(scene.numerics))
    parallel = scene.parallel
    split = decompose_par_dict(parallel.ranks, parallel.decomposition, mesh_cells(case))
    write_dictionary(system / "decomposeParDict", split)
