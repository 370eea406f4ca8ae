"""One scene end to end: case → run → check."""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from .case import write_case
from .check import DEFAULT_TOLERANCE, CheckReport, check_case
from .run import RunRecord, run_case
from .scene import Scene


@dataclass
class SceneOutcome:
    """The run record and, for homogeneous scenes, the check."""

    run: RunRecord
    check: CheckReport | None


def prepare_case(scene: Scene, case: Path, fresh: bool = True) -> Path:
    """Write the case (a fresh folder unless told to keep what is there)."""
    case = Path(case)
    if fresh and case.exists():
        shutil.rmtree(case)
    return write_case(scene, case)


def run_scene(
    scene: Scene, case: Path, progress: bool = False, tolerance: float = DEFAULT_TOLERANCE
) -> SceneOutcome:
    """Generate, run and (where exact) check one scene."""
    prepare_case(scene, case)
    record = run_case(case, scene.numerics.end_time, scene.parallel.ranks, progress)
    report = check_case(case, tolerance) if scene.kind == "homogeneousShear" else None
    return SceneOutcome(record, report)
