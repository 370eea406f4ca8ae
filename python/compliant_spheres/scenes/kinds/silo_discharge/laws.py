"""Beverloo's law for a 2-D silo (a slot of width D, flow per unit thickness) and its fit.

    W = C ρb √g (D − k σ)^(3/2),   ρb = φb ρp the fill's bulk density,

the 2-D form of Beverloo, Leniger & van de Velde 1961 (Chem. Eng. Sci. 15, 260): the grains cross
the orifice at the speed of a fall through a height ∝ D, the "empty annulus" kσ next to its edges
carrying none. PUBLISHED holds the constants this project compares with (docs/validation.md
"Silo"); `fit_beverloo` fits C, k and the exponent to a sweep's W(D).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
from scipy.optimize import curve_fit

if TYPE_CHECKING:
    from ...schema import Scene


class BeverlooConstants(NamedTuple):
    """One published row: C, k, the exponent, and where it comes from."""

    C: float
    k: float
    exponent: float
    source: str


# The published 2-D constants (volume rate per unit thickness times the bulk density). Read from a
# secondary compilation that cites the papers' sections and equations; not yet checked against the
# papers themselves (docs/validation.md "Silo" says so).
PUBLISHED: dict[str, BeverlooConstants] = {
    "Staron 2012, mu(I) continuum": BeverlooConstants(
        1.4, 0.0, 1.5, "Staron, Lagrée & Popinet 2012, Phys. Fluids 24, 103301, sec. III (k = 0)"
    ),
    "Staron 2014, mu(I) continuum": BeverlooConstants(
        1.55, 0.56, 1.5, "Staron, Lagrée & Popinet 2014, Eur. Phys. J. E 37:5, eqs. 4-5"
    ),
    "Staron 2014, contact dynamics": BeverlooConstants(
        1.22, 2.17, 1.5, "Staron, Lagrée & Popinet 2014, Eur. Phys. J. E 37:5 (rigid discs, friction 0.5)"
    ),
}
REFERENCE = "Staron 2014, contact dynamics"  # the row `beverloo_rate` uses: discrete grains, not a continuum


def bulk_fraction(scene: Scene) -> float:
    """φb: the fill's initial volume fraction (uniform φ0, or the static bed's, ~φc)."""
    if scene.flow.phi0 is not None:
        return scene.flow.phi0
    return float(scene.reference().network_onset_phi)


def beverloo_rate(scene: Scene, row: str = REFERENCE) -> float:
    """W of the published row at the scene's orifice [kg/(m s)] (0 where D ≤ kσ)."""
    c = PUBLISHED[row]
    rho_b = bulk_fraction(scene) * scene.material.rho_p
    opening = max(scene.flow.orifice - c.k * scene.material.sigma, 0.0)
    return c.C * rho_b * math.sqrt(scene.flow.g) * opening**c.exponent


def beverloo_coefficient(rate: float, scene: Scene) -> float:
    """C = W/(ρb √g D^1.5): the module's 2-D law (Beverloo et al. 1961) with k = 0 and exponent 3/2,
    solved for C at a measured W [kg/(m s)]."""
    rho_b = bulk_fraction(scene) * scene.material.rho_p
    return rate / (rho_b * math.sqrt(scene.flow.g) * scene.flow.orifice**1.5)


class BeverlooFit(NamedTuple):
    """C, k, the exponent fitted to W(D), and the fit's largest relative residual."""

    C: float
    k: float
    exponent: float
    residual: float


def fit_beverloo(
    orifices: np.ndarray,
    rates: np.ndarray,
    sigma: float,
    rho_b: float,
    g: float,
    exponent: float | None = None,
) -> BeverlooFit:
    """Least squares on ln W = ln(C ρb √g) + n ln(D − kσ), n fitted (or held at `exponent`)."""
    d, w = np.asarray(orifices, float), np.asarray(rates, float)
    if d.size < (2 if exponent is not None else 3) or (w <= 0).any():
        raise ValueError("fit_beverloo: needs >= 3 orifices (2 with the exponent held) and W > 0 at each")
    scale = rho_b * math.sqrt(g)

    def model(x: np.ndarray, log_c: float, k: float, *n: float) -> np.ndarray:
        power = n[0] if n else exponent
        return log_c + power * np.log(np.maximum(x - k * sigma, 1e-12 * sigma))

    start = [math.log(w[-1] / (scale * d[-1] ** 1.5)), 1.0] + ([] if exponent is not None else [1.5])
    upper_k = 0.99 * d.min() / sigma
    bounds = (
        [-np.inf, -10.0] + ([] if exponent is not None else [0.5]),
        [np.inf, upper_k] + ([] if exponent is not None else [3.0]),
    )
    params, _ = curve_fit(model, d, np.log(w / scale), p0=start, bounds=bounds, maxfev=20000)
    n = params[2] if exponent is None else exponent
    fitted = scale * np.exp(model(d, *params))
    return BeverlooFit(
        float(math.exp(params[0])), float(params[1]), float(n), float(np.abs(fitted / w - 1).max())
    )
