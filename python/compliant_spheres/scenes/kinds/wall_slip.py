"""Johnson & Jackson's particle wall slip as Debian's JohnsonJacksonParticleSlip applies it, from the
reference's state: what the kinds with a frictional wall (inclinedChute, columnCollapse) share.

The condition (OpenFOAM v1912, phaseCompressible JohnsonJacksonParticleSlip; Johnson & Jackson 1987,
J. Fluid Mech. 176, 67) sets the wall's slip velocity u_s from the shear rate u' next to it as
u' = c u_s, with

    c = π φ g0 k (3T)^½ / (6 ν φmax),

k the specularity coefficient, g0 the radial distribution the model registers as `gs0` (held
below φc), ν the particles' viscosity and φmax the `alphaMax` the condition reads.
"""

from __future__ import annotations

import math

import numpy as np

from ...model import CompliantSpheres
from ...model.radial_distribution import radial_distribution
from ..case_files import ALPHA_MAX

WALL_SLIP_ALPHA_MAX = ALPHA_MAX  # the alphaMax the condition reads (kineticTheoryCoeffs): the phase's
BASES = ("noSlip", "JohnsonJackson")  # a [flow] base: no slip (rough, bumpy), or Johnson & Jackson's slip


def check_base(base: str, specularity: float) -> None:
    """A [flow] table's base and specularity: a ValueError naming the key and its admissible range."""
    if base not in BASES:
        raise ValueError(f"flow.base = {base!r} is out of range; admissible: {', '.join(BASES)}")
    if not 0.0 < specularity <= 1.0:
        raise ValueError(
            f"flow.specularity = {specularity!r} is out of range; admissible: 0 < specularity <= 1"
        )


def slip_constant(model: CompliantSpheres, phi: float, shear_rate: float, specularity: float) -> float:
    """c of the condition at the state (φ, u') next to the wall: u' = c u_s (g0 of the model's own
    radial closure and constants, as the gs0 the library registers)."""
    state = model.evaluate(phi, shear_rate, 0.0)
    closures = model.closures
    g0 = float(radial_distribution(np.array([phi]), model.phic, closures.radial, model.radial_constants)[0])
    return (
        math.pi
        * phi
        * g0
        * specularity
        * math.sqrt(3 * float(state.T))
        / (6 * float(state.nu) * WALL_SLIP_ALPHA_MAX)
    )


def slip_velocity(model: CompliantSpheres, phi: float, shear_rate: float, specularity: float) -> float:
    """u_s = u'/c: the slip of a wall under the shear rate u' of a layer at φ."""
    if shear_rate <= 0:
        return 0.0
    return shear_rate / slip_constant(model, phi, shear_rate, specularity)


def johnson_jackson_entry(specularity: float) -> dict:
    """The U.particles boundary entry of Debian's condition on a wall at rest."""
    return {
        "type": "JohnsonJacksonParticleSlip",
        "specularityCoefficient": specularity,
        "value": "uniform (0 0 0)",
    }
