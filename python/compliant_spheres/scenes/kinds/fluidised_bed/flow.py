"""The [flow] of the scene kind `fluidisedBed` (Debian's twoPhaseEulerFoam fluidisedBed example)."""

from __future__ import annotations

from dataclasses import dataclass

PARTICLE_MODELS = ("compliantSpheres", "kineticTheory")


@dataclass(frozen=True)
class FluidisedBedFlow:
    """The [flow] of fluidisedBed: the air's inlet velocity, a characteristic u', the particle model."""

    inlet_velocity: float = 0.25  # m/s, interstitialInletVelocity of the example (up, +y)
    characteristic_shear_rate: float = 10.0  # 1/s: for κ* (kappa_star in [material]) only
    particle_model: str = "compliantSpheres"  # or Debian's stock "kineticTheory" (for comparisons)

    def __post_init__(self) -> None:
        """The admissible ranges."""
        if not self.inlet_velocity >= 0.0:
            raise ValueError(
                f"flow.inlet_velocity = {self.inlet_velocity!r} is out of range; admissible: >= 0"
            )
        if not self.characteristic_shear_rate > 0.0:
            raise ValueError(
                f"flow.characteristic_shear_rate = {self.characteristic_shear_rate!r} is out of range; "
                "admissible: > 0"
            )
        if self.particle_model not in PARTICLE_MODELS:
            raise ValueError(
                f"flow.particle_model = {self.particle_model!r} is out of range; admissible: "
                + ", ".join(PARTICLE_MODELS)
            )

    @property
    def shear_rate(self) -> float:
        """The u' at which kappa_star is given."""
        return self.characteristic_shear_rate
