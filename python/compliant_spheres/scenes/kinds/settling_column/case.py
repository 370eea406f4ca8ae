"""A column of particles settling in air under gravity into a packed, elastically loaded bed.

y: up, the column's height, closed by walls at the bottom and the top; x: one periodic cell
(a 1-D column); z: one cell, empty. At t = 0 the particles are suspended uniformly at φ0 and at
rest. They settle, the bed compacts above φc and, once at rest (u' = 0, ∇·u = 0: T = 0), the
elastic pressure p_el = (π/8) E (φ − φc) of the contact network carries the weight:
dp/dy = −(ρp − ρ_air) φ g. `hydrostatic_profile` finds the bed of that ODE (static_bed.py) that
holds the column's particles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ....model import Effects
from ....openfoam.foam_files import dimensions, uniform, write_dictionary, write_field
from ...case_files import write_common
from .. import periodic_column as column
from ..periodic_column import ColumnPatches
from ..static_bed import HydrostaticBed, integrate_down

if TYPE_CHECKING:
    from ...schema import Scene


@dataclass(frozen=True)
class SettlingColumn:
    """The [flow] of settlingColumn: a column `height` high, filled at `phi0`, under gravity `g`."""

    phi0: float = 0.3
    height: float = 0.05  # m
    g: float = 9.81  # m/s², pointing down (−y)

    def __post_init__(self) -> None:
        """The admissible ranges."""
        if not 0.0 < self.phi0 < 0.49:
            raise ValueError(f"flow.phi0 = {self.phi0!r} is out of range; admissible: 0 < phi0 < 0.49")
        if not self.height > 0.0:
            raise ValueError(f"flow.height = {self.height!r} is out of range; admissible: > 0")
        if not self.g > 0.0:
            raise ValueError(f"flow.g = {self.g!r} is out of range; admissible: > 0")

    @property
    def shear_rate(self) -> float:
        """A characteristic rate, sqrt(g/height) (what `kappa_star` in [material] refers to)."""
        return math.sqrt(self.g / self.height)


PATCHES = ColumnPatches(upstream="left", downstream="right")


def block_mesh_dict(scene: Scene) -> dict:
    """system/blockMeshDict: the closed column, periodic sideways."""
    return column.block_mesh_dict(scene.flow.height, scene.mesh.cells_across, scene.mesh.cells_along, PATCHES)


def cell_centres_y(scene: Scene) -> np.ndarray:
    """y of every cell centre in blockMesh's order (x fastest, then y)."""
    return column.cell_centres_y(scene.flow.height, scene.mesh.cells_across, scene.mesh.cells_along)


def write_case(scene: Scene, case: Path) -> None:
    """blockMeshDict, the 0/ fields (at rest, uniform φ0) and the common files; gravity (0, −g, 0)."""
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(scene))
    phi = scene.flow.phi0
    at_rest = column.boundary(
        PATCHES, column.on_walls(PATCHES, {"type": "fixedValue", "value": uniform((0, 0, 0))})
    )
    zero_gradient = column.boundary(PATCHES, column.on_walls(PATCHES, {"type": "zeroGradient"}))
    for phase in ("particles", scene.fluid.phase):
        write_field(case, f"U.{phase}", "vector", dimensions(length=1, time=-1), uniform((0, 0, 0)), at_rest)
    write_field(case, "alpha.particles", "scalar", dimensions(), uniform(phi), zero_gradient)
    write_field(case, f"alpha.{scene.fluid.phase}", "scalar", dimensions(), uniform(1 - phi), zero_gradient)
    column.write_temperatures(case, PATCHES, scene.fluid.phase)
    column.write_pressure_and_model_fields(case, PATCHES)
    if Effects.parse(scene.model.effects).conduction:
        # at rest: T = 0; the floor dissipates as a bumpy base of the grains' own ε, the lid passes nothing
        floor = {
            "type": "bumpyBaseTemperature",
            "restitution": float(scene.reference().epsilon),
            "value": uniform(0),
        }
        column.write_granular_temperature(
            case, PATCHES, 0.0, {PATCHES.bottom: floor, PATCHES.top: {"type": "zeroGradient"}}
        )
    write_common(scene, case, gravity=(0.0, -scene.flow.g, 0.0))


def hydrostatic_profile(scene: Scene, y: np.ndarray) -> HydrostaticBed:
    """The static bed of the reference holding the column's particles (mass φ0 H per area)."""
    mass = scene.flow.phi0 * scene.flow.height
    low, high = 0.0, scene.flow.height
    fine = np.linspace(0.0, scene.flow.height, 4001)
    for _ in range(50):  # bisection on the bed top: the particles' volume per unit area
        top = 0.5 * (low + high)
        phi_fine, _ = integrate_down(scene, top, fine)
        if np.trapezoid(phi_fine, fine) > mass:
            high = top
        else:
            low = top
    top = 0.5 * (low + high)
    phi, p = integrate_down(scene, top, np.asarray(y, dtype=float))
    return HydrostaticBed(np.asarray(y, dtype=float), phi, p, top)
