"""Correlation length L of correlated clusters above φ = 0.49 (MODEL.md; Berzi & Vescovi 2015)."""

import numpy as np

RANDOM_CLOSE_PACKING = 0.64  # φrcp: B is singular here
CORRELATION_ONSET = 0.49  # below this, clusters are the size of a sphere


def temperature_coefficient(pair_correction: float, epsilon: float) -> float:
    """A = 2J/(15(1−ε²)); T = A (σu')² in simple shear without correlation."""
    return 2.0 * pair_correction / (15.0 * (1.0 - epsilon**2))


def limited_volume_fraction(phi: np.ndarray, rcp_gap: float) -> np.ndarray:
    """φ used in B: min(φ, 0.64 − δ), since B is singular at random close packing."""
    return np.minimum(phi, RANDOM_CLOSE_PACKING - rcp_gap)


def correlation_bracket(phi: np.ndarray, epsilon: float, correlation: bool, rcp_gap: float) -> np.ndarray:
    """B = 1 + (26/15)(1−ε)(φ−0.49)/(0.64−φ) above 0.49, else 1 (1 with the effect off)."""
    phi = np.asarray(phi, dtype=float)
    if not correlation:
        return np.ones_like(phi)
    phi_b = limited_volume_fraction(phi, rcp_gap)
    excess = np.maximum(phi_b - CORRELATION_ONSET, 0.0)
    return 1.0 + (26.0 / 15.0) * (1.0 - epsilon) * excess / (RANDOM_CLOSE_PACKING - phi_b)


def correlation_factor(temperature_coeff: float, bracket: np.ndarray) -> np.ndarray:
    """F = A^½ B^{3/2}, so that L/σ = max(1, F σu'/T^½)."""
    return np.sqrt(temperature_coeff) * bracket**1.5


def correlation_length(sigma: float, factor: np.ndarray, fluctuation_ratio: np.ndarray) -> np.ndarray:
    """L = σ max(1, F r) with r = σu'/T^½."""
    return sigma * np.maximum(1.0, factor * fluctuation_ratio)
