"""shearedBed's check: the jammed plug under the sheared layer does not move.

Plug cells are those where ν reached ν_max (the yield stress is not exceeded: u' → 0); their
speed must stay below `tolerance` of the top wall's. A bed sheared hard enough to have no plug
passes (nothing to hold still); the summary says how many plug cells there were.

The table also gives what the floor carries against the bed's buoyant weight (the bed's top is
free, so it should carry exactly that): not part of the check, since the cell form of the solver's
momentum misses it at a jammed top (docs/hard-cases.md section 8).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..couette import cell_centres_y
from ..static_bed import floor_viscous_normal_stress, fluid_density

if TYPE_CHECKING:
    from ....openfoam.read import CaseFields
    from ...schema import Scene

TOLERANCE = 1e-4  # plug speed / wall speed (docs/hard-cases.md, case 3)


@dataclass(frozen=True)
class PlugReport:
    """The plug's cells and speed, and the top cell's speed, relative to the wall's."""

    case: Path
    time: str
    plug_cells: int
    plug_speed: float  # max |u| over the plug / wall speed (0 without a plug)
    top_speed: float  # u of the bed's top cell / wall speed
    tolerance: float
    floor_load: float  # the floor's normal stress / the bed's buoyant weight (floor_load)

    @property
    def passed(self) -> bool:
        """There is a plug and it stays (relatively) at rest (no plug cell: nothing held still, a FAIL;
        so with conduction, whose agitation lets the plug creep: docs/hard-cases.md)."""
        return self.plug_cells > 0 and self.plug_speed <= self.tolerance

    def summary(self) -> str:
        """Plug cells, plug speed and top speed in one line."""
        return (
            f"{'pass' if self.passed else 'FAIL'}; plug: {self.plug_cells} bottom cells at ν_max, speed "
            f"≤ {self.plug_speed:.1e} of the wall's; bed's top cell at {self.top_speed:.2f} of it"
        )

    def table(self) -> str:
        """The figures, for the terminal."""
        return (
            f"{self.case} at t = {self.time}: jammed plug under a sheared layer\n"
            f"  plug cells (nu = nu_max)       {self.plug_cells}\n"
            f"  max plug speed / wall speed    {self.plug_speed:.3e}   (tolerance {self.tolerance:g})\n"
            f"  bed top cell / wall speed      {self.top_speed:.3f}\n"
            f"  floor load / buoyant weight    {self.floor_load:.4f}   (not checked)\n"
            + ("PASS" if self.passed else "FAIL")
        )


def check_plug(case: Path, scene: Scene, fields: CaseFields, tolerance: float = TOLERANCE) -> PlugReport:
    """The plug cells of a run sheared bed and how fast they move."""
    bed = cell_centres_y(scene) < scene.flow.bed_top
    plug = bed & (fields.nut >= scene.model.nu_max * (1 - 1e-12))
    u, wall = fields.U[0], max(scene.flow.wall_velocity, 1e-300)
    plug_speed = float(np.abs(u[plug]).max() / wall) if plug.any() else 0.0
    top_speed = float(u[bed][-1] / wall)
    return PlugReport(
        Path(case), fields.time, int(plug.sum()), plug_speed, top_speed, tolerance, floor_load(scene, fields)
    )


def floor_load(scene: Scene, fields: CaseFields) -> float:
    """The floor's normal stress over the grains' buoyant weight per area: p in the bottom cell less
    its viscous normal stress (1-D: ∇·u = ∂v/∂y = v/(Δy/2), v = 0 on the floor), the solver's
    traction there; the weight is (ρp − ρf) g Σ φ Δy."""
    cell = scene.flow.gap / scene.mesh.cells_across
    bottom = np.argsort(cell_centres_y(scene))[0]
    dv_dy = fields.U[1][bottom] / (0.5 * cell)
    rho_p = scene.material.rho_p
    viscous = floor_viscous_normal_stress(rho_p, fields.alpha[bottom], fields.nut[bottom], dv_dy)
    weight = (rho_p - fluid_density(scene)) * scene.flow.g * fields.alpha.sum() * cell
    return float((fields.p[bottom] - viscous) / weight)
