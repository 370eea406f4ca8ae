"""The fluidisedBed kind's one case writer: Debian's `laminar/fluidisedBed` example, either particle model.

The example (glass beads, σ = 300 µm, ρp = 2500 kg/m³, in air blown in at 0.25 m/s through a
0.15 m × 1 m column, half filled at α = 0.55) ships with `phasePressure` selected, its fields
partly gzipped in Debian's binary package, an `alpha.particles.orig` + `setFieldsDict` and no
Allrun. `prepare_fluidised_bed` copies it into a folder and selects either

- `kineticTheory` — Debian's stock kinetic theory with `equilibrium on` (its own coefficients), or
- `compliantSpheres` — our model (libs, `compliantSpheresCoeffs`, the divergence scheme its
  stress needs), with a given effects set and the same beads;

and writes 0/alpha.particles as Debian's setFields would from the example's setFieldsDict (so the
case needs no setFields step); `run_fluidised_bed` then runs blockMesh and the solver. Every edit
goes through PyFoam's ParsedParameterFile, so the rest of Debian's files stays as shipped.
`write_case` is the scene kind's writer (`generate`, `run`, the tutorial): the same, with the
scene's material, effects, mesh, numerics, inlet velocity and particle model ([flow]).

    case = prepare_fluidised_bed(Path("bed"), "compliantSpheres", effects="all", end_time=0.1)
    run_fluidised_bed(case, progress=True)
"""

from __future__ import annotations

import gzip
import shutil
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from PyFoam.Basics.DataStructures import Field
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from ....model import Effects
from ....openfoam.environment import foam_environment
from ....openfoam.foam_files import write_dictionary
from ....openfoam.run import RunRecord, run_case
from ...case_files import (
    LIBRARY,
    decompose_par_dict,
    mesh_cells,
    model_coefficients,
    momentum_form,
    outer_correctors,
    time_step_controls,
)
from .flow import PARTICLE_MODELS

if TYPE_CHECKING:
    from ...schema import Scene

# Debian's example, as its source package has it (./Allwmake extracts it into .openfoam/; see
# etc/openfoam-source-dirs): the same files as package openfoam-examples, which is not needed.
EXAMPLE_IN_TREE = "tutorials/multiphase/twoPhaseEulerFoam/laminar/fluidisedBed"

# The beads of the example: d from constant/phaseProperties, ρp from thermophysicalProperties,
# e from its kineticTheoryCoeffs (so both models dissipate with the same normal restitution).
# μ = 0.3 and E = 63 GPa (soda-lime glass) are ours: the stock models have no contact friction
# or stiffness.
DEFAULT_COEFFICIENTS: dict[str, Any] = {"e": 0.8, "mu": 0.3, "E": 6.3e10}

# The explicit part of our model's stress, fvc::div(alpha rho nu dev2(T(grad U)))
# (compliantSpheresModel.C divDevRhoReff); the example's divSchemes default is `none`.
STRESS_DIV_SCHEME = "div((alphaRhoNu.particles*dev2(T(grad(U.particles)))))"
# Debian's kineticTheory divDevRhoReff: the same stress with its bulk viscosity λ.
KINETIC_DIV_SCHEME = (
    "div((((thermo:rho.particles*nut.particles)*dev2(T(grad(U.particles))))"
    "+(((thermo:rho.particles*lambda.particles)*div(phi.particles))*I)))"
)


def example_path() -> Path:
    """Debian's fluidisedBed example in the OpenFOAM source tree that ./Allwmake fetches."""
    return Path(foam_environment()["WM_PROJECT_DIR"]) / EXAMPLE_IN_TREE


def _edit(path: Path, change) -> None:
    """Read one dictionary with PyFoam, apply change(content), write it back."""
    dictionary = ParsedParameterFile(str(path))
    change(dictionary.content)
    dictionary.writeFile()


def _copy_example(source: Path, case: Path) -> None:
    """Copy the example without its gzipped α (setFields' result on the stock 30 × 200 mesh)."""
    if not (source / "system" / "controlDict").is_file():
        raise FileNotFoundError(
            f"{source} is not the fluidisedBed example (./Allwmake extracts it from Debian's source "
            "package into .openfoam/)"
        )
    shutil.copytree(source, case, dirs_exist_ok=True)
    (case / "0" / "alpha.particles.gz").unlink(missing_ok=True)


def _unzip_all(case: Path) -> None:
    """Gunzip any remaining .gz file in place (Debian compresses some example files)."""
    for packed in case.rglob("*.gz"):
        packed.with_suffix("").write_bytes(gzip.decompress(packed.read_bytes()))
        packed.unlink()


def _select_kinetic_theory(case: Path) -> None:
    """Debian's kinetic theory, equilibrium on, as its own coefficients say.

    The laminar example's kineticTheoryCoeffs lack residualAlpha (it runs phasePressure);
    1e-4 is the value of Debian's RAS/fluidisedBed example, which runs kineticTheory.
    """

    def change(content: dict) -> None:
        content["RAS"]["RASModel"] = "kineticTheory"
        coeffs = content["RAS"]["kineticTheoryCoeffs"]
        coeffs["equilibrium"] = "on"
        if "residualAlpha" not in coeffs:
            coeffs["residualAlpha"] = 1e-4

    _edit(case / "constant" / "turbulenceProperties.particles", change)
    _edit(
        case / "system" / "fvSchemes",
        lambda c: c["divSchemes"].__setitem__(KINETIC_DIV_SCHEME, "Gauss linear"),
    )


def _select_compliant_spheres(case: Path, effects: Effects, coefficients: Mapping[str, Any]) -> None:
    """Our model with the beads' coefficients, the library loaded and its divergence scheme."""
    coeffs = {**DEFAULT_COEFFICIENTS, **coefficients}
    coeffs["effects"] = list(effects.enabled()) or ["none"]
    if not effects.compliance:
        coeffs.pop("E", None)  # rigid spheres: the model needs no stiffness
        coeffs.pop("kn", None)

    def change(content: dict) -> None:
        content["RAS"]["RASModel"] = "compliantSpheres"
        content["RAS"]["compliantSpheresCoeffs"] = coeffs

    _edit(case / "constant" / "turbulenceProperties.particles", change)
    _edit(
        case / "system" / "fvSchemes",
        lambda c: c["divSchemes"].__setitem__(STRESS_DIV_SCHEME, "Gauss linear"),
    )
    (case / "0" / "Theta.particles").unlink(missing_ok=True)  # our T is local: the model does not read it


def _set_controls(
    case: Path, end_time: float | None, delta_t: float | None, write_interval: float | None, libs: bool
) -> None:
    """controlDict: our library (if needed) and the optional time overrides."""

    def change(content: dict) -> None:
        if libs:
            content["libs"] = [LIBRARY]
        for key, value in (("endTime", end_time), ("deltaT", delta_t), ("writeInterval", write_interval)):
            if value is not None:
                content[key] = value

    _edit(case / "system" / "controlDict", change)


def _vector(text: str) -> np.ndarray:
    """`(x y z)` as PyFoam hands it over (a string) → floats."""
    return np.array([float(v) for v in str(text).strip("()").split()])


def block_geometry(case: Path) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """The example's single uniform block: lower and upper corners and the cells per direction."""
    mesh = ParsedParameterFile(str(case / "system" / "blockMeshDict"))
    vertices = np.array([_vector(v) for v in mesh["vertices"]])
    cells = [int(n) for n in str(mesh["blocks"][2]).strip("()").split()]
    return vertices.min(axis=0), vertices.max(axis=0), cells


def _check_overrides(
    end_time: float | None, delta_t: float | None, write_interval: float | None, cells: tuple[int, int] | None
) -> None:
    """The optional overrides' ranges, before anything is written."""
    for name, value in (("endTime", end_time), ("deltaT", delta_t), ("writeInterval", write_interval)):
        if value is not None and not value > 0:
            raise ValueError(f"{name} = {value!r} is out of range; admissible: > 0")
    if cells is not None:
        nx, ny = cells
        if not (int(nx) == nx and int(ny) == ny and nx >= 1 and ny >= 1):
            raise ValueError(f"cells = {cells!r} is out of range; admissible: two integers >= 1")


def set_cells(case: Path, cells: tuple[int, int]) -> None:
    """blockMeshDict: cells across (x) and up (y) of the single block (default 30 × 200)."""
    _check_overrides(None, None, None, cells)
    nx, ny = cells
    # blocks is [hex, [vertex labels], "(nx ny nz)", simpleGrading, "(1 1 1)"]
    _edit(case / "system" / "blockMeshDict", lambda c: c["blocks"].__setitem__(2, f"({int(nx)} {int(ny)} 1)"))


def write_initial_alpha(case: Path) -> None:
    """0/alpha.particles as Debian's setFields makes it: the setFieldsDict box's value in its cells.

    The block is uniform, so blockMesh's cell centres (x fastest, then y) are known; writing the
    field here lets `run_case` (blockMesh + solver) run the case without a setFields step.
    """
    low, high, (nx, ny, nz) = block_geometry(case)
    xs, ys, zs = (
        a + (np.arange(n) + 0.5) / n * (b - a) for a, b, n in zip(low, high, (nx, ny, nz), strict=True)
    )
    z, y, x = np.meshgrid(zs, ys, xs, indexing="ij")  # ravel: x fastest, then y, then z
    centres = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    settings = ParsedParameterFile(str(case / "system" / "setFieldsDict"))
    alpha = np.full(len(centres), _particle_value(settings["defaultFieldValues"]))
    regions = settings["regions"]
    for kind, region in zip(regions[::2], regions[1::2], strict=True):
        if kind != "boxToCell":
            raise ValueError(f"setFieldsDict region {kind!r} is not supported; admissible: boxToCell")
        lo, hi = (_vector(corner) for corner in region["box"])
        inside = np.all((centres >= lo) & (centres <= hi), axis=1)
        alpha[inside] = _particle_value(region["fieldValues"])
    field = ParsedParameterFile(str(case / "0" / "alpha.particles.orig"))
    field["internalField"] = Field(list(alpha), name="List<scalar>")
    field.writeFileAs(str(case / "0" / "alpha.particles"))


def _particle_value(entries: list) -> float:
    """The alpha.particles value in a setFields list `volScalarFieldValue name value ...`."""
    pairs = dict(zip(entries[1::3], entries[2::3], strict=True))
    return float(pairs["alpha.particles"])


def prepare_fluidised_bed(
    case: Path,
    particle_model: str,
    effects: str | Effects = "all",
    end_time: float | None = None,
    delta_t: float | None = None,
    write_interval: float | None = None,
    cells: tuple[int, int] | None = None,
    coefficients: Mapping[str, Any] | None = None,
    source: Path | None = None,
) -> Path:
    """Copy Debian's fluidisedBed into `case` with `particle_model` selected; return the case folder.

    effects and coefficients (compliantSpheresCoeffs entries overriding DEFAULT_COEFFICIENTS)
    apply to compliantSpheres only; end_time, delta_t, write_interval and cells override the
    example's 2 s, 2e-4 s, 0.01 s and 30 × 200 cells.
    """
    if particle_model not in PARTICLE_MODELS:
        raise ValueError(
            f"particle_model = {particle_model!r} is out of range; admissible: {', '.join(PARTICLE_MODELS)}"
        )
    effects = Effects.parse(effects)
    _check_overrides(end_time, delta_t, write_interval, cells)
    case = Path(case)
    _copy_example(Path(source) if source is not None else example_path(), case)
    _unzip_all(case)
    if particle_model == "kineticTheory":
        _select_kinetic_theory(case)
    else:
        _select_compliant_spheres(case, effects, coefficients or {})
    _set_controls(case, end_time, delta_t, write_interval, libs=particle_model == "compliantSpheres")
    if cells is not None:
        set_cells(case, cells)
    write_initial_alpha(case)
    return case


def end_time_of(case: Path) -> float:
    """The endTime of a case's controlDict."""
    return float(ParsedParameterFile(str(Path(case) / "system" / "controlDict"))["endTime"])


def run_fluidised_bed(case: Path, progress: bool = False) -> RunRecord:
    """blockMesh and twoPhaseEulerFoam in a prepared case (logs log.<step>)."""
    return run_case(Path(case), end_time_of(case), progress=progress)


EXAMPLE_SIGMA, EXAMPLE_RHO_P = 3e-4, 2500.0  # d in phaseProperties, rho in thermophysicalProperties


def validate(scene: Scene) -> None:
    """The beads and air are the example's (both models run with them): σ, ρp and [fluid] as shipped."""
    for key, value in (("sigma", EXAMPLE_SIGMA), ("rho_p", EXAMPLE_RHO_P)):
        if getattr(scene.material, key) != value:
            raise ValueError(
                f"material.{key} = {getattr(scene.material, key)!r} is out of range; admissible: {value!r} "
                "(the beads of Debian's example, which both particle models run with)"
            )
    if scene.fluid != type(scene.fluid)():
        raise ValueError(
            "[fluid] is out of range for fluidisedBed; admissible: none (the case keeps the example's air, "
            "constant/thermophysicalProperties.air)"
        )


def _set_inlet_velocity(case: Path, velocity: float) -> None:
    """0/U.air: the inlet's interstitial velocity (and the initial field) up the column; the file
    stays as shipped when the scene asks for the example's own velocity."""
    field = ParsedParameterFile(str(case / "0" / "U.air"))
    value = f"uniform (0 {velocity!r} 0)"
    wanted = [0.0, velocity, 0.0]
    entries = (field["internalField"], field["boundaryField"]["inlet"]["inletVelocity"])
    if all(_vector(str(entry).replace("uniform", "").strip()).tolist() == wanted for entry in entries):
        return
    field["internalField"] = value
    field["boundaryField"]["inlet"]["inletVelocity"] = value
    field["boundaryField"]["inlet"]["value"] = value
    field.writeFile()


def write_case(scene: Scene, case: Path) -> None:
    """The scene's case: Debian's example with [flow]'s particle model and inlet velocity, [mesh],
    [numerics] and (compliantSpheres) the scene's material, closures, limiters and effects."""
    n = scene.numerics
    coefficients = model_coefficients(scene)
    coefficients.pop("effects")  # prepare_fluidised_bed writes them
    prepare_fluidised_bed(
        case,
        scene.flow.particle_model,
        effects=scene.model.effects,
        end_time=n.end_time,
        delta_t=n.delta_t,
        write_interval=min(n.write_interval or n.end_time, n.end_time),
        cells=(scene.mesh.cells_across, scene.mesh.cells_along),
        coefficients=coefficients,
    )
    _set_inlet_velocity(Path(case), scene.flow.inlet_velocity)
    if n.adaptive:  # the example's own controlDict has a fixed step: the scene's adaptive one replaces it
        _edit(Path(case) / "system" / "controlDict", lambda content: content.update(time_step_controls(n)))
    controls = {
        **(outer_correctors(n) if n.outer_correctors is not None else {}),
        **momentum_form(n),
    }
    if controls:  # else the example's own PIMPLE, as Debian ships it
        _edit(Path(case) / "system" / "fvSolution", lambda content: content["PIMPLE"].update(controls))
    parallel = scene.parallel
    split = decompose_par_dict(parallel.ranks, parallel.decomposition, mesh_cells(case))
    write_dictionary(Path(case) / "system" / "decomposeParDict", split)
