"""The material of the spheres and its admissible ranges (MODEL.md "Symbols and inputs")."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import out_of_range


@dataclass(frozen=True)
class Material:
    """Sphere diameter, density, restitution, friction and contact stiffness (SI units)."""

    sigma: float
    rho_p: float
    e: float
    mu: float
    beta0: float = 0.0
    kn: float | None = None
    youngs_modulus: float | None = None
    phic: float | None = None

    def __post_init__(self) -> None:
        """Check every parameter against MODEL.md's admissible range."""
        _require(self.sigma, "sigma", lambda v: v > 0, "> 0")
        _require(self.rho_p, "rho_p", lambda v: v > 0, "> 0")
        _require(self.e, "e", lambda v: 0 < v < 1, "0 < e < 1")
        _require(self.mu, "mu", lambda v: v >= 0, ">= 0")
        _require(self.beta0, "beta0", lambda v: -1 <= v <= 1, "-1 <= beta0 <= 1")
        if self.kn is not None and self.youngs_modulus is not None:
            raise out_of_range("kn", self.kn, "give kn or youngs_modulus, not both")
        if self.kn is not None:
            _require(self.kn, "kn", lambda v: v > 0, "> 0")
        if self.youngs_modulus is not None:
            _require(self.youngs_modulus, "youngs_modulus", lambda v: v > 0, "> 0")
        if self.phic is not None:
            _require(self.phic, "phic", lambda v: 0.49 < v < 0.64, "0.49 < phic < 0.64")

    @property
    def has_stiffness(self) -> bool:
        """Whether kn or E was given."""
        return self.kn is not None or self.youngs_modulus is not None

    @property
    def young(self) -> float:
        """Young's modulus E = 4 kn/(π σ) (MODEL.md, symbols table)."""
        if self.youngs_modulus is not None:
            return float(self.youngs_modulus)
        if self.kn is None:
            raise out_of_range("kn", None, "> 0", "needed when compliance is on")
        return 4.0 * self.kn / (math.pi * self.sigma)

    @property
    def stiffness(self) -> float:
        """Contact stiffness kn = (π/4) E σ."""
        if self.kn is not None:
            return float(self.kn)
        return math.pi / 4.0 * self.young * self.sigma


def _require(value: float, name: str, admissible, text: str) -> None:
    """Raise the named ValueError unless value is a finite number satisfying admissible."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise out_of_range(name, value, text) from None
    if not math.isfinite(number) or not admissible(number):
        raise out_of_range(name, value, text)
