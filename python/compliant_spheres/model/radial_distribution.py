"""The closure family "radial distribution at contact": g0(φ), dg0/dφ for φ < φc (MODEL.md "Closures").

RADIAL_DISTRIBUTIONS is the family's table, the only place a closure's name is spelt in Python
(the C++ twin is src/compliantSpheres/closures/RadialDistribution.H); the first entry is the
default. A new closure is a new entry.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from .closure_constants import LITERATURE, ClosureConstants
from .errors import check_name

FREEZING_POINT = 0.49  # φ where Torquato's form switches to the jamming branch
# g0 of the dilute branch at φ = 0.49, g_CS(0.49) = 5.6916269… exactly, so that g0 is continuous
# there (MODEL.md, corrected 2026-12-16; the same expression as the C++ core, term by term)
TORQUATO_FREEZING_VALUE = (2 - 0.49) / (2 * (1 - 0.49) * (1 - 0.49) * (1 - 0.49))
SEED_CONTACT_VALUE = 0.85  # paper eq. 7
CHIALVO_SUNDARESAN_DENSE = LITERATURE.radial_dense  # c of c φ²/(φc − φ)^{3/2} (CS2013 eq. 31)


class RadialClosure(NamedTuple):
    """One radial distribution: g0(φ, φc, constants), its analytic dg0/dφ, and where it comes from."""

    g0: Callable[..., np.ndarray]
    g0_prime: Callable[..., np.ndarray]
    source: str


def _carnahan_starling(phi: np.ndarray) -> np.ndarray:
    """g_CS = (2 − φ)/(2 (1 − φ)³)."""
    return (2.0 - phi) / (2.0 * (1.0 - phi) ** 3)


def _carnahan_starling_prime(phi: np.ndarray) -> np.ndarray:
    """dg_CS/dφ = (5 − 2φ)/(2 (1 − φ)⁴)."""
    return (5.0 - 2.0 * phi) / (2.0 * (1.0 - phi) ** 4)


def _torquato(phi: np.ndarray, phic: float, constants: ClosureConstants = LITERATURE) -> np.ndarray:
    """g_CS below 0.49, g_CS(0.49) (φc − 0.49)/(φc − φ) above (Torquato 1995)."""
    dense = TORQUATO_FREEZING_VALUE * (phic - FREEZING_POINT) / (phic - phi)
    return np.where(phi < FREEZING_POINT, _carnahan_starling(phi), dense)


def _torquato_prime(phi: np.ndarray, phic: float, constants: ClosureConstants = LITERATURE) -> np.ndarray:
    """dg0/dφ of `_torquato`."""
    dense = TORQUATO_FREEZING_VALUE * (phic - FREEZING_POINT) / (phic - phi) ** 2
    return np.where(phi < FREEZING_POINT, _carnahan_starling_prime(phi), dense)


def _chialvo_sundaresan(phi: np.ndarray, phic: float, constants: ClosureConstants = LITERATURE) -> np.ndarray:
    """g_CS + c φ²/(φc − φ)^{3/2}: dilute like g_CS, diverging as (φc − φ)^{−3/2} (CS2013 eq. 31)."""
    gap = phic - phi
    return _carnahan_starling(phi) + constants.radial_dense * phi * phi / (gap * np.sqrt(gap))


def _chialvo_sundaresan_prime(
    phi: np.ndarray, phic: float, constants: ClosureConstants = LITERATURE
) -> np.ndarray:
    """dg0/dφ of `_chialvo_sundaresan`: the dense term gives c φ (2(φc − φ) + (3/2)φ)/(φc − φ)^{5/2}."""
    gap = phic - phi
    dense = constants.radial_dense * phi * (2.0 * gap + 1.5 * phi) / (gap * gap * np.sqrt(gap))
    return _carnahan_starling_prime(phi) + dense


def _chialvo_sundaresan_dense(
    phi: np.ndarray, phic: float, constants: ClosureConstants = LITERATURE
) -> np.ndarray:
    """c φc²/(φc − φ)^{3/2}: CS2013 eq. 31's divergent term with φ² at φc², for dense flows only."""
    gap = phic - phi
    return constants.radial_dense * phic * phic / (gap * np.sqrt(gap))


def _chialvo_sundaresan_dense_prime(
    phi: np.ndarray, phic: float, constants: ClosureConstants = LITERATURE
) -> np.ndarray:
    """dg0/dφ of `_chialvo_sundaresan_dense`: (3/2) c φc²/(φc − φ)^{5/2}."""
    gap = phic - phi
    return 1.5 * constants.radial_dense * phic * phic / (gap * gap * np.sqrt(gap))


RADIAL_DISTRIBUTIONS: dict[str, RadialClosure] = {
    "seed": RadialClosure(
        lambda phi, phic, constants=LITERATURE: SEED_CONTACT_VALUE / (phic - phi),
        lambda phi, phic, constants=LITERATURE: SEED_CONTACT_VALUE / (phic - phi) ** 2,
        "Jenkins & Berzi eq. 7 with 0.64 -> phic (section 4)",
    ),
    "Torquato": RadialClosure(
        _torquato, _torquato_prime, "Torquato 1995, Phys. Rev. E 51, 3170 (paper ref. 8)"
    ),
    "ChialvoSundaresan2013": RadialClosure(
        _chialvo_sundaresan,
        _chialvo_sundaresan_prime,
        "Chialvo & Sundaresan 2013, Phys. Fluids 25, 070603, eq. 31",
    ),
    # The dense limit of the row above (its Carnahan–Starling part stays finite at φc): g0(0) is
    # c φc^{1/2}, not 1, as the seed's (eq. 7) is 0.85/φc; it fits the DEM as well as the full row
    # at the seed's cost (docs/dem.md "Calibration")
    "ChialvoSundaresan2013Dense": RadialClosure(
        _chialvo_sundaresan_dense,
        _chialvo_sundaresan_dense_prime,
        "Chialvo & Sundaresan 2013, eq. 31, its dense limit c phic^2/(phic - phi)^(3/2)",
    ),
}
RADIAL_MODELS: tuple[str, ...] = tuple(RADIAL_DISTRIBUTIONS)
DEFAULT_RADIAL = RADIAL_MODELS[0]


def inelastic_dense_constants(epsilon: float, constants: ClosureConstants = LITERATURE) -> ClosureConstants:
    """The constants with the dense coefficient c (CS2013 eq. 31) replaced by c (1 − ε)^β, the material's."""
    # At a given T, DEM spheres collide the more often, against kinetic theory's molecular chaos, the
    # more dissipative they are (docs/model-notes.md "Inelastic contact value"); β = 0: the literature's c.
    # x**0.0 is 1.0 exactly, so the literature's rows are unchanged to the last bit.
    scale = (1.0 - epsilon) ** constants.radial_inelasticity_exponent
    return dataclasses.replace(constants, radial_dense=constants.radial_dense * scale)


def check_radial_model(model: str) -> str:
    """Return model if it is a known closure name."""
    return check_name("radial", model, RADIAL_DISTRIBUTIONS)


def radial_distribution(
    phi: np.ndarray, phic: float, model: str = DEFAULT_RADIAL, constants: ClosureConstants = LITERATURE
) -> np.ndarray:
    """g0(φ) for φ < φc by the named closure."""
    return RADIAL_DISTRIBUTIONS[check_radial_model(model)].g0(np.asarray(phi, dtype=float), phic, constants)


def radial_distribution_prime(
    phi: np.ndarray, phic: float, model: str = DEFAULT_RADIAL, constants: ClosureConstants = LITERATURE
) -> np.ndarray:
    """dg0/dφ of `radial_distribution`, analytic."""
    closure = RADIAL_DISTRIBUTIONS[check_radial_model(model)]
    return closure.g0_prime(np.asarray(phi, dtype=float), phic, constants)
