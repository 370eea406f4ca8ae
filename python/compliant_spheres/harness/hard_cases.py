"""The CFD hard cases of issue 5: run a scene to its end time and check that it stayed sane.

For every case: the fields the model wrote are finite, T ≥ 0, 0 ≤ α ≤ the phase's alphaMax
(twoPhaseEulerFoam's MULES bound, in the generated phaseProperties), and the per-step log line of the model
(`compliantSpheres: cells N, jammed N, rcpLimited N, rigidLimited N, nuCapped N, maxIterations N`)
is read for its counts of limited and capped cells. Every case is checked by its kind's own check
(homogeneous shear: cell by cell against the reference; a settled column: against the static
bed; a sheared bed: its plug holds still), and homogeneous-shear cases' final counts against the
reference's counts. The cases are scene files in a folder (the project's are tests/hard_cases/).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..openfoam.read import CaseFields, read_fields
from ..scenes import KindReport, Scene, scene_kind
from ..scenes.case_files import phase_properties
from .pipeline import run_scene

COUNTS_LINE = re.compile(
    r"^compliantSpheres: cells (\d+), jammed (\d+), rcpLimited (\d+), rigidLimited (\d+), "
    r"nuCapped (\d+), maxIterations (\d+)$",
    re.MULTILINE,
)
COUNT_NAMES = ("cells", "jammed", "rcpLimited", "rigidLimited", "nuCapped", "maxIterations")


@dataclass
class HardCaseOutcome:
    """What one hard case did: its last fields, its log counts per step, and its problems."""

    scene: Scene
    case: Path
    fields: CaseFields
    counts: list[dict[str, int]]  # one per model evaluation (construction + every time step)
    check: KindReport | None  # the kind's own check (None: the kind has none)
    problems: list[str] = field(default_factory=list)
    end_time_reached: bool = False

    @property
    def final_counts(self) -> dict[str, int]:
        """The counts of the last time step."""
        return self.counts[-1]

    def largest(self, name: str) -> int:
        """The largest count of one kind over the run."""
        return max(step[name] for step in self.counts)


def log_counts(log: str) -> list[dict[str, int]]:
    """Every counts line of a solver log."""
    return [dict(zip(COUNT_NAMES, map(int, line), strict=True)) for line in COUNTS_LINE.findall(log)]


def field_problems(fields: CaseFields, alpha_max: float) -> list[str]:
    """Non-finite values, T < 0, α outside [0, alpha_max]."""
    problems = []
    for name in ("alpha", "U", "T", "p", "nut", "L", "pPrime", "regime"):
        values = np.asarray(getattr(fields, name))
        if not np.all(np.isfinite(values)):
            problems.append(f"{name}: {np.count_nonzero(~np.isfinite(values))} non-finite values")
    if np.any(fields.T < 0):
        problems.append(f"T < 0 in {np.count_nonzero(fields.T < 0)} cells (min {fields.T.min():.3g})")
    if fields.alpha.max() > alpha_max or fields.alpha.min() < 0:
        problems.append(
            f"alpha outside [0, {alpha_max}]: {fields.alpha.min():.6g} .. {fields.alpha.max():.6g}"
        )
    return problems


def alpha_max(scene: Scene) -> float:
    """The particles' alphaMax of the generated case (MULES keeps α in [0, alphaMax])."""
    return float(phase_properties(scene)["particles"]["alphaMax"])


def run_hard_case(scene: Scene, case: Path, progress: bool = False) -> HardCaseOutcome:
    """Run a scene to its end time (the documented default controls) and collect its state."""
    outcome = run_scene(scene, case, progress=progress, overwrite=True)  # replaces only a case we marked
    log = (Path(case) / "log.twoPhaseEulerFoam").read_text()
    fields = read_fields(case)
    kind = scene_kind(scene.kind)
    check = outcome.check  # run_scene checked it already where the kind's check is exact
    if check is None and kind.check is not None and "\nEnd\n" in log:
        check = kind.check(Path(case), scene, fields, kind.default_tolerance)
    result = HardCaseOutcome(scene, Path(case), fields, log_counts(log), check)
    result.end_time_reached = abs(float(fields.time) - scene.numerics.end_time) <= 1e-9 and "\nEnd\n" in log
    result.problems = field_problems(fields, alpha_max(scene))
    if not result.end_time_reached:
        result.problems.append(f"stopped at t = {fields.time}, end time {scene.numerics.end_time}")
    if not result.counts:
        result.problems.append("no counts line in the log")
    if check is not None and not check.passed:
        result.problems.append("differs from the reference:\n" + check.table())
    return result


def reference_counts(scene: Scene) -> dict[str, int]:
    """The counts the reference gives for a homogeneous-shear scene's cells."""
    cells = scene.mesh.cells_across * scene.mesh.cells_along
    out = scene.reference().evaluate(np.full(cells, scene.flow.phi), scene.flow.shear_rate, 0.0)
    counts = out.counts()
    return {
        "cells": cells,
        "jammed": counts["jammed"],
        "rcpLimited": counts["rcp_limited"],
        "rigidLimited": counts["rigid_limited"],
        "nuCapped": counts["nu_capped"],
    }
