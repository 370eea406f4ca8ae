"""The local solve for the granular temperature (MODEL.md "The local T solve", paper eq. 14).

With x = T^½ the balance of production and dissipation, after cancelling the common
collision-frequency factor, reads
    c − a σ (∇·u) x = b (σ/L) x²,   L/σ = max(1, F σu'/x),
with c = (J/15)σ²u'², a = (1+ε)√π/12, b = (1−ε²)/2. Branch L = σ is a quadratic;
branch L = Fσ²u'/x a cubic, solved by bracketed Newton (docs/model-notes.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .controls import SolveControls


@dataclass(frozen=True)
class BalanceCoefficients:
    """The scalar coefficients of the balance for one material."""

    production: float  # J/15
    pressure: float  # a = (1+ε)√π/12
    dissipation: float  # b = (1−ε²)/2
    sigma: float


@dataclass
class FluctuationSolution:
    """x = T^½ per state and the Newton iterations each needed."""

    x: np.ndarray
    iterations: np.ndarray


def quadratic_root(coeff: BalanceCoefficients, shear_rate: np.ndarray, div_u: np.ndarray) -> np.ndarray:
    """Positive root of b x² + aσ(∇·u) x − c = 0 (branch L = σ), free of cancellation."""
    production = coeff.production * coeff.sigma**2 * shear_rate**2
    linear = coeff.pressure * coeff.sigma * div_u
    root = np.sqrt(linear**2 + 4.0 * coeff.dissipation * production)
    with np.errstate(divide="ignore", invalid="ignore"):
        expanding = np.where(linear > 0.0, 2.0 * production / (linear + root), 0.0)
    compressing = (root - linear) / (2.0 * coeff.dissipation)
    return np.where(linear > 0.0, expanding, compressing)


def cubic_root(
    coeff: BalanceCoefficients,
    shear_rate: np.ndarray,
    div_u: np.ndarray,
    upper: np.ndarray,
    lower: np.ndarray,
    controls: SolveControls,
) -> FluctuationSolution:
    """Root of g(x) = b x³/upper + aσ(∇·u) x − c in (lower, upper), upper = Fσu'.

    g is convex with g(lower) < 0 < g(upper), so Newton from the upper end decreases
    monotonically to the root; a step that leaves the bracket is replaced by bisection.
    """
    production = coeff.production * coeff.sigma**2 * shear_rate**2
    linear = coeff.pressure * coeff.sigma * div_u
    x = upper.astype(float).copy()
    low = lower.astype(float).copy()
    iterations = np.zeros(x.shape, dtype=np.int64)
    active = np.arange(x.size)
    for _ in range(controls.max_iterations):
        if active.size == 0:
            break
        xa, ha, la = x[active], upper[active], low[active]
        ca, da = production[active], linear[active]
        residual = coeff.dissipation * xa**3 / ha + da * xa - ca
        slope = 3.0 * coeff.dissipation * xa**2 / ha + da
        with np.errstate(divide="ignore", invalid="ignore"):
            step = residual / slope
        trial = xa - step
        outside = ~(trial > la) | ~np.isfinite(trial) | (trial > xa)
        trial = np.where(outside, 0.5 * (la + xa), trial)
        # A residual ≤ 0 means x is the root to round-off (iterates approach it from above).
        done = (np.abs(xa - trial) <= controls.tolerance * trial) | (residual <= 0.0)
        x[active] = np.where(residual <= 0.0, xa, trial)
        iterations[active] += 1
        active = active[~done]
    return FluctuationSolution(x, iterations)


def solve_fluctuation_velocity(
    coeff: BalanceCoefficients,
    shear_rate: np.ndarray,
    div_u: np.ndarray,
    correlation_factor: np.ndarray,
    bracket: np.ndarray,
    correlation: bool,
    controls: SolveControls,
) -> FluctuationSolution:
    """x = T^½ for every state, choosing the branch consistent with L/σ = max(1, Fσu'/x)."""
    shear_rate, div_u, correlation_factor, bracket = np.broadcast_arrays(
        np.asarray(shear_rate, float), np.asarray(div_u, float), correlation_factor, bracket
    )
    x = quadratic_root(coeff, shear_rate, div_u)
    iterations = np.zeros(x.shape, dtype=np.int64)
    simple_shear = div_u == 0.0
    if correlation:
        # Simple shear, closed form: T = A B (σu')² with A = (J/15)/b (MODEL.md).
        closed = np.sqrt(coeff.production / coeff.dissipation * bracket) * coeff.sigma * shear_rate
        x = np.where(simple_shear, closed, x)
        upper = correlation_factor * coeff.sigma * shear_rate
        cubic = ~simple_shear & (upper > x)
        if np.any(cubic):
            index = np.nonzero(cubic)
            solution = cubic_root(coeff, shear_rate[index], div_u[index], upper[index], x[index], controls)
            x = x.copy()
            x[index] = solution.x
            iterations[index] = solution.iterations
    return FluctuationSolution(x, iterations)
