"""Named sets of closures and constants: `default` (MODEL.md) and `calibrated` (fitted to DEM).

PRESETS is the table, the only place a preset's name is spelt in Python (the C++ twin is
src/compliantSpheres/closures/Presets.H); the first entry is the default. `calibrated`'s constants
are the output of `compliant-spheres calibrate` on docs/dem-calibration/points.csv (docs/dem.md
"Calibration"); change them there and here together.
"""

from __future__ import annotations

from typing import NamedTuple

from .closure_constants import LITERATURE, ClosureConstants
from .errors import check_name


class Preset(NamedTuple):
    """One closure of each family, the constants, and what the set is."""

    radial: str
    restitution: str
    correlation: str
    critical: str
    network: str
    onset: str
    constants: ClosureConstants
    source: str
    free: tuple[str, ...] = ()  # the constants `compliant-spheres calibrate` fits for this preset


CALIBRATED_CONSTANTS = ClosureConstants(  # `compliant-spheres calibrate` (docs/dem-calibration/fit.json)
    radial_dense=0.8715529698940092,
    correlation_coefficient=1.448964850011693,
    correlation_exponent=1.721513851392541,
    correlation_onset=0.37084623120384574,
    phic_rough=0.5663628383561626,
    phic_friction=0.3220997765638687,
    network_ratio_smooth=0.24306967955249928,
    network_ratio_rough=0.43101516670574186,
    contact_duration_divisor=4.175647444882774,
)

CALIBRATED_FREE = (
    "radial_dense",
    "correlation_coefficient",
    "correlation_exponent",
    "correlation_onset",
    "phic_rough",
    "phic_friction",
    "network_ratio_smooth",
    "network_ratio_rough",
    "contact_duration_divisor",
)

PRESETS: dict[str, Preset] = {
    "default": Preset(
        "seed",
        "JenkinsZhang2002",
        "BerziVescovi2015",
        "ChialvoSunSundaresan2012",
        "kinetic",
        "sharp",
        LITERATURE,
        "MODEL.md",
    ),
    "calibrated": Preset(
        "ChialvoSundaresan2013Dense",
        "JenkinsZhang2002",
        "jammingSaturated",
        "exponential",
        "exponential",
        "sharp",
        CALIBRATED_CONSTANTS,
        "fitted to monodisperse LAMMPS DEM (docs/dem.md 'Calibration', issue 17)",
        CALIBRATED_FREE,
    ),
}
PRESET_NAMES: tuple[str, ...] = tuple(PRESETS)
DEFAULT_PRESET = PRESET_NAMES[0]


def check_preset(name: str) -> str:
    """Return name if it is a known preset."""
    return check_name("preset", name, PRESETS)
