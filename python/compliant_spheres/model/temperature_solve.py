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
    """Root of g(x) = b x³/upper + aσ(∇·u) x − c in (lower, upper], upper = Fσu'.

    With k = b/upper the cubic is x³ + P x − Q = 0, P = aσ(∇·u)/k, Q = c/k.
    ∇·u ≥ 0: its one real root in closed form (Cardano, every term positive, so accurate
    to a few ulp): x = Q/(w² + P/3 + (P/(3w))²), w = (Q/2 + (Q²/4 + P³/27)^½)^⅓.
    ∇·u < 0: bracketed Newton from Cardano's root w − P/(3w) (a sum of positive terms) where it is
    the only real one (Q²/4 + P³/27 ≥ 0), else from max((2Q)^⅓, (2|P|)^½), an upper bound of the
    root (k x³ = c + |P|k x ≤ 2 max(…)), so g is convex and positive there and Newton decreases
    monotonically to the root; the bracket (low, high) is kept, a step leaving it bisected.
    """
    production = coeff.production * coeff.sigma**2 * shear_rate**2
    linear = coeff.pressure * coeff.sigma * div_u
    curvature = coeff.dissipation / upper
    cubic_p, cubic_q = linear / curvature, production / curvature
    expanding = linear >= 0.0
    discriminant = 0.25 * cubic_q**2 + cubic_p**3 / 27.0
    with np.errstate(invalid="ignore", divide="ignore"):
        w = np.cbrt(0.5 * cubic_q + np.sqrt(discriminant))
        closed = cubic_q / (w**2 + cubic_p / 3.0 + (cubic_p / (3.0 * w)) ** 2)
        bound = np.maximum(np.cbrt(2.0 * cubic_q), np.sqrt(-2.0 * cubic_p))
        bound = np.where(discriminant >= 0.0, w - cubic_p / (3.0 * w), bound)  # one real root: Cardano's
    closed = np.minimum(np.maximum(closed, lower), upper)
    start = np.where((bound > lower) & (bound < upper), bound, upper)
    x = np.where(expanding, closed, start).astype(float)
    low, high = lower.astype(float).copy(), upper.astype(float).copy()
    iterations = np.zeros(x.shape, dtype=np.int64)
    active = np.nonzero(~expanding)[0]
    for _ in range(controls.max_iterations):
        if active.size == 0:
            break
        xa, ca, da, ka = x[active], production[active], linear[active], curvature[active]
        residual = (ka * xa * xa + da) * xa - ca
        high[active] = np.where(residual > 0.0, xa, high[active])
        low[active] = np.where(residual < 0.0, xa, low[active])
        slope = 3.0 * ka * xa * xa + da
        with np.errstate(divide="ignore", invalid="ignore"):
            trial = xa - residual / slope
        inside = (trial >= low[active]) & (trial <= high[active])  # False for NaN too
        trial = np.where(inside, trial, 0.5 * (low[active] + high[active]))
        trial = np.where(residual == 0.0, xa, trial)
        done = (np.abs(trial - xa) <= controls.tolerance * trial) | (residual == 0.0)
        x[active] = trial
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
