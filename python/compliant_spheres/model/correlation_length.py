"""Correlation length L of correlated clusters above φ = 0.49 (MODEL.md; Berzi & Vescovi 2015).

CORRELATION_LENGTHS is the closure family "correlation length" (the bracket B, L/σ = B in simple
shear), the only place a row's name is spelt in Python (the C++ twin is
src/compliantSpheres/closures/CorrelationLength.H); the first entry is the default.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from .closure_constants import LITERATURE, ClosureConstants
from .errors import check_name

RANDOM_CLOSE_PACKING = 0.64  # φrcp: B is singular here
CORRELATION_ONSET = 0.49  # below this, clusters are the size of a sphere


def temperature_coefficient(pair_correction: float, epsilon: float) -> float:
    """A = 2J/(15(1−ε²)); T = A (σu')² in simple shear without correlation."""
    return 2.0 * pair_correction / (15.0 * (1.0 - epsilon**2))


def limited_volume_fraction(phi: np.ndarray, rcp_gap: float) -> np.ndarray:
    """φ used in B: min(φ, 0.64 − δ), since B is singular at random close packing."""
    return np.minimum(phi, RANDOM_CLOSE_PACKING - rcp_gap)


def _berzi_vescovi(
    phi_b: np.ndarray,
    phic: float,
    slope: float,
    constants: ClosureConstants,
    softening: np.ndarray | float = 0.0,
) -> np.ndarray:
    """B = 1 + k(1−ε)^n(φ−φ0)/(0.64−φ) above φ0 (0.49 in MODEL.md), else 1; slope = k(1−ε)^n."""
    onset = constants.correlation_onset
    return np.where(phi_b > onset, 1.0 + slope * (phi_b - onset) / (RANDOM_CLOSE_PACKING - phi_b), 1.0)


def _saturating(
    phi_b: np.ndarray,
    phic: float,
    slope: float,
    constants: ClosureConstants,
    softening: np.ndarray | float = 0.0,
) -> np.ndarray:
    """B = min(B_BV, B∞): clusters stop growing at L∞ = B∞ σ, so s/p stays finite at rcp."""
    return np.minimum(_berzi_vescovi(phi_b, phic, slope, constants), constants.correlation_limit)


def _jamming_saturated(
    phi_b: np.ndarray,
    phic: float,
    slope: float,
    constants: ClosureConstants,
    softening: np.ndarray | float = 0.0,
) -> np.ndarray:
    """B = B_BV(min(φ, φc)): clusters stop growing where the contact network spans the flow."""
    return _berzi_vescovi(np.minimum(phi_b, phic), phic, slope, constants)


def _softened_jamming_saturated(
    phi_b: np.ndarray,
    phic: float,
    slope: float,
    constants: ClosureConstants,
    softening: np.ndarray | float = 0.0,
) -> np.ndarray:
    """B = B_BV(min(φ, φc)(1 − a τc u')): jammingSaturated at the compliant spheres' effective φ."""
    # softening = a τc u' (τc: MODEL.md eq. 38; B_BV: MODEL.md, paper eqs. 35-36): φ(1 − δ/σ)³ ≈
    # φ(1 − 3δ/σ) with the overlap δ = σu'τc of neighbours one diameter apart in shear during a
    # contact (a = 3; docs/model-notes.md). Where a τc u' > 1 the
    # product is negative, below φ0, and B = 1 as at φ = 0: no clamp is needed.
    return _berzi_vescovi(np.minimum(phi_b, phic) * (1.0 - softening), phic, slope, constants)


class CorrelationClosure(NamedTuple):
    """One correlation bracket B(φ_B, φc, k(1−ε), constants, a τc u') and where it comes from."""

    bracket: Callable[..., np.ndarray]
    source: str


CORRELATION_LENGTHS: dict[str, CorrelationClosure] = {
    "BerziVescovi2015": CorrelationClosure(
        _berzi_vescovi, "Berzi & Vescovi 2015, Phys. Fluids 27, 013302; MODEL.md (paper eqs. 35-36)"
    ),
    "saturating": CorrelationClosure(
        _saturating, "Berzi & Vescovi 2015 capped at B_inf (docs/model-notes.md; fitted to DEM, issue 17)"
    ),
    "jammingSaturated": CorrelationClosure(
        _jamming_saturated, "Berzi & Vescovi 2015 held at phic above it (docs/model-notes.md; issue 17)"
    ),
    "softenedJammingSaturated": CorrelationClosure(
        _softened_jamming_saturated,
        "jammingSaturated at the effective phi(1 - 3 u' tauc) of compliant spheres (docs/model-notes.md)",
    ),
}
CORRELATION_MODELS: tuple[str, ...] = tuple(CORRELATION_LENGTHS)
DEFAULT_CORRELATION = CORRELATION_MODELS[0]


def check_correlation_model(model: str) -> str:
    """Return model if it is a known closure name."""
    return check_name("correlation", model, CORRELATION_LENGTHS)


def correlation_slope(epsilon: float, constants: ClosureConstants = LITERATURE) -> float:
    """k(1 − ε)^n, the slope factor of B (k = 26/15, n = 1 in MODEL.md; x**1.0 is x exactly)."""
    return constants.correlation_coefficient * (1.0 - epsilon) ** constants.correlation_exponent


def correlation_bracket(
    phi: np.ndarray,
    epsilon: float,
    correlation: bool,
    rcp_gap: float,
    model: str = DEFAULT_CORRELATION,
    constants: ClosureConstants = LITERATURE,
    phic: float = 0.587,
    softening: np.ndarray | float = 0.0,
) -> np.ndarray:
    """B of the named closure at min(φ, 0.64 − δ) (1 with the effect off); φc, a τc u' if it uses them."""
    phi = np.asarray(phi, dtype=float)
    if not correlation:
        return np.ones_like(phi)
    phi_b = limited_volume_fraction(phi, rcp_gap)
    closure = CORRELATION_LENGTHS[check_correlation_model(model)]
    return closure.bracket(phi_b, phic, correlation_slope(epsilon, constants), constants, softening)


def correlation_factor(temperature_coeff: float, bracket: np.ndarray) -> np.ndarray:
    """F = A^½ B^{3/2}, so that L/σ = max(1, F σu'/T^½)."""
    return np.sqrt(temperature_coeff) * bracket**1.5


def correlation_length(sigma: float, factor: np.ndarray, fluctuation_ratio: np.ndarray) -> np.ndarray:
    """L = σ max(1, F r) with r = σu'/T^½."""
    return sigma * np.maximum(1.0, factor * fluctuation_ratio)
