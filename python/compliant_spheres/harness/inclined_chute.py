"""The scene kind `inclinedChute`: a layer of particles flowing down a bumpy incline, in air.

x: along the slope, one cell, periodic (cyclic): the flow is fully developed; y: normal to the
base, `cells_across` cells over `height` (the layer of depth `depth` and air above it); z: one
cell, empty. Gravity is tilted by θ, g = (g sinθ, −g cosθ, 0), but twoPhaseEulerFoam cannot be
given that g: it applies gravity through p_rgh = p − ρ gh, and with p_rgh periodic along the
slope the mixture's down-slope weight is cancelled by the pressure jump the cyclic suppresses
(a run with the tilted g only decelerates). So constant/g holds the slope-normal part
(0, −g cosθ, 0) and system/fvOptions gives the particles their down-slope weight α ρp g sinθ
(uniformAccelerationSource of our library). The air's own down-slope weight (ρg/ρp ~ 5e-4 of
the particles') is left out: in a periodic domain nothing would hold the air above the layer.
The base (y = 0) is a no-slip wall for both phases (the "bumpy" base: no slip of the particles);
the top (y = height) is a slip wall, far enough above the free surface to carry no load.

The layer starts from the 1-D solution of chute_profile.py (uniform φ*, the Bagnold-like
velocity profile), so a correct solver has to stay there; the air starts with the particles'
velocity (and the surface velocity above the layer).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PyFoam.Basics.DataStructures import Field

from .chute_profile import ChuteProfile, chute_profile
from .foam_files import dimensions, nonuniform_vectors, uniform, write_dictionary, write_field

if TYPE_CHECKING:
    from .scene import Scene

PATCHES = ("base", "top")


@dataclass(frozen=True)
class ChuteFlow:
    """The [flow] of inclinedChute: slope angle, layer depth, domain height and gravity."""

    theta: float = 26.565  # degrees: tanθ = 0.5
    depth: float = 0.01  # m, the particle layer
    height: float = 0.0125  # m, the domain (layer + air)
    g: float = 9.81  # m/s²
    characteristic_shear_rate: float = 100.0  # 1/s: for kappa_star in [material] only

    def __post_init__(self) -> None:
        """The admissible ranges (the model's steady range of θ is checked when the case is written)."""
        if not 0.0 < self.theta < 90.0:
            raise ValueError(
                f"flow.theta = {self.theta!r} is out of range; admissible: 0 < theta < 90 degrees"
            )
        if not self.depth > 0.0:
            raise ValueError(f"flow.depth = {self.depth!r} is out of range; admissible: > 0")
        if not self.height > self.depth:
            raise ValueError(
                f"flow.height = {self.height!r} is out of range; admissible: > depth = {self.depth!r}"
            )
        if not self.g > 0.0:
            raise ValueError(f"flow.g = {self.g!r} is out of range; admissible: > 0")
        if not self.characteristic_shear_rate > 0.0:
            raise ValueError(
                f"flow.characteristic_shear_rate = {self.characteristic_shear_rate!r} is out of range; "
                "admissible: > 0"
            )

    @property
    def shear_rate(self) -> float:
        """The u' at which kappa_star is given."""
        return self.characteristic_shear_rate

    @property
    def radians(self) -> float:
        """θ in radians."""
        return math.radians(self.theta)

    def normal_gravity(self) -> tuple[float, float, float]:
        """The slope-normal part of g (into the base, −y): constant/g."""
        return (0.0, -self.g * math.cos(self.radians), 0.0)

    def slope_gravity(self) -> tuple[float, float, float]:
        """The down-slope part of g (+x): the particles' fvOptions source."""
        return (self.g * math.sin(self.radians), 0.0, 0.0)


def reference_profile(scene: Scene, points: int = 401) -> ChuteProfile:
    """The 1-D solution of the scene's rheology (the theory's model: no CFD limiters)."""
    return chute_profile(scene.reference(), scene.flow.radians, scene.flow.depth, scene.flow.g, points)


def cell_centres_y(scene: Scene) -> np.ndarray:
    """y of every cell centre (one column)."""
    n = scene.mesh.cells_across
    return (np.arange(n) + 0.5) * scene.flow.height / n


def block_mesh_dict(scene: Scene) -> dict:
    """system/blockMeshDict: one column of square cells, periodic along x, empty in z."""
    n, height = scene.mesh.cells_across, scene.flow.height
    width = height / n * scene.mesh.cells_along
    depth = height / n
    vertices = [(0, 0, 0), (width, 0, 0), (width, height, 0), (0, height, 0)]
    vertices += [(x, y, depth) for x, y, _ in vertices]
    return {
        "scale": 1,
        "vertices": [f"({x!r} {y!r} {z!r})" for x, y, z in vertices],
        "blocks": [f"hex (0 1 2 3 4 5 6 7) ({scene.mesh.cells_along} {n} 1) simpleGrading (1 1 1)"],
        "edges": [],
        "boundary": [
            "base",
            {"type": "wall", "faces": ["(0 1 5 4)"]},
            "top",
            {"type": "wall", "faces": ["(3 7 6 2)"]},
            "upstream",
            {"type": "cyclic", "neighbourPatch": "downstream", "faces": ["(0 4 7 3)"]},
            "downstream",
            {"type": "cyclic", "neighbourPatch": "upstream", "faces": ["(1 2 6 5)"]},
            "frontAndBack",
            {"type": "empty", "faces": ["(0 3 2 1)", "(4 5 6 7)"]},
        ],
        "mergePatchPairs": [],
    }


def boundary(walls: dict) -> dict:
    """A boundaryField: base and top entries, cyclic along the slope, empty front and back."""
    return {
        **walls,
        "upstream": {"type": "cyclic"},
        "downstream": {"type": "cyclic"},
        "frontAndBack": {"type": "empty"},
    }


def initial_state(scene: Scene, profile: ChuteProfile) -> tuple[np.ndarray, np.ndarray]:
    """α and u of the 1-D solution at the cell centres (a cell cut by the surface: its share)."""
    n, height, depth = scene.mesh.cells_across, scene.flow.height, scene.flow.depth
    faces = np.arange(n + 1) * height / n
    filled = np.clip((np.minimum(faces[1:], depth) - faces[:-1]) / (height / n), 0.0, 1.0)
    alpha = filled * profile.phi[0]
    y = cell_centres_y(scene)
    u = np.interp(np.minimum(y, depth), profile.y, profile.u)
    return np.repeat(alpha, scene.mesh.cells_along), np.repeat(u, scene.mesh.cells_along)


def write_geometry_and_fields(scene: Scene, case: Path) -> tuple[float, float, float]:
    """blockMeshDict and the 0/ fields from the 1-D solution; returns the tilted gravity."""
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(scene))
    alpha, u = initial_state(scene, reference_profile(scene))
    velocity = nonuniform_vectors([(value, 0.0, 0.0) for value in u])
    walls = {"base": {"type": "noSlip"}, "top": {"type": "slip"}}
    zero_gradient = {patch: {"type": "zeroGradient"} for patch in PATCHES}
    calculated = {patch: {"type": "calculated", "value": uniform(0)} for patch in PATCHES}
    for phase in ("particles", "air"):
        write_field(case, f"U.{phase}", "vector", dimensions(length=1, time=-1), velocity, boundary(walls))
        write_field(
            case, f"T.{phase}", "scalar", dimensions(temperature=1), uniform(300), boundary(zero_gradient)
        )
    for name, values in (("alpha.particles", alpha), ("alpha.air", 1.0 - alpha)):
        field = Field([float(v) for v in values], name="List<scalar>")
        write_field(case, name, "scalar", dimensions(), field, boundary(zero_gradient))
    pressure = dimensions(mass=1, length=-1, time=-2)
    write_field(
        case,
        "p",
        "scalar",
        pressure,
        uniform(1e5),
        boundary({patch: {"type": "calculated", "value": uniform(1e5)} for patch in PATCHES}),
    )
    write_field(
        case,
        "p_rgh",
        "scalar",
        pressure,
        uniform(1e5),
        boundary({patch: {"type": "fixedFluxPressure", "value": uniform(1e5)} for patch in PATCHES}),
    )
    write_field(
        case, "nut.particles", "scalar", dimensions(length=2, time=-1), uniform(0), boundary(calculated)
    )
    write_field(
        case,
        "alphat.particles",
        "scalar",
        dimensions(mass=1, length=-1, time=-1),
        uniform(0),
        boundary(calculated),
    )
    write_dictionary(case / "system" / "fvOptions", fv_options(scene))
    return scene.flow.normal_gravity()


def fv_options(scene: Scene) -> dict:
    """system/fvOptions: the particles' down-slope weight α ρp g sinθ (see the module docstring)."""
    ax, ay, az = scene.flow.slope_gravity()
    return {
        "slopeGravity": {
            "type": "uniformAccelerationSource",
            "fields": ["U.particles"],
            "acceleration": f"({ax!r} {ay!r} {az!r})",
        }
    }
