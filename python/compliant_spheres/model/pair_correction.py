"""The Garzó–Dufty correction J of the shear stress (MODEL.md "Closures", paper eq. 32)."""

import math


def pair_correction(e: float, pair_distribution: bool = True) -> float:
    """J(e): Berzi's dense-limit normalisation, or (1+e)/2 with the effect off."""
    base = (1.0 + e) / 2.0
    if not pair_distribution:
        return base
    # MODEL.md [choice]: half of the paper's printed eq. 32, so that eq. 10 and eq. 42 agree.
    return base + math.pi * (1.0 + e) ** 2 * (3.0 * e - 1.0) / (
        96.0 - 24.0 * (1.0 - e) ** 2 - 20.0 * (1.0 - e**2)
    )
