"""One scene end to end: case → run → check; or, with resume, carry on where an interrupted run stopped.

Resume (`compliant-spheres run --resume`): when the case folder exists and was generated from the
same scene (its scene.toml has the same text), nothing is regenerated and the mesh is kept; the
solver starts from the latest complete time folder (the generated controlDict says
`startFrom latestTime`). A time folder the interrupt left half written (missing a field of 0/)
is renamed `<time>.incomplete` (kept, ignored by OpenFOAM), and the interrupted run's solver log
is kept as `log.twoPhaseEulerFoam.<n>`. A case generated from a different scene is an error.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..openfoam.folders import claim, marked_as
from ..openfoam.read import cell_count, fields_complete, time_folders
from ..openfoam.run import RunRecord, run_case
from ..scenes import KindReport, Scene, scene_kind
from ..scenes.scene_file import CASE_SCENE, scene_to_toml, write_case_scene
from .check import check_case

SOLVER_LOG = "log.twoPhaseEulerFoam"


@dataclass
class SceneOutcome:
    """The run record and, for kinds with an exact check, the check."""

    run: RunRecord
    check: KindReport | None


def prepare_case(scene: Scene, case: Path, overwrite: bool = False) -> Path:
    """Write the whole case of a scene (its kind's writer, the marker, scene.toml) into a new or empty
    folder, or replace a case we wrote there (overwrite); any other folder is refused (folders.claim)."""
    case = claim(Path(case), "case", overwrite=overwrite)
    scene_kind(scene.kind).write_case(scene, case)
    write_case_scene(scene, case)
    return case


def resumable(scene: Scene, case: Path) -> bool:
    """Whether a case folder holds a meshed case of this very scene (else: generate afresh)."""
    case = Path(case)
    if not case.exists():
        return False
    if marked_as(case) != "case":
        return False  # not ours: write_case refuses it by name
    carried = case / CASE_SCENE
    if not carried.is_file() or carried.read_text() != scene_to_toml(scene):
        raise ValueError(
            f"{case} was not generated from this scene (its {CASE_SCENE} differs or is missing); "
            "run without --resume to regenerate it, or give another --case"
        )
    return (case / "constant" / "polyMesh" / "faces").is_file()


def set_aside_incomplete_times(case: Path) -> list[Path]:
    """Rename time folders that lack a field of 0/ to <time>.incomplete, and the latest ones whose
    fields do not read whole (cut short by a crash, empty) likewise; return them."""
    case = Path(case)
    wanted = sorted(p.name for p in (case / "0").iterdir() if p.is_file() and not p.name.endswith(".orig"))
    moved = []

    def set_aside(folder: Path) -> None:
        target = folder.with_name(folder.name + ".incomplete")
        number = 1
        while target.exists():  # an earlier resume set this time aside already: keep both
            target, number = folder.with_name(f"{folder.name}.incomplete.{number}"), number + 1
        folder.rename(target)
        moved.append(target)

    for time in time_folders(case):
        folder = case / time
        if not set(wanted) <= {path.name for path in folder.iterdir()}:
            set_aside(folder)
    cells = cell_count(case)
    for time in reversed(time_folders(case)):  # OpenFOAM starts from the latest: it must read whole
        if fields_complete(case / time, wanted, cells) is None:
            break
        set_aside(case / time)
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
    tolerance: float | None = None,
    resume: bool = False,
    overwrite: bool = False,
) -> SceneOutcome:
    """Generate, run and (where the kind's check is exact) check one scene, at the kind's tolerance
    unless given; with resume, continue an interrupted run; with overwrite, replace a case written
    earlier (folders.claim)."""
    if resume and resumable(scene, case):
        set_aside_incomplete_times(case)
        keep_solver_log(case)
        record = run_case(case, scene.numerics.end_time, scene.parallel.ranks, progress, mesh=False)
    else:
        prepare_case(scene, case, overwrite=overwrite)
        record = run_case(case, scene.numerics.end_time, scene.parallel.ranks, progress)
    report = check_case(case, tolerance) if scene_kind(scene.kind).exact else None
    return SceneOutcome(record, report)
