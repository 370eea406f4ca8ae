"""The closure family "contact-network stress ratio": s_el/p_el of the elastic stresses (φ ≥ φc).

NETWORK_STRESS_RATIOS is the family's table, the only place a row's name is spelt in Python (the
C++ twin is src/compliantSpheres/closures/NetworkStressRatio.H); the first entry is the default:
- `kinetic` (MODEL.md eqs. 45–46): the network carries the collisional ratio at φc,
  η = c_η σu'/T^½, so that s/p of the full model is the same in both regimes and independent of κ*
  (MODEL.md check 3);
- `exponential`: a rate-independent friction coefficient of the contact network that depends on the
  spheres' friction only, μ_el = μ∞ + (μ0 − μ∞) exp(−μ/μφ), with μφ the friction scale of the
  `exponential` φc(μ) (ClosureConstants.network_ratio_smooth, network_ratio_rough, phic_friction).
  The quasi-static stress ratio of sheared frictional DEM depends on μ and hardly on e (e.g. da Cruz
  et al. 2005, Phys. Rev. E 72, 021309; Chialvo, Sun & Sundaresan 2012, Phys. Rev. E 85, 021305,
  their μ_c; Peyneau & Roux 2008, Phys. Rev. E 78, 011307: ≈ 0.1 without friction); with it, s/p
  above φc moves from η at small κ* towards μ_el at large κ*, as the DEM's does (docs/dem.md).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

from .closure_constants import ClosureConstants
from .critical_volume_fraction import exponential_in_friction
from .errors import check_name


def _exponential(mu: float, constants: ClosureConstants) -> float:
    """μ_el = μ∞ + (μ0 − μ∞) exp(−μ/μφ): μ0 without friction, μ∞ for very rough spheres (φc's form)."""
    k = constants
    return exponential_in_friction(mu, k.network_ratio_smooth, k.network_ratio_rough, k.phic_friction)


class NetworkClosure(NamedTuple):
    """One network stress ratio μ_el(μ, constants), or None for the kinetic η, and its source."""

    ratio: Callable[[float, ClosureConstants], float] | None
    source: str


NETWORK_STRESS_RATIOS: dict[str, NetworkClosure] = {
    "kinetic": NetworkClosure(None, "MODEL.md (paper eqs. 45-46): eta, the collisional s/p at phic"),
    "exponential": NetworkClosure(
        _exponential,
        "rate-independent network friction mu_el(mu), exponential in mu (fitted to DEM, issue 17)",
    ),
}
NETWORK_MODELS: tuple[str, ...] = tuple(NETWORK_STRESS_RATIOS)
DEFAULT_NETWORK = NETWORK_MODELS[0]


def check_network_model(model: str) -> str:
    """Return model if it is a known closure name."""
    return check_name("network", model, NETWORK_STRESS_RATIOS)


def network_stress_ratio(mu: float, friction: bool, model: str, constants: ClosureConstants) -> float | None:
    """μ_el of the selected row (μ = 0 with friction off), or None for the kinetic η."""
    ratio = NETWORK_STRESS_RATIOS[check_network_model(model)].ratio
    return None if ratio is None else ratio(mu if friction else 0.0, constants)
