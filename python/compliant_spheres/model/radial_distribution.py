"""Radial distribution at contact g0(φ) and its derivative (MODEL.md "Closures")."""

import numpy as np

from .errors import out_of_range

RADIAL_MODELS: tuple[str, ...] = ("seed", "Torquato")
FREEZING_POINT = 0.49  # φ where Torquato's form switches to the jamming branch
# g0 of the dilute branch at φ = 0.49, g_CS(0.49) = 5.6916269… exactly, so that g0 is continuous
# there (MODEL.md, corrected 2026-12-16; the same expression as the C++ core, term by term)
TORQUATO_FREEZING_VALUE = (2 - 0.49) / (2 * (1 - 0.49) * (1 - 0.49) * (1 - 0.49))


def check_radial_model(model: str) -> str:
    """Return model if it is a known closure name."""
    if model not in RADIAL_MODELS:
        raise out_of_range("radial", model, " or ".join(RADIAL_MODELS))
    return model


def radial_distribution(phi: np.ndarray, phic: float, model: str = "seed") -> np.ndarray:
    """g0(φ) for φ < φc: seed eq. 7 with 0.64 → φc, or Torquato (1995)."""
    phi = np.asarray(phi, dtype=float)
    if check_radial_model(model) == "seed":
        return 0.85 / (phic - phi)
    dilute = (2.0 - phi) / (2.0 * (1.0 - phi) ** 3)
    dense = TORQUATO_FREEZING_VALUE * (phic - FREEZING_POINT) / (phic - phi)
    return np.where(phi < FREEZING_POINT, dilute, dense)


def radial_distribution_prime(phi: np.ndarray, phic: float, model: str = "seed") -> np.ndarray:
    """dg0/dφ of `radial_distribution`, analytic."""
    phi = np.asarray(phi, dtype=float)
    if check_radial_model(model) == "seed":
        return 0.85 / (phic - phi) ** 2
    dilute = (5.0 - 2.0 * phi) / (2.0 * (1.0 - phi) ** 4)
    dense = TORQUATO_FREEZING_VALUE * (phic - FREEZING_POINT) / (phic - phi) ** 2
    return np.where(phi < FREEZING_POINT, dilute, dense)
