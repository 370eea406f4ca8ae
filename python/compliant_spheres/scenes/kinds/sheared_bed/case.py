"""A packed bed under gravity sheared by its top wall: a sheared layer above an unsheared jammed plug.

x: along the flow, periodic; y: up, across the gap H, the bottom wall at rest, the top wall moving
at U; gravity −y; z: one cell, empty. The bed starts at rest in the reference's static elastic
equilibrium (static_bed.integrate_down from its top: φ = φc, p_el growing with depth as the
weight above). At steady state the shear stress s is uniform across the gap; the rate-independent
yield stress η p_el (MODEL.md "Jammed regime") grows with depth, so below the depth where η p_el
exceeds s the packing does not yield: u' → 0, ν = s/(ρp φ u') is unbounded and capped at ν_max —
an unsheared jammed plug under a sheared layer.

Two confinements. Without `bed_depth` the bed fills the gap and the top wall shears it
directly: the volume is fixed, so a stiff bed's pressure is set by how far the fill is above φc,
not by its weight (glass at its own E sits at 1e5 Pa for a weight of 145 Pa: no plug). With
`bed_depth` < gap the bed's top is free, under a layer of fluid that the wall shears (a liquid,
[fluid] density and mu, to carry a shear stress worth the grains' weight): the bed's pressure is
meant to be its buoyant weight whatever its stiffness (at glass's E the δφ ~ 1e-7 the solver leaves
makes it kPa instead: docs/hard-cases.md section 5a), and the fluid's stress μ U/(H − bed_depth)
shears it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PyFoam.Basics.DataStructures import Field

from ....model import Effects
from ....openfoam.foam_files import dimensions, nonuniform_vectors, uniform, write_dictionary, write_field
from ...case_files import write_common
from .. import periodic_column as column
from ..couette import PATCHES, block_mesh_dict, boundary, cell_centres_y
from ..static_bed import integrate_down

if TYPE_CHECKING:
    from ...schema import Scene


@dataclass(frozen=True)
class ShearedBed:
    """The [flow] of shearedBed: walls `gap` apart, the top one at `wall_velocity`, gravity `g` down."""

    wall_velocity: float = 0.05  # m/s
    gap: float = 0.01  # m
    g: float = 9.81  # m/s²
    bed_depth: float | None = None  # m; None: the bed fills the gap, else fluid above it

    def __post_init__(self) -> None:
        """The admissible ranges."""
        if not self.wall_velocity >= 0.0:
            raise ValueError(f"flow.wall_velocity = {self.wall_velocity!r} is out of range; admissible: >= 0")
        if not self.gap > 0.0:
            raise ValueError(f"flow.gap = {self.gap!r} is out of range; admissible: > 0")
        if not self.g > 0.0:
            raise ValueError(f"flow.g = {self.g!r} is out of range; admissible: > 0")
        if self.bed_depth is not None and not 0.0 < self.bed_depth < self.gap:
            raise ValueError(
                f"flow.bed_depth = {self.bed_depth!r} is out of range; admissible: 0 < bed_depth < gap"
            )

    @property
    def bed_top(self) -> float:
        """y of the bed's top: the top wall, or bed_depth under the fluid layer."""
        return self.gap if self.bed_depth is None else self.bed_depth

    @property
    def shear_rate(self) -> float:
        """The mean shear rate U/H (what `kappa_star` in [material] refers to)."""
        return self.wall_velocity / self.gap


def static_bed(scene: Scene) -> np.ndarray:
    """φ per cell of the reference's static bed whose top (φ = φc, p = 0) is flow.bed_top; a cell
    the top cuts holds its part of the top cell's φ (the cell's volume fraction below the top)."""
    y = cell_centres_y(scene)
    top, size = scene.flow.bed_top, scene.flow.gap / scene.mesh.cells_across
    phi = integrate_down(scene, top, np.minimum(y, top))[0]
    below_top = np.clip((top - (y - 0.5 * size)) / size, 0.0, 1.0)
    return phi * below_top


def write_case(scene: Scene, case: Path) -> None:
    """blockMeshDict (the Couette geometry), the 0/ fields (static bed, at rest) and the common files."""
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(scene))
    phi = static_bed(scene)
    walls = {
        PATCHES.bottom: {"type": "fixedValue", "value": uniform((0, 0, 0))},
        PATCHES.top: {"type": "fixedValue", "value": uniform((scene.flow.wall_velocity, 0, 0))},
    }
    zero_gradient = boundary(column.on_walls(PATCHES, {"type": "zeroGradient"}))
    at_rest = nonuniform_vectors([(0.0, 0.0, 0.0)] * phi.size)
    for phase in ("particles", scene.fluid.phase):
        write_field(case, f"U.{phase}", "vector", dimensions(length=1, time=-1), at_rest, boundary(walls))
    write_field(case, "alpha.particles", "scalar", dimensions(), _scalars(phi), zero_gradient)
    write_field(case, f"alpha.{scene.fluid.phase}", "scalar", dimensions(), _scalars(1 - phi), zero_gradient)
    column.write_temperatures(case, PATCHES, scene.fluid.phase)
    column.write_pressure_and_model_fields(case, PATCHES)
    if Effects.parse(scene.model.effects).conduction:
        # at rest: T = 0; both walls are bumpy walls of the grains' own ε (no slip: they only dissipate)
        wall = {
            "type": "bumpyBaseTemperature",
            "restitution": float(scene.reference().epsilon),
            "value": uniform(0),
        }
        column.write_granular_temperature(case, PATCHES, 0.0, column.on_walls(PATCHES, wall))
    write_common(scene, case, gravity=(0.0, -scene.flow.g, 0.0))


def _scalars(values: np.ndarray):
    """`nonuniform List<scalar> N (...)`."""
    return Field([float(v) for v in values], name="List<scalar>")


def yield_depth(scene: Scene, shear_stress: float) -> float:
    """Depth below the bed's top where the static bed's yield stress (η or μ_el) p_el reaches shear_stress."""
    top = scene.flow.bed_top
    y = cell_centres_y(scene)
    y = y[y < top]
    phi, p = integrate_down(scene, top, y)
    model = scene.reference()
    out = model.evaluate(phi, 1.0, 0.0)  # η = s/p is independent of u' in simple shear
    # the static bed's ratio: η (kinetic network), or the network's own μ_el (u' → 0)
    ratio = np.asarray(out.ratio) if model.network_ratio is None else model.network_ratio
    yield_stress = ratio * p
    order = np.argsort(top - y)
    return float(np.interp(shear_stress, yield_stress[order], (top - y)[order], right=math.inf))
