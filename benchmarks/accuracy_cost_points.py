"""The points of the accuracy–cost study: one knob turned at a time from a base, and how each is scored.

Two scenes:

- homogeneousShear (tutorials/homogeneousShear/scene.toml: jammed, φ = 0.60, κ* = 1e5): the
  error is exact — every cell's T, p and s against the Python reference of the *full* model
  with the tightest T solve (harness.check with the base model options), max relative error
  over cells and quantities;
- fluidisedBed (Debian's example with compliantSpheres, harness.fluidised_bed): no exact
  answer, so the error is against the most accurate run of the same knob (finest mesh,
  smallest Δt, tightest T solve, most iterations, longest run, full model): the relative L2
  distance of the bed's horizontally averaged α(y) and Θ(y) profiles on `PROFILE_BINS` common
  height bins (the larger of the two), which compares meshes of different resolution alike.

Knobs: T-solve tolerance, iteration cap, mesh resolution, time step, end time, effects subset
(each effect dropped from the full model).
"""

from __future__ import annotations

import tomllib
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from solver_log import execution_times, seconds_per_step

from compliant_spheres.harness.pipeline import prepare_case
from compliant_spheres.model import Effects
from compliant_spheres.model.effects import EFFECT_NAMES
from compliant_spheres.openfoam.read import read_fields
from compliant_spheres.openfoam.run import run_case
from compliant_spheres.scenes import Scene, scene_from_dict
from compliant_spheres.scenes.kinds.fluidised_bed.case import prepare_fluidised_bed, run_fluidised_bed
from compliant_spheres.scenes.kinds.homogeneous_shear.check import check_homogeneous_shear

ROOT = Path(__file__).resolve().parent.parent
HOMOGENEOUS_SCENE = ROOT / "tutorials" / "homogeneousShear" / "scene.toml"
SOLVER = "twoPhaseEulerFoam"
PROFILE_BINS = 20
CHECKED = ("T", "p", "s")
TOLERANCES = (1e-14, 1e-10, 1e-6, 1e-4, 1e-2)
ITERATION_CAPS = (100, 20, 10, 5, 3, 2, 1)


@dataclass
class Run:
    """What one run of a point gives: wall s, solver CPU s (total, per step), what its error comes from."""

    wall_s: float
    cpu_s: float  # the solver's ExecutionTime at its end
    cpu_per_step: float
    observed: Any  # homogeneous: the error itself; bed: the (α, Θ) profiles


@dataclass(frozen=True)
class Point:
    """One setting of one knob; `run(folder)` runs it, `most_accurate` marks its knob's reference."""

    scene: str
    knob: str
    value: str
    key: str  # identical settings share a key (the base appears under every knob)
    run: Callable[[Path], Run] = field(compare=False)
    is_base: bool = False
    most_accurate: bool = False


# ---------------------------------------------------------------- homogeneous shear


def homogeneous_base(path: Path = HOMOGENEOUS_SCENE) -> Scene:
    """The tutorial's homogeneous-shear scene."""
    return scene_from_dict(tomllib.loads(Path(path).read_text()), default_name="homogeneousShear")


def homogeneous_error(scene: Scene, base: Scene, case: Path) -> float:
    """Max relative error over cells of T, p, s against the full model with the base T solve."""
    exact = replace(
        scene, model=replace(scene.model, effects=base.model.effects, tolerance=base.model.tolerance)
    )
    exact = replace(exact, model=replace(exact.model, max_iterations=base.model.max_iterations))
    report = check_homogeneous_shear(case, exact, read_fields(case), tolerance=1.0)
    return max(e.max_error for e in report.errors if e.quantity in CHECKED)


def homogeneous_runner(scene: Scene, base: Scene) -> Callable[[Path], Run]:
    """Run a homogeneous-shear scene with the harness; its error is exact."""

    def run(folder: Path) -> Run:
        prepare_case(scene, folder, overwrite=True)  # the benchmark's own folder, run after run
        record = run_case(folder, scene.numerics.end_time, scene.parallel.ranks)
        wall = sum(record.seconds.values())
        skip = min(5, max(0, round(scene.numerics.end_time / scene.numerics.delta_t) - 2))
        cpu = seconds_per_step(record.logs[SOLVER], skip)
        total = float(execution_times(record.logs[SOLVER])[-1])
        return Run(wall, total, cpu, homogeneous_error(scene, base, folder))

    return run


def homogeneous_variants(base: Scene, quick: bool = False) -> list[tuple[str, str, Scene, bool]]:
    """(knob, value, scene, most accurate?) for every knob; quick: the tightest tolerance, one effect dropped.

    (Quick used the loosest tolerance as its second point until the T solve started Newton from
    Cardano's root where the cubic has one real root: the homogeneous-shear states are all such, so
    a loose tolerance no longer costs accuracy there; a dropped effect does.)
    """
    model, mesh, numerics = base.model, base.mesh, base.numerics
    if quick:
        dropped = Effects.all().without("pairDistribution").spelling()
        tight = replace(base, model=replace(model, tolerance=TOLERANCES[0]))
        return [
            ("tolerance", f"{TOLERANCES[0]:g}", tight, True),
            ("effects", "-pairDistribution", replace(base, model=replace(model, effects=dropped)), False),
        ]
    variants = [
        ("tolerance", f"{t:g}", replace(base, model=replace(model, tolerance=t)), t == TOLERANCES[0])
        for t in TOLERANCES
    ]
    variants += [
        (
            "maxIterations",
            str(n),
            replace(base, model=replace(model, max_iterations=n)),
            n == ITERATION_CAPS[0],
        )
        for n in ITERATION_CAPS
    ]
    variants += [
        ("mesh", f"{n}x{mesh.cells_along}", replace(base, mesh=replace(mesh, cells_across=n)), n == 80)
        for n in (5, 10, 20, 40, 80)
    ]
    variants += [
        ("deltaT", f"{dt:g}", replace(base, numerics=replace(numerics, delta_t=dt)), dt == 5e-5)
        for dt in (5e-5, 1e-4, 2.5e-4, 5e-4)
    ]
    variants += [
        (
            "endTime",
            f"{t:g}",
            replace(base, numerics=replace(numerics, end_time=t, write_interval=None)),
            t == 0.01,
        )
        for t in (0.0005, 0.001, 0.0025, 0.005, 0.01)
    ]
    variants.append(("effects", "all", base, True))
    for name in EFFECT_NAMES:
        spelling = Effects.all().without(name).spelling()
        variants.append(("effects", f"-{name}", replace(base, model=replace(model, effects=spelling)), False))
    return variants


def homogeneous_points(base: Scene | None = None, quick: bool = False) -> list[Point]:
    """The homogeneous-shear points (quick: a tiny mesh, 10 steps, the tightest and loosest tolerance)."""
    base = base or homogeneous_base()
    if quick:
        base = replace(
            base,
            mesh=replace(
                base.mesh, cells_across=4, cells_along=3
            ),  # > 10 cells: fluidfoam reads no one-line list
            numerics=replace(base.numerics, end_time=10 * base.numerics.delta_t, write_interval=None),
        )
    points = []
    for knob, value, scene, accurate in homogeneous_variants(base, quick):
        points.append(
            Point(
                "homogeneousShear",
                knob,
                value,
                repr(scene),
                homogeneous_runner(scene, base),
                is_base=scene == base,
                most_accurate=accurate,
            )
        )
    return points


# ---------------------------------------------------------------- fluidised bed


@dataclass(frozen=True)
class BedSettings:
    """What the study varies in Debian's fluidisedBed with compliantSpheres."""

    cells: tuple[int, int] = (30, 200)
    delta_t: float = 2e-4  # s, the example's
    end_time: float = 0.05  # s: 250 steps
    tolerance: float = 1e-14
    max_iterations: int = 100
    effects: str = "all"


def bed_profiles(case: Path, cells: tuple[int, int]) -> np.ndarray:
    """Horizontally averaged α and Θ of the particles on PROFILE_BINS height bins: shape (2, bins)."""
    nx, ny = cells
    if ny % PROFILE_BINS:
        raise ValueError(f"cells = {cells}: the cells up ({ny}) must be a multiple of {PROFILE_BINS}")
    fields = read_fields(case)
    rows = ny // PROFILE_BINS
    # blockMesh numbers cells x fastest, then y: reshape to (y, x), average x and each bin's rows
    return np.stack(
        [values.reshape(PROFILE_BINS, rows * nx).mean(axis=1) for values in (fields.alpha, fields.T)]
    )


def profile_errors(profiles: np.ndarray, reference: np.ndarray) -> tuple[float, float]:
    """The relative L2 distances of the α and of the Θ profile from the reference's."""
    distance = np.linalg.norm(profiles - reference, axis=1)
    alpha, theta = distance / np.maximum(np.linalg.norm(reference, axis=1), 1e-300)
    return float(alpha), float(theta)


def profile_error(profiles: np.ndarray, reference: np.ndarray) -> float:
    """The larger relative L2 distance of the α and Θ profiles from the reference's."""
    return max(profile_errors(profiles, reference))


def bed_runner(settings: BedSettings) -> Callable[[Path], Run]:
    """Prepare (harness.fluidised_bed) and run one bed setting; its profiles are kept for scoring."""

    def run(folder: Path) -> Run:
        case = prepare_fluidised_bed(
            folder,
            "compliantSpheres",
            settings.effects,
            end_time=settings.end_time,
            delta_t=settings.delta_t,
            write_interval=settings.end_time,
            cells=settings.cells,
            coefficients={"tolerance": settings.tolerance, "maxIterations": settings.max_iterations},
        )
        record = run_fluidised_bed(case)
        cpu = seconds_per_step(record.logs[SOLVER], 10)
        total = float(execution_times(record.logs[SOLVER])[-1])
        return Run(sum(record.seconds.values()), total, cpu, bed_profiles(case, settings.cells))

    return run


def bed_variants(base: BedSettings) -> list[tuple[str, str, BedSettings, bool]]:
    """(knob, value, settings, most accurate?) for every knob."""
    nx, ny = base.cells
    variants = [
        ("tolerance", f"{t:g}", replace(base, tolerance=t), t == TOLERANCES[0]) for t in TOLERANCES[::2]
    ]
    variants += [
        ("maxIterations", str(n), replace(base, max_iterations=n), n == ITERATION_CAPS[0])
        for n in ITERATION_CAPS[::2]  # 100, 10, 3, 1
    ]
    variants += [
        ("mesh", f"{nx * f // 2}x{ny * f // 2}", replace(base, cells=(nx * f // 2, ny * f // 2)), f == 4)
        for f in (1, 2, 4)
    ]
    variants += [
        ("deltaT", f"{dt:g}", replace(base, delta_t=dt), dt == base.delta_t / 4)
        for dt in (base.delta_t / 4, base.delta_t / 2, base.delta_t, base.delta_t * 2)
    ]
    variants += [
        ("endTime", f"{t:g}", replace(base, end_time=t), t == base.end_time * 2)
        for t in (base.end_time / 4, base.end_time / 2, base.end_time, base.end_time * 2)
    ]
    variants.append(("effects", "all", base, True))
    for name in EFFECT_NAMES:
        variants.append(
            ("effects", f"-{name}", replace(base, effects=Effects.all().without(name).spelling()), False)
        )
    return variants


def bed_points(base: BedSettings | None = None) -> list[Point]:
    """The fluidised-bed points."""
    base = base or BedSettings()
    return [
        Point("fluidisedBed", knob, value, repr(s), bed_runner(s), is_base=s == base, most_accurate=accurate)
        for knob, value, s, accurate in bed_variants(base)
    ]


def score(
    points: list[Point], runs: dict[str, Run]
) -> dict[tuple[str, str, str], tuple[float, float, float]]:
    """(error, α error, Θ error) of every point: exact for homogeneous shear (no components), vs its
    knob's most accurate run for the bed."""
    errors = {}
    nan = float("nan")
    for point in points:
        observed = runs[point.key].observed
        if point.scene == "homogeneousShear":
            errors[(point.scene, point.knob, point.value)] = (float(observed), nan, nan)
            continue
        reference = next(
            p for p in points if p.scene == point.scene and p.knob == point.knob and p.most_accurate
        )
        alpha, theta = profile_errors(observed, runs[reference.key].observed)
        errors[(point.scene, point.knob, point.value)] = (max(alpha, theta), alpha, theta)
    return errors
