"""One scene end to end: case → run → check; or, with resume, carry on where an interrupted run stopped.

Resume (`compliant-spheres run --resume`): when the case folder exists and was generated from the
same scene (its scene.toml has the same text), nothing is regenerated and the mesh is kept; the
solver starts from the latest complete time folder (the generated controlDict says
`startFrom latestTime`). A time folder the interrupt left half written (missing a field of 0/)
is renamed `<time>.incomplete` (kept, ignored by OpenFOAM), and the interrupted run's solver log
is kept as `log.twoPhaseEulerFoam.<n>`. A case generated from a different scene is an error.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from .case import write_case
from .check import DEFAULT_TOLERANCE, CheckReport, check_case
from .run import RunRecord, run_case
from .scene import Scene
from .scene_file import CASE_SCENE, scene_to_toml

SOLVER_LOG = "log.twoPhaseEulerFoam"


@dataclass
class SceneOutcome:
    """The run record and, for homogeneous scenes, the check."""

    run: RunRecord
    check: CheckReport | None


def written_times(case: Path) -> list[str]:
    """The time folders after 0 a case holds, in time order (none if it does not exist)."""
    if not Path(case).is_dir():
        return []
    times = []
    for folder in Path(case).iterdir():
        try:
            if folder.is_dir() and float(folder.name) > 0:
                times.append(folder.name)
        except ValueError:
            continue
    return sorted(times, key=float)


def prepare_case(scene: Scene, case: Path, fresh: bool = True) -> Path:
    """Write the case (a fresh folder unless told to keep what is there)."""
    case = Path(case)
    if fresh and case.exists():
        shutil.rmtree(case)
    return write_case(scene, case)


def resumable(scene: Scene, case: Path) -> bool:
    """Whether a case folder holds a meshed case of this very scene (else: generate afresh)."""
    case = Path(case)
    if not case.exists():
        return False
    carried = case / CASE_SCENE
    if not carried.is_file() or carried.read_text() != scene_to_toml(scene):
        raise ValueError(
            f"{case} was not generated from this scene (its {CASE_SCENE} differs or is missing); "
            "run without --resume to regenerate it, or give another --case"
        )
    return (case / "constant" / "polyMesh" / "faces").is_file()


def set_aside_incomplete_times(case: Path) -> list[Path]:
    """Rename time folders that lack a field of 0/ to <time>.incomplete; return them."""
    case = Path(case)
    wanted = {path.name for path in (case / "0").iterdir() if path.is_file()}
    moved = []
    for folder in case.iterdir():
        try:
            time = float(folder.name)
        except ValueError:
            continue
        if folder.is_dir() and time > 0 and not wanted <= {path.name for path in folder.iterdir()}:
            target = folder.with_name(folder.name + ".incomplete")
            folder.rename(target)
            moved.append(target)
    return moved


def keep_solver_log(case: Path) -> Path | None:
    """Move the interrupted run's solver log to log.twoPhaseEulerFoam.<n> (the next free n)."""
    log = Path(case) / SOLVER_LOG
    if not log.is_file():
        return None
    number = 1
    while log.with_name(f"{SOLVER_LOG}.{number}").exists():
        number += 1
    return log.rename(log.with_name(f"{SOLVER_LOG}.{number}"))


def run_scene(
    scene: Scene,
    case: Path,
    progress: bool = False,
    tolerance: float = DEFAULT_TOLERANCE,
    resume: bool = False,
) -> SceneOutcome:
    """Generate, run and (where exact) check one scene; with resume, continue an interrupted run."""
    if resume and resumable(scene, case):
        set_aside_incomplete_times(case)
        keep_solver_log(case)
        record = run_case(case, scene.numerics.end_time, scene.parallel.ranks, progress, mesh=False)
    else:
        prepare_case(scene, case)
        record = run_case(case, scene.numerics.end_time, scene.parallel.ranks, progress)
    report = check_case(case, tolerance) if scene.kind == "homogeneousShear" else None
    return SceneOutcome(record, report)
