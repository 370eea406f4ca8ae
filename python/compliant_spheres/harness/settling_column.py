"""A column of particles settling in air under gravity into a packed, elastically loaded bed.

y: up, the column's height, closed by walls at the bottom and the top; x: one periodic cell
(a 1-D column); z: one cell, empty. At t = 0 the particles are suspended uniformly at φ0 and at
rest. They settle, the bed compacts above φc and, once at rest (u' = 0, ∇·u = 0: T = 0), the
elastic pressure p_el = (π/8) E (φ − φc) of the contact network carries the weight:
dp/dy = −(ρp − ρ_air) φ g. `hydrostatic_profile` solves that ODE with the reference's p(φ).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .foam_files import dimensions, uniform, write_dictionary, write_field

if TYPE_CHECKING:
    from .scene import Scene

GAS_CONSTANT = 8314.46  # J/(kmol K)
AIR_TEMPERATURE = 300.0  # K, of the generated case (T.air)
AIR_PRESSURE = 1e5  # Pa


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


WALLS = ("bottom", "top")


def block_mesh_dict(scene: Scene) -> dict:
    """system/blockMeshDict: cells_along × cells_across × 1 square cells, y up."""
    height = scene.flow.height
    ny, nx = scene.mesh.cells_across, scene.mesh.cells_along
    width, depth = height * nx / ny, height / ny
    corners = [(0, 0), (width, 0), (width, height), (0, height)]
    vertices = [f"({x!r} {y!r} {z!r})" for z in (0, depth) for x, y in corners]
    return {
        "convertToMeters": 1,
        "vertices": vertices,
        "blocks": [f"hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1)"],
        "edges": [],
        "boundary": [
            "bottom",
            {"type": "wall", "faces": ["(0 1 5 4)"]},
            "top",
            {"type": "wall", "faces": ["(3 7 6 2)"]},
            "left",
            {"type": "cyclic", "neighbourPatch": "right", "faces": ["(0 4 7 3)"]},
            "right",
            {"type": "cyclic", "neighbourPatch": "left", "faces": ["(1 2 6 5)"]},
            "frontAndBack",
            {"type": "empty", "faces": ["(0 3 2 1)", "(4 5 6 7)"]},
        ],
        "mergePatchPairs": [],
    }


def cell_centres_y(scene: Scene) -> np.ndarray:
    """y of every cell centre in blockMesh's order (x fastest, then y)."""
    ny, nx = scene.mesh.cells_across, scene.mesh.cells_along
    return np.repeat((np.arange(ny) + 0.5) * scene.flow.height / ny, nx)


def _boundary(walls: dict) -> dict:
    """Wall entries, periodic sides, empty front and back."""
    return {
        **walls,
        "left": {"type": "cyclic"},
        "right": {"type": "cyclic"},
        "frontAndBack": {"type": "empty"},
    }


def write_geometry_and_fields(scene: Scene, case: Path) -> tuple[float, float, float]:
    """blockMeshDict and the 0/ fields (at rest, uniform φ0); returns gravity (0, −g, 0)."""
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(scene))
    phi = scene.flow.phi0
    at_rest = {wall: {"type": "fixedValue", "value": uniform((0, 0, 0))} for wall in WALLS}
    zero_gradient = {wall: {"type": "zeroGradient"} for wall in WALLS}
    calculated = {wall: {"type": "calculated", "value": uniform(0)} for wall in WALLS}
    for phase in ("particles", "air"):
        write_field(
            case,
            f"U.{phase}",
            "vector",
            dimensions(length=1, time=-1),
            uniform((0, 0, 0)),
            _boundary(at_rest),
        )
        write_field(
            case, f"T.{phase}", "scalar", dimensions(temperature=1), uniform(300), _boundary(zero_gradient)
        )
    write_field(case, "alpha.particles", "scalar", dimensions(), uniform(phi), _boundary(zero_gradient))
    write_field(case, "alpha.air", "scalar", dimensions(), uniform(1 - phi), _boundary(zero_gradient))
    pressure = dimensions(mass=1, length=-1, time=-2)
    p_walls = {wall: {"type": "calculated", "value": uniform(AIR_PRESSURE)} for wall in WALLS}
    write_field(case, "p", "scalar", pressure, uniform(AIR_PRESSURE), _boundary(p_walls))
    flux = {wall: {"type": "fixedFluxPressure", "value": uniform(AIR_PRESSURE)} for wall in WALLS}
    write_field(case, "p_rgh", "scalar", pressure, uniform(AIR_PRESSURE), _boundary(flux))
    write_field(
        case, "nut.particles", "scalar", dimensions(length=2, time=-1), uniform(0), _boundary(calculated)
    )
    write_field(
        case,
        "alphat.particles",
        "scalar",
        dimensions(mass=1, length=-1, time=-1),
        uniform(0),
        _boundary(calculated),
    )
    return (0.0, -scene.flow.g, 0.0)


def air_density(scene: Scene) -> float:
    """ρ_air of the case's perfect gas at 1e5 Pa and 300 K."""
    return AIR_PRESSURE * scene.fluid.molecular_weight / (GAS_CONSTANT * AIR_TEMPERATURE)


@dataclass(frozen=True)
class HydrostaticBed:
    """The reference's static bed: φ(y) at the points asked for, and where the bed ends."""

    y: np.ndarray
    phi: np.ndarray
    p: np.ndarray
    bed_top: float


def _static_pressure_curve(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """p(φ) of the reference at rest (u' = 0, ∇·u = 0), from φc to 0.7."""
    model = scene.reference()
    phi = np.linspace(model.phic, 0.7, 20001)
    return phi, np.asarray(model.evaluate(phi, 0.0, 0.0).p)


def integrate_down(scene: Scene, top: float, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """φ(y) and p(y) below a bed top, from dp/dy = −(ρp − ρ_air) φ g, p(top) = 0, p = p_ref(φ)."""
    phi_curve, p_curve = _static_pressure_curve(scene)
    weight = (scene.material.rho_p - air_density(scene)) * scene.flow.g
    steps = 4000
    depth = np.linspace(top, 0.0, steps + 1)
    dz = top / steps
    p = np.zeros_like(depth)
    phi = np.full_like(depth, phi_curve[0])
    for i in range(steps):  # Heun's method on dp/dz = weight φ(p), z the depth
        slope = weight * np.interp(p[i], p_curve, phi_curve)
        guess = p[i] + slope * dz
        p[i + 1] = p[i] + 0.5 * dz * (slope + weight * np.interp(guess, p_curve, phi_curve))
        phi[i + 1] = np.interp(p[i + 1], p_curve, phi_curve)
    order = np.argsort(depth)
    phi_y = np.where(y <= top, np.interp(y, depth[order], phi[order]), 0.0)
    p_y = np.where(y <= top, np.interp(y, depth[order], p[order]), 0.0)
    return phi_y, p_y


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
