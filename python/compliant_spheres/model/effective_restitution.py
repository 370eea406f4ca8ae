"""The closure family "effective restitution": ε(e, μ, β0) of frictional spheres (MODEL.md, eqs. 33–34).

RESTITUTION_CLOSURES is the family's table, the only place a closure's name is spelt in Python
(the C++ twin is src/compliantSpheres/closures/EffectiveRestitution.H); the first entry is the
default. A new closure is a new entry.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

from .errors import check_name, out_of_range


def jenkins_zhang_2002(e: float, mu: float, beta0: float = 0.0) -> float:
    """Full Jenkins & Zhang (2002) form; its small-μ limit is paper eq. 33."""
    if mu == 0.0 or beta0 == -1.0:
        # β0 = −1: μ0 → ∞ and every friction term vanishes, so ε → e (the limit, not 0·∞).
        return e
    mu0 = 3.5 * mu * (1.0 + e) / (1.0 + beta0)
    sticking = 1.0 - (2.0 / math.pi) * math.atan(mu0)
    a1 = (mu / mu0) * (math.pi * mu0 * sticking + 2.0 * mu0**2 / (1.0 + mu0**2) * (1.0 - 2.0 * mu / mu0))
    a2 = 2.5 * (mu / mu0) * (0.5 * math.pi * mu0 * sticking + (mu0**2 - mu0**4) / (1.0 + mu0**2) ** 2)
    b1 = mu**2 / (1.0 + mu0**2)
    b2 = 0.5 * (mu / mu0) * (0.5 * math.pi * mu0 * sticking + mu0**2 / (1.0 + mu0**2))
    return e - 0.5 * (a1 - a2 * b1 / b2)


def chialvo_sundaresan_2013(e: float, mu: float, beta0: float = 0.0) -> float:
    """Chialvo & Sundaresan (2013): ε = e − (3/2) μ exp(−3μ); β0 does not enter."""
    return e - 1.5 * mu * math.exp(-3.0 * mu)


class RestitutionClosure(NamedTuple):
    """One effective restitution: ε(e, μ, β0) and where it comes from."""

    epsilon: Callable[[float, float, float], float]
    source: str


RESTITUTION_CLOSURES: dict[str, RestitutionClosure] = {
    "JenkinsZhang2002": RestitutionClosure(
        jenkins_zhang_2002, "Jenkins & Zhang 2002, Phys. Fluids 14, 1228; limits: paper eqs. 33-34"
    ),
    "ChialvoSundaresan2013": RestitutionClosure(
        chialvo_sundaresan_2013, "Chialvo & Sundaresan 2013, Phys. Fluids 25, 070603"
    ),
}
RESTITUTION_MODELS: tuple[str, ...] = tuple(RESTITUTION_CLOSURES)
DEFAULT_RESTITUTION = RESTITUTION_MODELS[0]


def check_restitution_model(model: str) -> str:
    """Return model if it is a known closure name."""
    return check_name("restitution", model, RESTITUTION_CLOSURES)


def effective_restitution(
    e: float, mu: float, beta0: float, model: str = DEFAULT_RESTITUTION, friction: bool = True
) -> float:
    """ε used in dissipation, pressure and η; e itself when friction is off."""
    closure = RESTITUTION_CLOSURES[check_restitution_model(model)]
    if not friction:
        return e
    return check_effective_restitution(closure.epsilon(e, mu, beta0), e, mu, beta0)


def check_effective_restitution(epsilon: float, e: float, mu: float, beta0: float) -> float:
    """ε must lie in (−1, 1); otherwise the inputs are outside the model's range (MODEL.md).

    Both closures keep ε in (−0.49, 1) over the admissible inputs (tests scan it), so this
    guards future closures and user-supplied values.
    """
    if not -1.0 < epsilon < 1.0:
        raise out_of_range(
            "epsilon",
            epsilon,
            "-1 < epsilon < 1",
            f"the inputs e = {e!r}, mu = {mu!r}, beta0 = {beta0!r} are outside the model's range",
        )
    return epsilon
