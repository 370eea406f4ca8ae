"""The closure family "contact-network onset": how the network's compaction grows with φ near φc.

The contact network's elastic pressure is p_el = (π/8) E c(φ), c the network's compaction, and its
shear stress the network stress ratio (network_stress_ratio.py) times p_el; pPrime gains
(π/8) E dc/dφ. The elastic stresses do no work, so T does not depend on this family (MODEL.md "The
local T solve"). NETWORK_ONSETS is the family's table, the only place a row's name is spelt in
Python (the C++ twin is src/compliantSpheres/closures/NetworkOnset.H); the first entry is the
default:
- `sharp` (MODEL.md eq. 44): c = φ − φc in the jammed regime, 0 below φc;
- `smoothstep`: the network sets in over φc ± w (w = ClosureConstants.network_onset_width):
  dc/dφ is the smoothstep 3t² − 2t³ of t = (φ − φc + w)/(2w), so c = w t³(2 − t) for |φ − φc| < w,
  0 below φc − w and φ − φc above φc + w (c and dc/dφ continuous, c → the sharp c as w → 0). In
  sheared frictional DEM part of the load rides on enduring contacts already below the steady
  shear's φc (Chialvo, Sun & Sundaresan 2012, Phys. Rev. E 85, 021305, their transition between the
  inertial and the quasi-static regimes; docs/dem.md "Calibration" measures it on this project's
  DEM), where the sharp onset has no elastic stress at all. The `calibrated` preset keeps `sharp`:
  the smoothstep's cost per state and its overshoot at large κ* (docs/dem.md "Calibration").
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from .errors import check_name


def _smoothstep(delta: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    """c = w t³(2 − t) + max(Δ − w, 0) and dc/dφ = t²(3 − 2t), t = (Δ + w)/(2w) clipped to [0, 1]."""
    t = np.clip(0.5 + delta * (0.5 / width), 0.0, 1.0)
    t2 = t * t
    compaction = width * t2 * t * (2.0 - t) + np.maximum(delta - width, 0.0)
    return compaction, t2 * (3.0 - 2.0 * t)


class OnsetClosure(NamedTuple):
    """One onset: (c, dc/dφ) of Δ = φ − φc and w (None: the sharp onset), whether c > 0 below φc."""

    compaction: Callable[[np.ndarray, float], tuple[np.ndarray, np.ndarray]] | None
    reaches_below_phic: bool
    source: str


NETWORK_ONSETS: dict[str, OnsetClosure] = {
    "sharp": OnsetClosure(None, False, "MODEL.md (paper eq. 44): p_el = (pi/8) E (phi - phic) above phic"),
    "smoothstep": OnsetClosure(
        _smoothstep,
        True,
        "the network sets in over phic +- w, dp_el/dphi = (pi/8) E smoothstep (tried on DEM, issue 17)",
    ),
}
ONSET_MODELS: tuple[str, ...] = tuple(NETWORK_ONSETS)
DEFAULT_ONSET = ONSET_MODELS[0]


def check_onset_model(model: str) -> str:
    """Return model if it is a known closure name."""
    return check_name("onset", model, NETWORK_ONSETS)


def network_compaction(
    delta: np.ndarray, jammed: np.ndarray, model: str, width: float
) -> tuple[np.ndarray, np.ndarray]:
    """The network's compaction c and dc/dφ at Δ = φ − φc (the sharp onset: Δ and 1 where jammed)."""
    compaction = NETWORK_ONSETS[check_onset_model(model)].compaction
    if compaction is None:
        return np.where(jammed, delta, 0.0), np.where(jammed, 1.0, 0.0)
    return compaction(delta, width)


def network_onset_phi(phic: float, model: str, width: float) -> float:
    """The φ below which the network carries nothing: φc (sharp) or φc − w."""
    return phic - width if NETWORK_ONSETS[check_onset_model(model)].reaches_below_phic else phic
