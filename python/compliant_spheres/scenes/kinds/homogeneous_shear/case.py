"""Plane Couette flow: particles and air between two walls, the top one moving (no gravity).

x: along the flow, periodic (cyclic); y: across the gap H, walls; z: one cell, empty.
Started from the linear profile u = U y/H (from rest it needs thousands of steps), uniform φ.
At steady state every cell is at (φ, u' = U/H, ∇·u = 0), so the fields must equal the
reference there.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

from ....model import Effects
from ....openfoam.foam_files import dimensions, nonuniform_vectors, uniform, write_dictionary, write_field
from ...case_files import write_common
from .. import periodic_column as column
from ..couette import PATCHES, block_mesh_dict, boundary, cell_centres_y

if TYPE_CHECKING:
    from ...schema import Scene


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


def write_case(scene: Scene, case: Path) -> None:
    """blockMeshDict, the 0/ fields and the common files (no gravity)."""
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(scene))
    phi, wall_velocity = scene.flow.phi, scene.flow.wall_velocity
    profile = [(wall_velocity * y / scene.flow.gap, 0.0, 0.0) for y in cell_centres_y(scene)]
    moving = {
        PATCHES.bottom: {"type": "fixedValue", "value": uniform((0, 0, 0))},
        PATCHES.top: {"type": "fixedValue", "value": uniform((wall_velocity, 0, 0))},
    }
    zero_gradient = boundary(column.on_walls(PATCHES, {"type": "zeroGradient"}))
    for phase in ("particles", scene.fluid.phase):
        write_field(
            case,
            f"U.{phase}",
            "vector",
            dimensions(length=1, time=-1),
            nonuniform_vectors(profile),
            boundary(moving),
        )
    write_field(case, "alpha.particles", "scalar", dimensions(), uniform(phi), zero_gradient)
    write_field(case, f"alpha.{scene.fluid.phase}", "scalar", dimensions(), uniform(1 - phi), zero_gradient)
    column.write_temperatures(case, PATCHES, scene.fluid.phase)
    column.write_pressure_and_model_fields(case, PATCHES)
    if Effects.parse(scene.model.effects).conduction:
        # T starts at the local state's and the walls pass no energy (zero gradient): grad T = 0,
        # so the balance with conduction must keep the local T (issue 30's round-off check)
        state = scene.reference().evaluate(phi, scene.flow.shear_rate)
        column.write_granular_temperature(
            case, PATCHES, float(state.T), column.on_walls(PATCHES, {"type": "zeroGradient"})
        )
    write_common(with_internal_energy_gas(scene), case, gravity=(0.0, 0.0, 0.0))


def with_internal_energy_gas(scene: Scene) -> Scene:
    """The scene with Debian's internal-energy gas unless it names a form. α never changes here, so
    v1912's sign error in that form's pressure work (p ∂α1/∂t) is zero, and the cells stay closer
    to the reference: measured 2026-12-17, T within 7.3e-11 against 1.4e-10 with the enthalpy
    form (hard case restitution_0.1; the tutorial 7.1e-11 against 9.8e-11)."""
    if scene.fluid.energy is not None:
        return scene
    return replace(scene, fluid=replace(scene.fluid, energy="sensibleInternalEnergy"))
