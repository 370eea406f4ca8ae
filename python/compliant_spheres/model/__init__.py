"""The reference implementation of MODEL.md: the compliant-sphere rheology of Jenkins & Berzi."""

from .controls import Limiters, SolveControls
from .critical_volume_fraction import critical_volume_fraction
from .effective_restitution import RESTITUTION_CLOSURES, RESTITUTION_MODELS, effective_restitution
from .effects import EFFECT_NAMES, Effects
from .material import Material
from .pair_correction import pair_correction
from .radial_distribution import RADIAL_DISTRIBUTIONS, RADIAL_MODELS
from .result import REGIMES, Result, kappa_star
from .rheology import Closures, CompliantSpheres, dimensionless_model

__all__ = [
    "EFFECT_NAMES",
    "RADIAL_DISTRIBUTIONS",
    "RADIAL_MODELS",
    "REGIMES",
    "RESTITUTION_CLOSURES",
    "RESTITUTION_MODELS",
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
