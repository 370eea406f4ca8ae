"""DEM scenes: a homogeneous-shear scene file plus an optional [dem] section.

The [dem] table is validated here with the scenes' own section reader; every other section
goes to the scene loader unchanged (scenes/load.py), so a DEM scene is a valid CFD scene
with one more table, and the CFD loader is not touched.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..scenes import SCENE_KINDS, Scene, scene_from_dict, scene_kind
from ..scenes.schema import section
from .settings import DemSettings

DEM_PHI: tuple[float, float] = (0.05, 0.66)


@dataclass(frozen=True)
class DemScene:
    """A validated scene and how its DEM is run."""

    scene: Scene
    dem: DemSettings
    text: str  # the scene file as given, kept with the DEM point

    @property
    def kappa_star(self) -> float:
        """κ* = kn/(ρp σ³ u'²) at the scene's shear rate."""
        return float(self.scene.kappa_star)


def dem_scene_from_dict(raw: dict[str, Any], default_name: str = "scene", text: str = "") -> DemScene:
    """Split off [dem], validate both parts (ValueError naming the key)."""
    raw = dict(raw)
    dem_table = {"dem": raw.pop("dem", {})}
    dem = section(dem_table, "dem", DemSettings)
    scene = scene_from_dict(raw, default_name=default_name)
    if scene_kind(scene.kind).homogeneous_state is None:
        homogeneous = ", ".join(name for name, kind in SCENE_KINDS.items() if kind.homogeneous_state)
        raise ValueError(
            f"scene.kind = {scene.kind!r} is out of range for the DEM; admissible: {homogeneous}"
        )
    phi, shear_rate = scene_kind(scene.kind).homogeneous_state(scene)
    if not shear_rate > 0:
        raise ValueError(
            f"flow.wall_velocity = {scene.flow.wall_velocity!r} is out of range; admissible: > 0"
        )
    if not DEM_PHI[0] <= phi <= DEM_PHI[1]:
        # below: hardly a dense flow; above: random packings of equal spheres do not exist
        raise ValueError(f"flow.phi = {phi!r} is out of range for the DEM; admissible: 0.05..0.66")
    if not scene.material.has_stiffness:
        raise ValueError(
            "material.kn (or youngs_modulus or kappa_star) is missing: the DEM needs a stiffness"
        )
    return DemScene(scene, dem, text)


def load_dem_scene(path: Path) -> DemScene:
    """Read and validate a DEM scene file."""
    path = Path(path)
    text = path.read_text()
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{path}: not valid TOML: {error}") from None
    try:
        return dem_scene_from_dict(raw, default_name=path.stem, text=text)
    except ValueError as error:
        raise ValueError(f"{path}: {error}") from None
