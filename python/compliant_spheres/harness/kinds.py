"""The scene kinds: for each, its [flow] section, its case writer and its exact check.

To add a kind, write a module like homogeneous_shear.py (a frozen dataclass for [flow]
with a `shear_rate` property, `write_geometry_and_fields(scene, case) -> gravity`, and
optionally an exact check) and add one line to SCENE_KINDS.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from . import fluidised_bed_scene, homogeneous_shear, inclined_chute, settling_column, sheared_bed


@dataclass(frozen=True)
class SceneKind:
    """What the harness needs to know about one kind of scene."""

    flow: type  # dataclass of the [flow] table (validates itself; has .shear_rate)
    write: Callable[..., tuple[float, float, float]]  # (scene, case) -> gravity vector
    exact_check: bool  # whether `check` compares every cell with the reference
    extra: dict[str, Any] | None = None


SCENE_KINDS: dict[str, SceneKind] = {
    "homogeneousShear": SceneKind(
        homogeneous_shear.CouetteFlow, homogeneous_shear.write_geometry_and_fields, True
    ),
    "settlingColumn": SceneKind(
        settling_column.SettlingColumn, settling_column.write_geometry_and_fields, False
    ),
    "shearedBed": SceneKind(sheared_bed.ShearedBed, sheared_bed.write_geometry_and_fields, False),
    "fluidisedBed": SceneKind(
        fluidised_bed_scene.FluidisedBedFlow, fluidised_bed_scene.write_geometry_and_fields, False
    ),
    "inclinedChute": SceneKind(inclined_chute.ChuteFlow, inclined_chute.write_geometry_and_fields, False),
}
