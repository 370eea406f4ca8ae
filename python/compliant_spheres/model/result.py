"""What the model returns for a batch of states, and its dimensionless forms (MODEL.md)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

REGIMES: tuple[str, ...] = ("collisional", "jammed", "inadmissible")


@dataclass
class Result:
    """Outputs per state (numpy arrays of the broadcast input shape; 0-d for scalars)."""

    phi: np.ndarray
    shear_rate: np.ndarray
    div_u: np.ndarray
    T: np.ndarray
    p: np.ndarray
    s: np.ndarray
    ratio: np.ndarray
    L: np.ndarray
    regime: np.ndarray  # strings from REGIMES
    collision_frequency: np.ndarray
    p_prime: np.ndarray
    nu: np.ndarray
    Gamma: np.ndarray  # dissipation rate of fluctuation energy, W/m³ = Pa/s (MODEL.md)
    rcp_limited: np.ndarray
    rigid_limited: np.ndarray
    nu_capped: np.ndarray
    iterations: np.ndarray
    rho_p: float
    sigma: float

    def _shear_scale(self) -> np.ndarray:
        """σu', the velocity scale of the dimensionless forms."""
        return self.sigma * self.shear_rate

    @property
    def T_star(self) -> np.ndarray:
        """T* = T/(σu')²."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.T / self._shear_scale() ** 2

    @property
    def p_star(self) -> np.ndarray:
        """p* = p/(ρp σ² u'²)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.p / (self.rho_p * self._shear_scale() ** 2)

    @property
    def s_star(self) -> np.ndarray:
        """s* = s/(ρp σ² u'²)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.s / (self.rho_p * self._shear_scale() ** 2)

    def counts(self) -> dict[str, int]:
        """How many states fell in each regime and under each limiter."""
        counts = {name: int(np.count_nonzero(self.regime == name)) for name in REGIMES}
        counts["rcp_limited"] = int(np.count_nonzero(self.rcp_limited))
        counts["rigid_limited"] = int(np.count_nonzero(self.rigid_limited))
        counts["nu_capped"] = int(np.count_nonzero(self.nu_capped))
        counts["max_iterations"] = int(np.max(self.iterations, initial=0))
        return counts


def kappa_star(kn: float, rho_p: float, sigma: float, shear_rate: float) -> float:
    """κ* = kn/(ρp σ³ u'²)."""
    return kn / (rho_p * sigma**3 * shear_rate**2)
