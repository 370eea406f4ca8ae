"""shearedBed's check: the jammed plug under the sheared layer does not move.

Plug cells are those where ν reached ν_max (the yield stress is not exceeded: u' → 0); their
speed must stay below `tolerance` of the top wall's. A bed sheared hard enough to have no plug
passes (nothing to hold still); the summary says how many plug cells there were.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..couette import cell_centres_y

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
            f"  bed top cell / wall speed      {self.top_speed:.3f}\n" + ("PASS" if self.passed else "FAIL")
        )


def check_plug(case: Path, scene: Scene, fields: CaseFields, tolerance: float = TOLERANCE) -> PlugReport:
    """The plug cells of a run sheared bed and how fast they move."""
    bed = cell_centres_y(scene) < scene.flow.bed_top
    plug = bed & (fields.nut >= scene.model.nu_max * (1 - 1e-12))
    u, wall = fields.U[0], max(scene.flow.wall_velocity, 1e-300)
    plug_speed = float(np.abs(u[plug]).max() / wall) if plug.any() else 0.0
    top_speed = float(u[bed][-1] / wall)
    return PlugReport(Path(case), fields.time, int(plug.sum()), plug_speed, top_speed, tolerance)
