"""`check`: a finished case against its scene kind's reference (the kind's own check)."""

from __future__ import annotations

import math
from pathlib import Path

from ..openfoam.read import latest_time, read_fields
from ..scenes import KindReport, Scene, scene_kind
from ..scenes.scene_file import load_case_scene


def reached_end(scene: Scene, time: str) -> bool:
    """Whether a written time is the scene's end time (to the solver's time precision)."""
    return abs(float(time) - scene.numerics.end_time) <= 1e-9 * scene.numerics.end_time + 1e-12


def check_case(case: Path, tolerance: float | None = None, latest: bool = False) -> KindReport:
    """Check a finished case against its kind's reference (its scene is read from CASE/scene.toml) at
    the kind's default tolerance unless given; a run that stopped before its end time is refused
    unless `latest` (check its latest time anyway)."""
    case = Path(case)
    scene = load_case_scene(case)
    kind = scene_kind(scene.kind)
    if kind.check is None:
        raise ValueError(f"{case}: scene.kind = {scene.kind!r} has no reference to check against")
    tolerance = kind.default_tolerance if tolerance is None else tolerance
    if not (tolerance > 0 and math.isfinite(tolerance)):
        raise ValueError(f"--tolerance = {tolerance!r} is out of range; admissible: a finite number > 0")
    time = latest_time(case)
    if not (latest or reached_end(scene, time)):
        raise ValueError(
            f"{case}: the run stopped at t = {time}, before its end time {scene.numerics.end_time:g}: "
            "its fields are not the result; resume it (run --resume), or add --latest to check t = "
            f"{time} anyway"
        )
    return kind.check(case, scene, read_fields(case, time), tolerance)
