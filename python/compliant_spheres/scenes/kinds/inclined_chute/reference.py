"""The 1-D solution of steady, fully developed flow down an incline with the local rheology.

A layer of depth h on a bumpy (no-slip) base inclined at θ, uniform along the slope, y normal to
the base. The momentum balance across the depth (the gas's share is neglected: ρg/ρp ~ 5e-4) is

    dp/dy = −ρp φ g cosθ,   ds/dy = −ρp φ g sinθ   ⇒   s/p = tanθ at every depth,

with p = s = 0 at the free surface y = h. In simple shear the model's s/p depends on φ alone
(MODEL.md: s/p = η = [4J/(5√π(1+ε))] σu'/T^½, and σu'/T^½ = (A B)^−½ there), so φ is the
same at every depth: φ* solves s/p(φ*) = tanθ. Then

    p(y) = ρp φ* g cosθ (h − y),    u'(y) from p(φ*, u') = p(y),    u(y) = ∫₀^y u' dy',

and T(y), s(y) from the model at (φ*, u'(y)). s/p(φ) is flat below φ = 0.49 (no correlation,
B = 1) and falls above it, so a steady flow exists for tanθ between s/p(0.64 − δ) and s/p(0.49)
(`steady_range`); outside, the layer accelerates or stops.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ....model import CompliantSpheres

PHI_DILUTE = 0.49  # below it, s/p is the same for every φ (MODEL.md "Correlation length": B = 1)


@dataclass(frozen=True)
class ChuteProfile:
    """The 1-D solution at heights y (SI units)."""

    y: np.ndarray
    phi: np.ndarray
    shear_rate: np.ndarray
    u: np.ndarray
    T: np.ndarray
    p: np.ndarray
    s: np.ndarray
    depth: float
    theta: float  # radians
    quantities: tuple[str, ...] = ("phi", "u", "T", "p")  # what the check compares (μ(I) has no T)


def stress_ratio(model: CompliantSpheres, phi: np.ndarray | float) -> np.ndarray:
    """s/p in simple shear at φ (independent of u' for every effects set with the kinetic network)."""
    if model.network_ratio is not None:
        # With the network's own μ_el, s/p above φc depends on u' as well: no φ* of tanθ alone
        raise ValueError(
            f"model.network = {model.closures.network!r} is out of range for inclinedChute; admissible: "
            'kinetic (its 1-D solution needs s/p independent of u\'; give network = "kinetic")'
        )
    return np.asarray(model.evaluate(phi, 1.0).ratio, dtype=float)


def steady_range(model: CompliantSpheres) -> tuple[float, float]:
    """The slopes tanθ of steady flows: (s/p just below random close packing, s/p at φ = 0.49)."""
    densest = 0.64 - 2.0 * model.limiters.rcp_gap
    if not model.effects.compliance:
        densest = min(densest, model.phic - 2.0 * model.limiters.phic_gap)
    return float(stress_ratio(model, densest)), float(stress_ratio(model, PHI_DILUTE))


def steady_volume_fraction(model: CompliantSpheres, theta: float) -> float:
    """φ* with s/p(φ*) = tanθ (bisection; θ in radians)."""
    low_ratio, high_ratio = steady_range(model)
    slope = math.tan(theta)
    if not low_ratio < slope < high_ratio:
        low, high = math.degrees(math.atan(low_ratio)), math.degrees(math.atan(high_ratio))
        raise ValueError(
            f"flow.theta = {math.degrees(theta)!r} is out of range; admissible: {low:.4g} < theta < "
            f"{high:.4g} degrees (s/p of the model between phi = 0.64 and 0.49: steady flow)"
        )
    lo, hi = PHI_DILUTE, 0.64 - 2.0 * model.limiters.rcp_gap  # ratio decreasing on [lo, hi]
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if stress_ratio(model, mid) > slope:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def shear_rate_for_pressure(model: CompliantSpheres, phi: float, pressure: np.ndarray) -> np.ndarray:
    """u' with p(φ, u') = pressure, per entry (bisection in log u'; p grows with u')."""
    pressure = np.asarray(pressure, dtype=float)
    floor = float(model.evaluate(phi, 0.0).p)  # the rate-independent part (jammed) or 0
    lo = np.full(pressure.shape, -12.0)
    hi = np.full(pressure.shape, 8.0)
    for _ in range(120):
        mid = 0.5 * (lo + hi)
        above = model.evaluate(phi, 10.0**mid).p > pressure
        hi = np.where(above, mid, hi)
        lo = np.where(above, lo, mid)
    rate = 10.0 ** (0.5 * (lo + hi))
    return np.where(pressure > floor, rate, 0.0)


def _shear_rates(
    model: CompliantSpheres, phi: np.ndarray, pressure: np.ndarray, steps: int = 64
) -> np.ndarray:
    """u' with p(φ, u') = pressure per entry, φ per entry below φc (bisection in log u'; 0 where p = 0)."""
    lo, hi = np.full(pressure.shape, -12.0), np.full(pressure.shape, 8.0)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        above = model.evaluate(phi, 10.0**mid).p > pressure
        hi, lo = np.where(above, mid, hi), np.where(above, lo, mid)
    return np.where(pressure > 0.0, 10.0 ** (0.5 * (lo + hi)), 0.0)


def rate_dependent_chute_profile(
    model: CompliantSpheres, theta: float, depth: float, g: float = 9.81, points: int = 401
) -> ChuteProfile:
    """The 1-D solution for closures whose s/p depends on u' as well as φ (the network's own μ_el, with
    the sharp onset: the layer stays below φc, where its ratio is c_η σu'/T^½ with B softened by τc u').
    At each height (φ, u') solve s/p = tanθ and p = ρp g cosθ ∫_y^h φ dy; the weight's φ by fixed point."""
    if model.closures.onset != "sharp":
        raise ValueError(
            f"model.onset = {model.closures.onset!r} is out of range for inclinedChute with model.network = "
            f"{model.closures.network!r}; admissible: sharp (a smooth onset puts μ_el p_el below φc)"
        )
    slope, rho_p = math.tan(theta), model.material.rho_p
    y = np.linspace(0.0, depth, points)
    top = model.phic * (1.0 - 1e-12)
    low, high = (float(model.evaluate(f, 1.0).ratio) for f in (top, PHI_DILUTE))
    if not low < slope < high:
        lowest, highest = math.degrees(math.atan(low)), math.degrees(math.atan(high))
        raise ValueError(
            f"flow.theta = {math.degrees(theta)!r} is out of range; admissible: {lowest:.4g} < theta < "
            f"{highest:.4g} degrees (s/p of the model between phi = phic and 0.49)"
        )
    phi = np.full(points, 0.5 * (PHI_DILUTE + top))
    for _ in range(8):
        weight = rho_p * g * math.cos(theta) * phi
        above = np.concatenate(
            [np.cumsum((0.5 * (weight[1:] + weight[:-1]) * np.diff(y))[::-1])[::-1], [0.0]]
        )
        lo, hi = np.full(points, PHI_DILUTE), np.full(points, top)
        for _ in range(52):
            mid = 0.5 * (lo + hi)
            ratio = model.evaluate(mid, _shear_rates(model, mid, above)).ratio
            lo, hi = np.where(ratio > slope, mid, lo), np.where(ratio > slope, hi, mid)
        new = 0.5 * (lo + hi)
        change, phi = float(np.max(np.abs(new - phi))), new
        if change < 1e-14:
            break
    return _profile(model, theta, depth, y, phi, _shear_rates(model, phi, above))


def _profile(
    model: CompliantSpheres, theta: float, depth: float, y: np.ndarray, phi: np.ndarray, rate: np.ndarray
) -> ChuteProfile:
    """The ChuteProfile of φ(y) and u'(y): u from the base (no slip), T, p, s the model's there."""
    u = np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(y))])
    state = model.evaluate(phi, rate)
    return ChuteProfile(
        y=y,
        phi=phi,
        shear_rate=rate,
        u=u,
        T=np.asarray(state.T),
        p=np.asarray(state.p),
        s=np.asarray(state.s),
        depth=depth,
        theta=theta,
    )


def chute_profile(
    model: CompliantSpheres, theta: float, depth: float, g: float = 9.81, points: int = 401
) -> ChuteProfile:
    """The 1-D solution on `points` heights from the base to the free surface (θ in radians); closures
    whose s/p depends on u' too (the calibrated preset's network) take rate_dependent_chute_profile."""
    if model.network_ratio is not None:
        return rate_dependent_chute_profile(model, theta, depth, g, points)
    rho_p = model.material.rho_p
    phi = steady_volume_fraction(model, theta)
    y = np.linspace(0.0, depth, points)
    pressure = rho_p * phi * g * math.cos(theta) * (depth - y)
    rate = shear_rate_for_pressure(model, phi, pressure)
    return _profile(model, theta, depth, y, np.full_like(y, phi), rate)
