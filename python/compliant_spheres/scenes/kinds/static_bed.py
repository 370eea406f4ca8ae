"""The reference's static elastic bed under gravity, shared by settlingColumn and shearedBed.

At rest (u' = 0, ∇·u = 0: T = 0) the elastic pressure p_el = (π/8) E c of the contact network
(c = φ − φc above φc with MODEL.md's sharp onset; model/network_onset.py) carries the weight:
dp/dy = −(ρp − ρ_f) φ g, solved downwards from a bed top where p = 0. The scene's [flow] gives g.
What a floor under such a bed carries is p less the viscous normal stress of its creep
(floor_viscous_normal_stress; shearedBed's and siloDischarge's floor loads).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .periodic_column import GAS_PRESSURE, GAS_TEMPERATURE

if TYPE_CHECKING:
    from ..schema import Scene

GAS_CONSTANT = 8314.46  # J/(kmol K)


def floor_viscous_normal_stress(
    rho_p: float, alpha: np.ndarray, nut: np.ndarray, dv_dy: np.ndarray, du_dx: np.ndarray | float = 0.0
) -> np.ndarray:
    """The particles' viscous normal stress on a floor, ρp φ ν (2 ∂v/∂y − (2/3) ∇·u) [Pa]: MODEL.md's
    ν = s/(ρp φ u') with no bulk viscosity, as twoPhaseEulerFoam applies it (−α ρ ν dev(2D))."""
    return rho_p * alpha * nut * (2.0 * dv_dy - (2.0 / 3.0) * (du_dx + dv_dy))


def fluid_density(scene: Scene) -> float:
    """ρ of the case's fluid at 1e5 Pa and 300 K: the perfect gas's, or the liquid's as given."""
    if scene.fluid.density is not None:
        return scene.fluid.density
    return GAS_PRESSURE * scene.fluid.molecular_weight / (GAS_CONSTANT * GAS_TEMPERATURE)


@dataclass(frozen=True)
class HydrostaticBed:
    """The reference's static bed: φ(y) at the points asked for, and where the bed ends."""

    y: np.ndarray
    phi: np.ndarray
    p: np.ndarray
    bed_top: float


def _static_pressure_curve(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """p(φ) of the reference at rest (u' = 0, ∇·u = 0), from where the network sets in to 0.7."""
    model = scene.reference()
    phi = np.linspace(model.network_onset_phi, 0.7, 20001)
    return phi, np.asarray(model.evaluate(phi, 0.0, 0.0).p)


def integrate_down(scene: Scene, top: float, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """φ(y) and p(y) below a bed top, from dp/dy = −(ρp − ρ_f) φ g, p(top) = 0, p = p_ref(φ)."""
    phi_curve, p_curve = _static_pressure_curve(scene)
    weight = (scene.material.rho_p - fluid_density(scene)) * scene.flow.g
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
