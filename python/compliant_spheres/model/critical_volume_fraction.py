"""The closure family "critical volume fraction" φc(μ) (MODEL.md "Closures").

PHIC_CLOSURES is the family's table, the only place a row's name is spelt in Python (the C++ twin
is src/compliantSpheres/CriticalVolumeFraction.H); the first entry is the default:
- `ChialvoSunSundaresan2012`: linear between the (μ, φc) points of MODEL.md (their DEM, e = 0.7);
- `exponential`: φc = φ∞ + (φc(0) − φ∞) exp(−μ/μφ), φc(0) = 0.634, the frictionless value, and
  φ∞, μφ constants (ClosureConstants.phic_rough, phic_friction; fitted to DEM in issue 17).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from .closure_constants import LITERATURE, ClosureConstants
from .errors import check_name

# (μ, φc) points of MODEL.md; linear between them, constant beyond μ = 1.
FRICTION_POINTS = np.array([0.0, 0.1, 0.3, 0.5, 1.0])
PHIC_POINTS = np.array([0.634, 0.613, 0.596, 0.587, 0.581])
FRICTIONLESS_PHIC = float(PHIC_POINTS[0])


def _chialvo_sun_sundaresan(mu: float, constants: ClosureConstants) -> float:
    """Linear between MODEL.md's points, constant beyond μ = 1 (Chialvo, Sun & Sundaresan 2012)."""
    return float(np.interp(mu, FRICTION_POINTS, PHIC_POINTS))


def exponential_in_friction(mu: float, smooth: float, rough: float, scale: float) -> float:
    """rough + (smooth − rough) exp(−μ/scale): `smooth` at μ = 0, `rough` for very rough spheres."""
    return rough + (smooth - rough) * math.exp(-mu / scale)


def _exponential(mu: float, constants: ClosureConstants) -> float:
    """φ∞ + (φc(0) − φ∞) exp(−μ/μφ): frictionless at μ = 0, φ∞ for very rough spheres."""
    return exponential_in_friction(mu, FRICTIONLESS_PHIC, constants.phic_rough, constants.phic_friction)


class PhicClosure(NamedTuple):
    """One φc(μ, constants) and where it comes from."""

    phic: Callable[[float, ClosureConstants], float]
    source: str


PHIC_CLOSURES: dict[str, PhicClosure] = {
    "ChialvoSunSundaresan2012": PhicClosure(
        _chialvo_sun_sundaresan, "Chialvo, Sun & Sundaresan 2012, Phys. Rev. E 85, 021305 (paper ref. 20)"
    ),
    "exponential": PhicClosure(
        _exponential, "exponential interpolation in mu between phic(0) and phi_inf (fitted to DEM, issue 17)"
    ),
}
PHIC_MODELS: tuple[str, ...] = tuple(PHIC_CLOSURES)
DEFAULT_PHIC = PHIC_MODELS[0]


def check_phic_model(model: str) -> str:
    """Return model if it is a known closure name."""
    return check_name("critical", model, PHIC_CLOSURES)


def critical_volume_fraction(
    mu: float,
    friction: bool = True,
    phic: float | None = None,
    model: str = DEFAULT_PHIC,
    constants: ClosureConstants = LITERATURE,
) -> float:
    """φc: the user's value if given, else φc(μ) with friction on, else φc(0)."""
    if phic is not None:
        return float(phic)
    if not friction:
        return FRICTIONLESS_PHIC
    return PHIC_CLOSURES[check_phic_model(model)].phic(mu, constants)
