"""homogeneousShear's check: every cell against the reference, quantity by quantity (exact)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .case import cell_centres_y

if TYPE_CHECKING:
    from ....openfoam.read import CaseFields
    from ...schema import Scene

TOLERANCE = 1e-4  # default: the CFD holds the reference to the T solve's and the solvers' round-off
CHECKED = ("T", "p", "s", "ratio", "U")


@dataclass
class QuantityError:
    """Reference value and the max / mean relative error over the cells."""

    quantity: str
    reference: float
    max_error: float
    mean_error: float


@dataclass
class CheckReport:
    """Per-quantity errors of one case and whether all are within tolerance."""

    case: Path
    time: str
    errors: list[QuantityError]
    tolerance: float
    regime: str

    @property
    def passed(self) -> bool:
        """Every max error within tolerance."""
        return all(error.max_error <= self.tolerance for error in self.errors)

    def table(self) -> str:
        """A fixed-width table for the terminal."""
        lines = [
            f"{self.case} at t = {self.time} ({self.regime}); tolerance {self.tolerance:g}",
            f"{'quantity':10s} {'reference':>14s} {'max rel err':>12s} {'mean rel err':>12s}",
        ]
        for e in self.errors:
            lines.append(f"{e.quantity:10s} {e.reference:14.6e} {e.max_error:12.3e} {e.mean_error:12.3e}")
        lines.append("PASS" if self.passed else "FAIL")
        return "\n".join(lines)

    def summary(self) -> str:
        """The worst quantity's max relative error."""
        worst = max(self.errors, key=lambda e: e.max_error)
        return f"{'pass' if self.passed else 'FAIL'}; max rel. error {worst.max_error:.1e} ({worst.quantity})"

    def as_dict(self) -> dict[str, float | str]:
        """Flat record for CSV tables (max errors only)."""
        record: dict[str, float | str] = {"case": str(self.case), "time": self.time, "regime": self.regime}
        for e in self.errors:
            record[f"{e.quantity}_reference"] = e.reference
            record[f"{e.quantity}_max_error"] = e.max_error
        return record


def _relative(values: np.ndarray, reference: float) -> np.ndarray:
    """|values/reference − 1| (absolute error where the reference is 0)."""
    if reference == 0.0:
        return np.abs(values)
    return np.abs(values / reference - 1.0)


def cfd_quantities(scene: Scene, fields: CaseFields) -> dict[str, np.ndarray]:
    """T, p, s, s/p and the velocity per cell; s = ρp α ν u' (the model's viscous stress)."""
    shear_rate = scene.flow.shear_rate
    shear_stress = scene.material.rho_p * fields.alpha * fields.nut * shear_rate
    return {
        "T": fields.T,
        "p": fields.p,
        "s": shear_stress,
        "ratio": shear_stress / fields.p,
        "U": fields.U[0],
    }


def check_homogeneous_shear(
    case: Path, scene: Scene, fields: CaseFields, tolerance: float = TOLERANCE
) -> CheckReport:
    """Every cell against the reference at (φ, u' = U/H, ∇·u = 0); the velocity against U y/H."""
    reference = scene.reference().evaluate(scene.flow.phi, scene.flow.shear_rate, 0.0)
    # The CFD model's shear stress is ρp φ ν u' with ν capped at nuMax (MODEL.md): like with like.
    shear_stress = float(reference.nu) * scene.material.rho_p * scene.flow.phi * scene.flow.shear_rate
    expected = {
        "T": float(reference.T),
        "p": float(reference.p),
        "s": shear_stress,
        "ratio": shear_stress / float(reference.p),
    }
    quantities = cfd_quantities(scene, fields)
    errors = []
    for name in ("T", "p", "s", "ratio"):
        relative = _relative(quantities[name], expected[name])
        errors.append(QuantityError(name, expected[name], float(relative.max()), float(relative.mean())))
    linear = scene.flow.wall_velocity * cell_centres_y(scene) / scene.flow.gap
    deviation = np.abs(quantities["U"] - linear) / max(scene.flow.wall_velocity, 1e-300)
    errors.append(
        QuantityError("U", scene.flow.wall_velocity, float(deviation.max()), float(deviation.mean()))
    )
    regime = str(reference.regime) + (", nu capped" if bool(reference.nu_capped) else "")
    return CheckReport(case, fields.time, errors, tolerance, regime)
