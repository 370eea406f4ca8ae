"""Plane Couette flow: particles and air between two walls, the top one moving (no gravity).

x: along the flow, periodic (cyclic); y: across the gap H, walls; z: one cell, empty.
Started from the linear profile u = U y/H (from rest it needs thousands of steps), uniform φ.
At steady state every cell is at (φ, u' = U/H, ∇·u = 0), so the fields must equal the
reference there.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .foam_files import dimensions, nonuniform_vectors, uniform, write_dictionary, write_field

if TYPE_CHECKING:
    from .scene import Scene


@dataclass(frozen=True)
class CouetteFlow:
    """The [flow] of homogeneousShear: uniform φ, walls `gap` apart, the top one at `wall_velocity`."""

    phi: float = 0.55
    wall_velocity: float = 0.1  # m/s
    gap: float = 0.01  # m

    def __post_init__(self) -> None:
        """The admissible ranges."""
        if not 0.0 <= self.phi < 1.0:
            raise ValueError(f"flow.phi = {self.phi!r} is out of range; admissible: 0 <= phi < 1")
        if not self.wall_velocity >= 0.0:
            raise ValueError(f"flow.wall_velocity = {self.wall_velocity!r} is out of range; admissible: >= 0")
        if not self.gap > 0.0:
            raise ValueError(f"flow.gap = {self.gap!r} is out of range; admissible: > 0")

    @property
    def shear_rate(self) -> float:
        """u' = U/H of the linear profile."""
        return self.wall_velocity / self.gap


WALLS = ("bottom", "top")


def block_mesh_dict(scene: Scene) -> dict:
    """system/blockMeshDict: square cells, cells_along × cells_across × 1."""
    height = scene.flow.gap
    ny, nx = scene.mesh.cells_across, scene.mesh.cells_along
    length = height * nx / ny
    depth = height / ny
    vertices = [
        (0, 0, 0),
        (length, 0, 0),
        (length, height, 0),
        (0, height, 0),
        (0, 0, depth),
        (length, 0, depth),
        (length, height, depth),
        (0, height, depth),
    ]
    return {
        "convertToMeters": 1,
        "vertices": [f"({x!r} {y!r} {z!r})" for x, y, z in vertices],
        "blocks": [f"hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1)"],
        "edges": [],
        "boundary": [
            "bottom",
            {"type": "wall", "faces": ["(0 1 5 4)"]},
            "top",
            {"type": "wall", "faces": ["(3 7 6 2)"]},
            "inlet",
            {"type": "cyclic", "neighbourPatch": "outlet", "faces": ["(0 4 7 3)"]},
            "outlet",
            {"type": "cyclic", "neighbourPatch": "inlet", "faces": ["(1 2 6 5)"]},
            "frontAndBack",
            {"type": "empty", "faces": ["(0 3 2 1)", "(4 5 6 7)"]},
        ],
        "mergePatchPairs": [],
    }


def cell_centres_y(scene: Scene) -> np.ndarray:
    """y of every cell centre in blockMesh's order (x fastest, then y)."""
    ny, nx = scene.mesh.cells_across, scene.mesh.cells_along
    y = (np.arange(ny) + 0.5) * scene.flow.gap / ny
    return np.repeat(y, nx)


def boundary(walls: dict, periodic: str = "cyclic") -> dict:
    """A boundaryField: given wall entries, cyclic inlet/outlet, empty front and back."""
    return {
        **walls,
        "inlet": {"type": periodic},
        "outlet": {"type": periodic},
        "frontAndBack": {"type": "empty"},
    }


def write_geometry_and_fields(scene: Scene, case: Path) -> tuple[float, float, float]:
    """blockMeshDict and the 0/ fields; returns gravity (none)."""
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(scene))
    phi, wall_velocity = scene.flow.phi, scene.flow.wall_velocity
    profile = [(wall_velocity * y / scene.flow.gap, 0.0, 0.0) for y in cell_centres_y(scene)]
    moving = {
        "bottom": {"type": "fixedValue", "value": uniform((0, 0, 0))},
        "top": {"type": "fixedValue", "value": uniform((wall_velocity, 0, 0))},
    }
    zero_gradient = {wall: {"type": "zeroGradient"} for wall in WALLS}
    calculated = {wall: {"type": "calculated", "value": uniform(0)} for wall in WALLS}
    velocity = dimensions(length=1, time=-1)
    for phase in ("particles", "air"):
        write_field(case, f"U.{phase}", "vector", velocity, nonuniform_vectors(profile), boundary(moving))
        write_field(
            case, f"T.{phase}", "scalar", dimensions(temperature=1), uniform(300), boundary(zero_gradient)
        )
    write_field(case, "alpha.particles", "scalar", dimensions(), uniform(phi), boundary(zero_gradient))
    write_field(case, "alpha.air", "scalar", dimensions(), uniform(1 - phi), boundary(zero_gradient))
    pressure = dimensions(mass=1, length=-1, time=-2)
    write_field(
        case,
        "p",
        "scalar",
        pressure,
        uniform(1e5),
        boundary({wall: {"type": "calculated", "value": uniform(1e5)} for wall in WALLS}),
    )
    write_field(
        case,
        "p_rgh",
        "scalar",
        pressure,
        uniform(1e5),
        boundary({wall: {"type": "fixedFluxPressure", "value": uniform(1e5)} for wall in WALLS}),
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
    return (0.0, 0.0, 0.0)
