"""User-set numerical constants: the limiters and the T solve's controls (docs/model-notes.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import out_of_range


@dataclass(frozen=True)
class Limiters:
    """Where the model is singular or unbounded, how it is limited."""

    rcp_gap: float = 1e-4  # δ: B, L, T are evaluated at min(φ, 0.64 − δ)
    phic_gap: float = 1e-3  # rigid spheres in CFD mode: g0 at φc − phic_gap
    nu_max: float | None = None  # cap on ν; None = uncapped (ν = inf at a jammed, unsheared point)
    limit_rigid: bool = False  # CFD mode: limit rigid φ ≥ φc − phic_gap instead of marking it
    strict: bool = False  # raise instead of marking inadmissible points

    def __post_init__(self) -> None:
        """Check the ranges of docs/model-notes.md."""
        if not 0.0 < self.rcp_gap < 0.15:
            raise out_of_range("rcp_gap", self.rcp_gap, "0 < rcp_gap < 0.15")
        if not 0.0 < self.phic_gap < 0.1:
            raise out_of_range("phic_gap", self.phic_gap, "0 < phic_gap < 0.1")
        if self.nu_max is not None and not (self.nu_max > 0.0 and not math.isnan(self.nu_max)):
            raise out_of_range("nu_max", self.nu_max, "> 0 or None")


@dataclass(frozen=True)
class SolveControls:
    """Tolerance and iteration cap of the cubic branch of the T solve."""

    tolerance: float = 1e-14  # relative step |Δx|/x at which Newton stops
    max_iterations: int = 100

    def __post_init__(self) -> None:
        """Check the ranges of docs/model-notes.md."""
        if not 1e-16 <= self.tolerance <= 1e-2:
            raise out_of_range("tolerance", self.tolerance, "1e-16 <= tolerance <= 1e-2")
        if int(self.max_iterations) != self.max_iterations or not 1 <= self.max_iterations <= 10000:
            raise out_of_range("max_iterations", self.max_iterations, "an integer in [1, 10000]")
