"""The reference implementation of MODEL.md: the compliant-sphere rheology of Jenkins & Berzi."""

from .closure_constants import ClosureConstants
from .controls import Limiters, SolveControls
from .correlation_length import CORRELATION_LENGTHS, CORRELATION_MODELS
from .critical_volume_fraction import PHIC_CLOSURES, PHIC_MODELS, critical_volume_fraction
from .effective_restitution import RESTITUTION_CLOSURES, RESTITUTION_MODELS, effective_restitution
from .effects import EFFECT_NAMES, TRANSPORT_EFFECTS, Effects
from .material import Material
from .network_onset import NETWORK_ONSETS, ONSET_MODELS
from .network_stress_ratio import NETWORK_MODELS, NETWORK_STRESS_RATIOS
from .pair_correction import pair_correction
from .presets import PRESET_NAMES, PRESETS
from .radial_distribution import RADIAL_DISTRIBUTIONS, RADIAL_MODELS
from .result import REGIMES, Result, kappa_star
from .rheology import Closures, CompliantSpheres, dimensionless_model

__all__ = [
    "CORRELATION_LENGTHS",
    "CORRELATION_MODELS",
    "EFFECT_NAMES",
    "NETWORK_MODELS",
    "NETWORK_ONSETS",
    "NETWORK_STRESS_RATIOS",
    "ONSET_MODELS",
    "PHIC_CLOSURES",
    "PHIC_MODELS",
    "PRESETS",
    "PRESET_NAMES",
    "RADIAL_DISTRIBUTIONS",
    "RADIAL_MODELS",
    "REGIMES",
    "RESTITUTION_CLOSURES",
    "RESTITUTION_MODELS",
    "TRANSPORT_EFFECTS",
    "ClosureConstants",
    "Closures",
    "CompliantSpheres",
    "Effects",
    "Limiters",
    "Material",
    "Result",
    "SolveControls",
    "critical_volume_fraction",
    "dimensionless_model",
    "effective_restitution",
    "kappa_star",
    "pair_correction",
]
