"""A settled column against the reference's static elastic bed: φ(y), p(y), the bed top; a plot.

The comparison the settledBed tutorial and hard case (2) assert: in the bed's interior (below its
top by `TOP_CELLS` cells) |φ_CFD − φ_ref| ≤ `PHI_TOLERANCE`, the slope dφ/dy over the middle of the
bed within `SLOPE_TOLERANCE` of the reference's (the elastic physics: dφ/dy = −(ρp − ρ_air) g φ /
((π/8) E)) or, for a bed so stiff that φ(y) is nearly flat, a slope error that moves φ across the
bed by less than the φ tolerance, the bed top (where φ falls through φc/2) within `TOP_CELLS`
cells, the particle volume conserved.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..static_bed import HydrostaticBed
from .case import cell_centres_y, hydrostatic_profile

if TYPE_CHECKING:
    from ....openfoam.read import CaseFields
    from ...schema import Scene

PHI_TOLERANCE = 2e-3
SLOPE_TOLERANCE = 0.15
TOP_CELLS = 2


@dataclass
class BedComparison:
    """The CFD bed against the reference's, with the figures the check asserts."""

    scene: Scene
    fields: CaseFields
    y: np.ndarray
    reference: HydrostaticBed
    max_phi_error: float
    phi_tolerance: float
    slope: float
    reference_slope: float
    bed_top: float
    volume_error: float

    @property
    def slope_error(self) -> float:
        """Relative error of the slope dφ/dy over the middle of the bed."""
        return abs(self.slope / self.reference_slope - 1.0)

    @property
    def slope_within(self) -> bool:
        """The slope within SLOPE_TOLERANCE, or its error worth less than the φ tolerance over the bed
        (a stiff bed's φ(y) is nearly flat: there the slope's relative error is noise)."""
        drift = abs(self.slope - self.reference_slope) * self.reference.bed_top
        return self.slope_error <= SLOPE_TOLERANCE or drift <= self.phi_tolerance

    @property
    def cell(self) -> float:
        """The cell height."""
        return self.scene.flow.height / self.scene.mesh.cells_across

    @property
    def passed(self) -> bool:
        """Every criterion of the module docstring."""
        return (
            self.max_phi_error <= self.phi_tolerance
            and self.slope_within
            and abs(self.bed_top - self.reference.bed_top) <= TOP_CELLS * self.cell
            and self.volume_error <= 1e-4
        )

    def summary(self) -> str:
        """φ(y), slope and bed top against the static bed, in one line."""
        return (
            f"{'pass' if self.passed else 'FAIL'}; φ(y) vs static elastic bed: max error "
            f"{self.max_phi_error:.1e}, slope {self.slope_error:.1%}, "
            f"top {self.bed_top * 1e3:.2f} mm vs {self.reference.bed_top * 1e3:.2f} mm"
        )

    def table(self) -> str:
        """What was compared, for the terminal."""
        lines = [
            f"settled bed at t = {self.fields.time}: the CFD against the reference's static elastic bed",
            f"  max |phi - phi_ref| in the bed     {self.max_phi_error:.3e}   "
            f"(tolerance {self.phi_tolerance:g})",
            f"  dphi/dy, middle of the bed        {self.slope:.4g} 1/m vs {self.reference_slope:.4g} 1/m "
            f"({self.slope_error:.1%}; tolerance {SLOPE_TOLERANCE:.0%}, or a φ drift over the bed "
            f"within {self.phi_tolerance:g})",
            f"  bed top                           {self.bed_top * 1e3:.2f} mm "
            f"vs {self.reference.bed_top * 1e3:.2f} mm "
            f"(tolerance {TOP_CELLS} cells = {TOP_CELLS * self.cell * 1e3:.2f} mm)",
            f"  particle volume, relative error   {self.volume_error:.2e}",
            f"  phi at the bottom                 {self.fields.alpha[0]:.5f} vs {self.reference.phi[0]:.5f}",
            "PASS" if self.passed else "FAIL",
        ]
        return "\n".join(lines)


def _bed_top(y: np.ndarray, phi: np.ndarray, level: float) -> float:
    """Where φ(y) first falls through `level`, going up (linear between cell centres)."""
    below = np.nonzero(phi < level)[0]
    if below.size == 0:
        return float(y[-1])
    i = int(below[0])
    if i == 0:
        return float(y[0])
    return float(np.interp(level, [phi[i], phi[i - 1]], [y[i], y[i - 1]]))


def _slope(y: np.ndarray, phi: np.ndarray, top: float) -> float:
    """Least-squares dφ/dy over the middle half of the bed (0.25 … 0.75 of its height)."""
    middle = (y > 0.25 * top) & (y < 0.75 * top)
    return float(np.polyfit(y[middle], phi[middle], 1)[0])


def compare_bed(
    case: Path, scene: Scene, fields: CaseFields, tolerance: float = PHI_TOLERANCE
) -> BedComparison:
    """A settled column's fields against the reference's static bed (tolerance: on φ in the bed)."""
    columns = scene.mesh.cells_along
    y = cell_centres_y(scene)[::columns]
    phi = fields.alpha.reshape(-1, columns).mean(axis=1)
    reference = hydrostatic_profile(scene, y)
    cell = scene.flow.height / scene.mesh.cells_across
    interior = y < reference.bed_top - TOP_CELLS * cell
    phic = scene.reference().phic
    top = _bed_top(y, phi, 0.5 * phic)
    volume = phi.sum() * cell
    expected = scene.flow.phi0 * scene.flow.height
    return BedComparison(
        scene=scene,
        fields=fields,
        y=y,
        reference=reference,
        max_phi_error=float(np.max(np.abs(phi[interior] - reference.phi[interior]))),
        phi_tolerance=tolerance,
        slope=_slope(y, phi, reference.bed_top),
        reference_slope=_slope(y, reference.phi, reference.bed_top),
        bed_top=top,
        volume_error=abs(volume / expected - 1.0),
    )


def plot_bed(comparison: BedComparison, path: Path) -> Path:
    """φ(y) and p(y) of the CFD against the reference's static elastic bed (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    c = comparison
    columns = c.scene.mesh.cells_along
    phi = c.fields.alpha.reshape(-1, columns).mean(axis=1)
    p = c.fields.p.reshape(-1, columns).mean(axis=1)
    fine = np.linspace(0.0, c.scene.flow.height, 1000)
    exact = hydrostatic_profile(c.scene, fine)
    phic = c.scene.reference().phic
    figure, (left, right) = plt.subplots(1, 2, figsize=(9, 5), sharey=True)
    bed = fine <= exact.bed_top
    left.plot(exact.phi[bed], fine[bed] * 1e3, "k-", label="reference: static elastic bed")
    left.plot(phi, c.y * 1e3, "o", ms=4, label=f"twoPhaseEulerFoam, t = {c.fields.time} s")
    left.axvline(phic, color="grey", ls=":", label=rf"$\phi_c$ = {phic:.3f}")
    left.set_xlim(phic - 0.01, max(phi.max(), exact.phi.max()) + 0.005)
    left.set_xlabel(r"$\phi$")
    left.set_ylabel("y (mm)")
    left.legend(loc="upper right", fontsize=8)
    right.plot(exact.p[bed], fine[bed] * 1e3, "k-", label=r"reference: $\int (\rho_p-\rho_{air}) \phi g\,dy$")
    right.plot(p, c.y * 1e3, "o", ms=4, label="twoPhaseEulerFoam: pParticle")
    right.set_xlabel("p (Pa)")
    right.legend(loc="upper right", fontsize=8)
    figure.suptitle(
        f"settledBed: E = {c.scene.reference().youngs_modulus:.3g} Pa, "
        f"column {c.scene.flow.height * 1e3:g} mm"
    )
    figure.tight_layout()
    path = Path(path)
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path
