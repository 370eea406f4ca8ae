"""Pressure, shear stress, collision frequency, pPrime, ν and Γ in both regimes (MODEL.md eqs. 41–47)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SQRT_PI = math.sqrt(math.pi)


@dataclass(frozen=True)
class StressCoefficients:
    """Scalars of one material needed by the stress formulas."""

    rho_p: float
    sigma: float
    epsilon: float
    pair_correction: float  # J
    contact_duration: float  # τc (0 for rigid spheres)
    phic: float
    elastic_modulus: float  # (π/8) E with contactNetwork, else 0

    @property
    def stress_ratio_factor(self) -> float:
        """c_η = 4J/(5√π(1+ε)); s/p = η = c_η σu'/T^½ (eq. 46 with MODEL.md's [choice])."""
        return 4.0 * self.pair_correction / (5.0 * SQRT_PI * (1.0 + self.epsilon))


@dataclass
class Stresses:
    """Per-state stresses and derived quantities."""

    p: np.ndarray
    s: np.ndarray
    collision_frequency: np.ndarray
    p_prime: np.ndarray
    nu: np.ndarray


def collisional_stresses(
    c: StressCoefficients,
    phi: np.ndarray,
    shear_rate: np.ndarray,
    x: np.ndarray,
    g0: np.ndarray,
    g0_prime: np.ndarray,
) -> Stresses:
    """φ < φc: eqs. 41–43, which reduce to eqs. 9, 10 for τc = 0."""
    rate_factor = 24.0 * x / (SQRT_PI * c.sigma)  # ω = 24 G T^½/(√π σ), the rigid frequency
    crowding = phi * g0  # G
    omega = rate_factor * crowding
    # f = ω/(1+ωτc), never 1/(τf+τc): τf is infinite at T = 0 or φ = 0 (MODEL.md).
    frequency = omega / (1.0 + omega * c.contact_duration)
    pressure_scale = c.rho_p * (1.0 + c.epsilon) * SQRT_PI / 12.0 * c.sigma * x
    p = pressure_scale * phi * frequency
    s = c.pair_correction / 15.0 * c.rho_p * phi * c.sigma**2 * shear_rate * frequency
    # ∂p/∂φ at fixed T: ∂(φ f)/∂φ = f + φ (∂f/∂ω) k G', ∂f/∂ω = 1/(1+ωτc)².
    crowding_prime = g0 + phi * g0_prime
    p_prime = pressure_scale * (
        frequency + phi * rate_factor * crowding_prime / (1.0 + omega * c.contact_duration) ** 2
    )
    nu = c.pair_correction / 15.0 * c.sigma**2 * frequency  # s/(ρp φ u'), finite at φ = 0
    return Stresses(p, s, frequency, p_prime, nu)


def jammed_stresses(
    c: StressCoefficients,
    phi: np.ndarray,
    shear_rate: np.ndarray,
    x: np.ndarray,
) -> Stresses:
    """φ ≥ φc, compliant spheres: the collisional parts of eqs. 44–47 (network_stresses adds p_el)."""
    tau = c.contact_duration
    p = c.rho_p * c.phic * (1.0 + c.epsilon) * SQRT_PI / 12.0 * c.sigma * x / tau
    s = c.pair_correction / 15.0 * c.rho_p * c.phic * c.sigma**2 * shear_rate / tau
    frequency = np.full_like(p, 1.0 / tau)
    with np.errstate(divide="ignore"):  # evaluated for the whole batch, kept only where φ ≥ φc > 0
        nu = c.pair_correction / 15.0 * c.phic * c.sigma**2 / (phi * tau)
    return Stresses(p, s, frequency, np.zeros_like(p), nu)


def network_stresses(
    c: StressCoefficients,
    stresses: Stresses,
    phi: np.ndarray,
    shear_rate: np.ndarray,
    x: np.ndarray,
    fluctuation_ratio: np.ndarray,
    compaction: tuple[np.ndarray, np.ndarray],
    network_ratio: float | None = None,
) -> Stresses:
    """Add the contact network's elastic stresses (the contactNetwork effect) to either regime.

    p_el = (π/8) E c with the compaction c and its slope dc/dφ of network_onset.py (c = φ − φc above
    φc in MODEL.md eq. 44); s_el = η p_el (MODEL.md eq. 46) or, with a network stress ratio μ_el
    (the `exponential` row of network_stress_ratio.py), μ_el p_el; pPrime gains (π/8) E dc/dφ.
    """
    value, slope = compaction
    elastic_pressure = c.elastic_modulus * value
    eta = c.stress_ratio_factor * fluctuation_ratio  # η = c_η σu'/T^½ (eq. 46)
    network = eta if network_ratio is None else network_ratio
    # ν = s/(ρp φ u'); the elastic part is a yield stress, unbounded as T, u' → 0.
    # (Evaluated for the whole batch; it is kept only where p_el > 0, so φ > 0.)
    with np.errstate(divide="ignore", invalid="ignore"):
        # s_el/(ρp φ u'): c_η σ/x p_el/(ρp φ) (kinetic) or μ_el p_el/(ρp φ u')
        per_rate = (
            c.stress_ratio_factor * c.sigma / x if network_ratio is None else network_ratio / shear_rate
        )
        yield_part = np.where(elastic_pressure > 0.0, per_rate * elastic_pressure / (c.rho_p * phi), 0.0)
    return Stresses(
        stresses.p + elastic_pressure,
        stresses.s + network * elastic_pressure,
        stresses.collision_frequency,
        stresses.p_prime + c.elastic_modulus * slope,
        stresses.nu + yield_part,
    )


def dissipation_rate(
    c: StressCoefficients,
    phi_share: np.ndarray,
    length: np.ndarray,
    temperature: np.ndarray,
    frequency: np.ndarray,
) -> np.ndarray:
    """Γ = (1/2) ρp φ (1−ε²)(σ/L) T f collisional; φ → φc and f = 1/τc jammed (MODEL.md).

    phi_share is φ or φc and frequency f or 1/τc by regime; the local T solve makes Γ equal to
    s_coll u' − p_coll ∇·u.
    """
    return 0.5 * c.rho_p * (1.0 - c.epsilon**2) * phi_share * c.sigma / length * temperature * frequency
