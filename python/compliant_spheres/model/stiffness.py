"""What stiffness costs in time: the softest numerical Young's modulus a scene may run at.

A CFD step must not outrun the elastic wave of the contact network: c = ((π/8) E/ρp)^½ (pPrime =
(π/8) E in the jammed regime, MODEL.md), which crosses a cell of size Δx in Δx/c. For glass
(E = 63 GPa) that is 3e-7 s per mm. But the stresses a dense flow carries are set by its weight and
its boundaries, not by E:

- below φc the model tends to its rigid limit as κ* grows (MODEL.md check 2);
- above φc a softer contact network changes φ by p/((π/8) E), not the stresses.

So the planner compares models at the same pressure and shear rate, the way a flow meets them: for
every (p, u') of the [plan] ranges (`pressure` in Pa and `shear_rate`) it finds φ with p(φ, u') = p
(bisection: p grows with φ) for the material's stiffness and for a softer candidate, and measures
the relative errors of φ, s (= s/p, at equal p) and T. The softest candidate whose errors are within
the [plan] tolerance (p's tolerance for φ) is chosen, by bisection in log E between the material's E
and `SOFTEST` (the errors grow as E falls). The answer reports the wave speed and the time step
that buys per millimetre of cell.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .controls import Limiters
from .material import Material
from .rheology import Closures, CompliantSpheres

SOFTEST = 1e3  # Pa: below this, jelly rather than grains
PHI_CEILING = 0.99  # the bisection's upper bracket of φ (the model holds elastic parts beyond 0.64)
BISECTIONS = 60  # on φ: 0.99/2**60 is far below any tolerance
LOG_STEPS = 24  # on log10 E: a factor of 10**(11/2**24) of E at the end, far below any tolerance


def elastic_wave_speed(youngs_modulus: float, rho_p: float) -> float:
    """c = (pPrime/ρp)^½ with the jammed regime's pPrime = (π/8) E (MODEL.md) [m/s]."""
    return math.sqrt(math.pi / 8 * youngs_modulus / rho_p)


@dataclass(frozen=True)
class StiffnessChoice:
    """The chosen numerical stiffness, its errors against the material's, and what it buys."""

    material_youngs_modulus: float
    youngs_modulus: float
    errors: dict[str, float]  # phi, s, T: max relative errors over the (p, u') grid
    rho_p: float

    @property
    def wave_speed(self) -> float:
        """c = ((π/8) E/ρp)^½ of the chosen stiffness [m/s]."""
        return elastic_wave_speed(self.youngs_modulus, self.rho_p)

    @property
    def material_wave_speed(self) -> float:
        """c of the material's own stiffness [m/s]."""
        return elastic_wave_speed(self.material_youngs_modulus, self.rho_p)

    def crossing_time(self, cell: float = 1e-3) -> float:
        """Δx/c: the time the elastic wave takes to cross a cell [s] (1 mm by default)."""
        return cell / self.wave_speed

    @property
    def speedup(self) -> float:
        """How many times larger the stable time step is than at the material's stiffness."""
        return self.material_wave_speed / self.wave_speed

    def summary(self) -> str:
        """The choice in two lines."""
        errors = ", ".join(f"{q} {v:.2g}" for q, v in self.errors.items())
        return (
            f"stiffness: E = {self.youngs_modulus:.3g} Pa instead of {self.material_youngs_modulus:.3g} Pa "
            f"(max relative error at equal p and u': {errors})\n"
            f"elastic wave c = {self.wave_speed:.3g} m/s instead of {self.material_wave_speed:.3g} m/s: "
            f"Δx/c = {self.crossing_time():.3g} s per mm of cell, a time step {self.speedup:.3g} times larger"
        )


def volume_fraction_at_pressure(
    model: CompliantSpheres, pressure: np.ndarray, shear_rate: np.ndarray
) -> np.ndarray:
    """φ with p(φ, u') = pressure, by bisection (NaN where even PHI_CEILING carries less)."""
    pressure, shear_rate = np.broadcast_arrays(np.asarray(pressure, float), np.asarray(shear_rate, float))
    low, high = np.zeros(pressure.shape), np.full(pressure.shape, PHI_CEILING)
    reachable = model.evaluate(high, shear_rate, 0.0).p >= pressure
    for _ in range(BISECTIONS):
        middle = 0.5 * (low + high)
        above = model.evaluate(middle, shear_rate, 0.0).p >= pressure
        high, low = np.where(above, middle, high), np.where(above, low, middle)
    return np.where(reachable, 0.5 * (low + high), np.nan)


def _relative(candidate: np.ndarray, reference: np.ndarray) -> float:
    """max |c − r|/|r|; inf where the candidate has no state (NaN) and the reference has one."""
    if np.any(np.isnan(candidate) & ~np.isnan(reference)):
        return math.inf
    with np.errstate(divide="ignore", invalid="ignore"):
        errors = np.where(candidate == reference, 0.0, np.abs(candidate - reference) / np.abs(reference))
    compared = errors[~np.isnan(errors)]  # states neither stiffness reaches are not compared
    return float(compared.max()) if compared.size else 0.0


class StiffnessPlanner:
    """Errors of softer numerical stiffnesses against the material's, at equal (p, u')."""

    def __init__(
        self,
        material: Material,
        effects,
        closures: Closures | None,
        limiters: Limiters | None,
        pressure: tuple[float, float],
        shear_rate: tuple[float, float],
        points: int = 25,
    ):
        """The scene's material, effects, closures; the (p, u') ranges of its [plan]."""
        if not material.has_stiffness:
            raise ValueError("youngs_modulus = None is out of range; admissible: kn or youngs_modulus > 0")
        self.material, self.effects = material, effects
        self.closures, self.limiters = closures or Closures(), limiters or Limiters()
        p = np.geomspace(*pressure, points if pressure[1] > pressure[0] else 1)
        rate = np.geomspace(*shear_rate, points if shear_rate[1] > shear_rate[0] else 1)
        self.pressure, self.shear_rate = (g.ravel() for g in np.meshgrid(p, rate, indexing="ij"))
        self.reference = self._states(material.young)

    def _states(self, youngs_modulus: float) -> dict[str, np.ndarray]:
        """φ, s/p and T on the grid for one stiffness."""
        material = replace(self.material, kn=None, youngs_modulus=youngs_modulus)
        model = CompliantSpheres(material, self.effects, self.closures, self.limiters)
        phi = volume_fraction_at_pressure(model, self.pressure, self.shear_rate)
        out = model.evaluate(np.nan_to_num(phi), self.shear_rate, 0.0)
        keep = ~np.isnan(phi)
        return {
            "phi": phi,
            "s": np.where(keep, np.asarray(out.ratio), np.nan),
            "T": np.where(keep, np.asarray(out.T), np.nan),
        }

    def errors(self, youngs_modulus: float) -> dict[str, float]:
        """Max relative errors of φ, s and T at this stiffness against the material's."""
        states = self._states(youngs_modulus)
        return {q: _relative(states[q], self.reference[q]) for q in ("phi", "s", "T")}

    def choose(self, tolerance: dict[str, float]) -> StiffnessChoice:
        """The softest E (≥ SOFTEST) within tolerance: φ against p's tolerance, s and T their own."""
        limits = {"phi": tolerance["p"], "s": tolerance["s"], "T": tolerance["T"]}

        def within(errors: dict[str, float]) -> bool:
            return all(errors[q] <= limits[q] for q in limits)

        stiff = math.log10(self.material.young)
        soft = math.log10(min(SOFTEST, self.material.young))
        if within(self.errors(10**soft)):
            stiff = soft
        else:
            for _ in range(LOG_STEPS):  # within at `stiff`, not at `soft`
                middle = 0.5 * (stiff + soft)
                if within(self.errors(10**middle)):
                    stiff = middle
                else:
                    soft = middle
        chosen = 10**stiff if stiff < math.log10(self.material.young) else self.material.young
        return StiffnessChoice(self.material.young, chosen, self.errors(chosen), self.material.rho_p)
