"""Critical volume fraction φc(μ) (Chialvo, Sun & Sundaresan 2012, e = 0.7; MODEL.md)."""

import numpy as np

# (μ, φc) points of MODEL.md; linear between them, constant beyond μ = 1.
FRICTION_POINTS = np.array([0.0, 0.1, 0.3, 0.5, 1.0])
PHIC_POINTS = np.array([0.634, 0.613, 0.596, 0.587, 0.581])


def critical_volume_fraction(mu: float, friction: bool = True, phic: float | None = None) -> float:
    """φc: the user's value if given, else φc(μ) with friction on, else φc(0)."""
    if phic is not None:
        return float(phic)
    if not friction:
        return float(PHIC_POINTS[0])
    return float(np.interp(mu, FRICTION_POINTS, PHIC_POINTS))
