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
The base (y = 0) is a no-slip wall for both phases (the "bumpy" base: no slip of the particles),
or, with `base = "JohnsonJackson"`, a flat frictional base the particles slip on (Debian's
JohnsonJacksonParticleSlip; the 1-D solution then slips by u'(0)/c, wall_slip.py); the top
(y = height) is a slip wall, far enough above the free surface to carry no load.

The layer starts from the 1-D solution of reference.py (uniform φ*, the Bagnold-like
velocity profile), so a correct solver has to stay there; the air starts with the particles'
velocity (and the surface velocity above the layer).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PyFoam.Basics.DataStructures import Field

from ....model import CompliantSpheres, Effects
from ....mu_i import MuI
from ....openfoam.foam_files import dimensions, nonuniform_vectors, write_dictionary, write_field
from ...case_files import write_common
from ...rheologies import rheology
from .. import periodic_column as column
from ..periodic_column import ColumnPatches
from ..wall_slip import WALL_SLIP_ALPHA_MAX, check_base, johnson_jackson_entry, slip_velocity
from .conduction_reference import NoSteadyFlowError, conduction_chute_profile, layer_at_rest
from .mu_i_reference import mu_i_chute_profile
from .reference import ChuteProfile, chute_profile

if TYPE_CHECKING:
    from ...schema import Scene

PATCHES = ColumnPatches(bottom="base", upstream="upstream", downstream="downstream")


@dataclass(frozen=True)
class ChuteFlow:
    """The [flow] of inclinedChute: slope angle, layer depth, domain height and gravity."""

    theta: float = 26.565  # degrees: tanθ = 0.5
    depth: float = 0.01  # m, the particle layer
    height: float = 0.0125  # m, the domain (layer + air)
    g: float = 9.81  # m/s²
    characteristic_shear_rate: float = 100.0  # 1/s: for kappa_star in [material] only
    base: str = "noSlip"  # noSlip (bumpy base) | JohnsonJackson (flat frictional base, slip)
    specularity: float = 0.5  # JohnsonJacksonParticleSlip's specularity coefficient (base = JohnsonJackson)
    base_restitution: float | None = None  # e_b of the bumpy base's T condition (conduction); None: ε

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
        check_base(self.base, self.specularity)
        if self.base_restitution is not None and not 0.0 < self.base_restitution <= 1.0:
            raise ValueError(
                f"flow.base_restitution = {self.base_restitution!r} is out of range; admissible: "
                "0 < base_restitution <= 1 (1: an adiabatic base), or none for the grains' epsilon"
            )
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


# The 1-D solution of each reference model (scenes/rheologies.py builds it), by the model's type
CHUTE_PROFILES: dict[type, Callable[..., ChuteProfile]] = {
    CompliantSpheres: chute_profile,
    MuI: mu_i_chute_profile,
}


def conducts(scene: Scene) -> bool:
    """Whether the scene has the conduction effect (T from its balance, issue 30)."""
    return Effects.parse(scene.model.effects).conduction


def base_restitution(scene: Scene) -> float:
    """e_b of the bumpy base's T condition: [flow] base_restitution, else the grains' ε."""
    given = scene.flow.base_restitution
    return float(given) if given is not None else float(scene.reference().epsilon)


def conduction_profile(scene: Scene, points: int = 401) -> ChuteProfile:
    """The 1-D chute with conduction of the scene (a layer at rest below h_stop). Its shooting takes
    seconds and the case writer and the check both need it: kept per physics (grains, model, flow),
    whatever the scene's name, mesh, numerics or ranks."""
    from ...schema import Mesh, Numerics, Parallel  # the defaults: only the physics keys the cache

    return _conduction_profile(
        replace(scene, name="-", mesh=Mesh(), numerics=Numerics(), parallel=Parallel()), points
    )


@functools.lru_cache(maxsize=8)
def _conduction_profile(scene: Scene, points: int) -> ChuteProfile:
    """conduction_profile of a scene reduced to its physics."""
    flow, model = scene.flow, scene.rheology_model()
    if flow.base != "noSlip":
        raise ValueError(
            f"flow.base = {flow.base!r} is out of range with the conduction effect; admissible: noSlip "
            "(the 1-D chute with conduction has the bumpy base's condition only)"
        )
    try:
        return conduction_chute_profile(model, flow.radians, flow.depth, flow.g, base_restitution(scene))
    except NoSteadyFlowError:  # thinner than h_stop: the steady state is a layer at rest
        return layer_at_rest(model, flow.radians, flow.depth, flow.g, points)


def reference_profile(scene: Scene, points: int = 401) -> ChuteProfile:
    """The 1-D solution of the scene's rheology (the theory's model: no CFD limiters), on a frictional
    base shifted by the base's slip u'(0)/c (wall_slip.py); with conduction, conduction_reference.py's."""
    flow = scene.flow
    model = scene.rheology_model()
    if conducts(scene):
        return conduction_profile(scene, points)
    profile = CHUTE_PROFILES[type(model)](model, flow.radians, flow.depth, flow.g, points)
    if flow.base == "noSlip":
        return profile
    if not rheology(scene.model.rheology).wall_slip:
        raise ValueError(
            f"flow.base = {flow.base!r} is out of range for model.rheology = {scene.model.rheology!r}; "
            "admissible: noSlip (Johnson & Jackson's wall slip needs the compliantSpheres g0)"
        )
    slip = slip_velocity(
        scene.reference(),
        float(profile.phi[0]),
        float(profile.shear_rate[0]),
        flow.specularity,
    )
    return replace(profile, u=profile.u + slip)


def cell_centres_y(scene: Scene) -> np.ndarray:
    """y of every cell centre (one column)."""
    return column.cell_centres_y(scene.flow.height, scene.mesh.cells_across, 1)


def block_mesh_dict(scene: Scene) -> dict:
    """system/blockMeshDict: one column of square cells, periodic along x, empty in z."""
    return column.block_mesh_dict(scene.flow.height, scene.mesh.cells_across, scene.mesh.cells_along, PATCHES)


def boundary(walls: dict) -> dict:
    """A boundaryField: base and top entries, cyclic along the slope, empty front and back."""
    return column.boundary(PATCHES, walls)


def initial_state(scene: Scene, profile: ChuteProfile) -> tuple[np.ndarray, np.ndarray]:
    """α and u of the 1-D solution at the cell centres (a cell cut by the surface: its share)."""
    n, height, depth = scene.mesh.cells_across, scene.flow.height, scene.flow.depth
    faces = np.arange(n + 1) * height / n
    filled = np.clip((np.minimum(faces[1:], depth) - faces[:-1]) / (height / n), 0.0, 1.0)
    y = cell_centres_y(scene)
    alpha = filled * np.interp(np.minimum(y, depth), profile.y, profile.phi)  # uniform but for μ(I)'s network
    u = np.interp(np.minimum(y, depth), profile.y, profile.u)
    return np.repeat(alpha, scene.mesh.cells_along), np.repeat(u, scene.mesh.cells_along)


def write_case(scene: Scene, case: Path) -> None:
    """blockMeshDict, the 0/ fields from the 1-D solution, fvOptions and the common files."""
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(scene))
    profile = reference_profile(scene)
    if profile.u[-1] == 0.0:  # a layer that must come to rest (below h_stop) starts from the local flow
        profile = chute_profile(scene.rheology_model(), scene.flow.radians, scene.flow.depth, scene.flow.g)
    alpha, u = initial_state(scene, profile)
    velocity = nonuniform_vectors([(value, 0.0, 0.0) for value in u])
    walls = {PATCHES.bottom: {"type": "noSlip"}, PATCHES.top: {"type": "slip"}}
    zero_gradient = boundary(column.on_walls(PATCHES, {"type": "zeroGradient"}))
    particle_walls = dict(walls)
    if scene.flow.base == "JohnsonJackson":
        particle_walls[PATCHES.bottom] = johnson_jackson_entry(scene.flow.specularity)
    for phase, entries in (("particles", particle_walls), (scene.fluid.phase, walls)):
        write_field(case, f"U.{phase}", "vector", dimensions(length=1, time=-1), velocity, boundary(entries))
    for name, values in (("alpha.particles", alpha), (f"alpha.{scene.fluid.phase}", 1.0 - alpha)):
        field = Field([float(v) for v in values], name="List<scalar>")
        write_field(case, name, "scalar", dimensions(), field, zero_gradient)
    column.write_temperatures(case, PATCHES, scene.fluid.phase)
    column.write_pressure_and_model_fields(case, PATCHES)
    if conducts(scene):
        write_granular_temperature(scene, case, profile)
    write_dictionary(case / "system" / "fvOptions", fv_options(scene))
    slip = WALL_SLIP_ALPHA_MAX if scene.flow.base == "JohnsonJackson" else None
    write_common(scene, case, gravity=scene.flow.normal_gravity(), wall_slip_alpha_max=slip)


def write_granular_temperature(scene: Scene, case: Path, profile: ChuteProfile) -> None:
    """0/Theta.particles: T of the 1-D solution in the layer (0 in the air), the bumpy base's condition
    (bumpyBaseTemperature, e_b) and no flux through the lid (zeroGradient; the free surface, where κ
    vanishes with φ, passes none either)."""
    y = cell_centres_y(scene)
    inside = y < scene.flow.depth
    temperature = np.where(inside, np.interp(np.minimum(y, scene.flow.depth), profile.y, profile.T), 0.0)
    values = [float(v) for v in np.repeat(temperature, scene.mesh.cells_along)]
    walls = {
        PATCHES.bottom: {
            "type": "bumpyBaseTemperature",
            "restitution": base_restitution(scene),
            "value": f"uniform {float(profile.T[0])!r}",
        },
        PATCHES.top: {"type": "zeroGradient"},
    }
    column.write_granular_temperature(case, PATCHES, values, walls)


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
