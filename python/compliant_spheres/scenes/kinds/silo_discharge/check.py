"""A silo's own check: what any correct run of it must show, whatever the rheology's numbers.

- The fill carries its weight before opening: the floor's mean particle pressure within the
  tolerance (default 5 %, issue 32) of the fill's buoyant weight per unit width. Only with
  frictionless side walls (walls = "slip") is that the whole weight; with rough or frictional ones
  the walls take a share, and the ratio is reported, not judged.
- The particles' volume balance: the fill's volume at each written time after opening equals its
  volume at opening less what the orifice let through (the solver's own face fluxes), to
  BALANCE_TOLERANCE.
- A steady window exists (W within ±5 % over at least STEADY_MINIMUM of the flow's own time).
- The jet stays finite: α within [0, alphaMax] and α, U finite in every cell at every written time.
  Its fastest grains (α > JET_ALPHA) are reported against a grain falling freely from the fill's top
  to the outlet, not judged: a pressure above the orifice can push the grains faster than that (in
  compliantSpheres the collisional pressure of the converging flow does; docs/validation.md "The silo").
The discharge rate against Beverloo's law is reported (laws.py), not judged: its constants are the
laboratory's, with their spread.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ....openfoam.read import read_fields, time_folders
from ...case_files import ALPHA_MAX
from .case import silo_mesh
from .laws import beverloo_rate
from .measure import Discharge, FillAtRest, SteadyWindow, fill_at_rest, read_discharge, steady_window

if TYPE_CHECKING:
    from ....openfoam.read import CaseFields
    from ...schema import Scene

WEIGHT_TOLERANCE = 0.05  # the base pressure's relative distance to the weight (issue 32)
BALANCE_TOLERANCE = 1e-3  # relative, on the fill's particle volume (face fluxes against cell α)
# The grains' speed is judged where α > JET_ALPHA: the falling jet (α 0.02–0.5) counts; the spray of
# α ~ 1e-3 over the fill's sinking surface, whose phase velocity carries no momentum to speak of,
# does not (μ(I)'s there reached 2 m/s at α = 0.002, 3 cm below the lid)
JET_ALPHA = 0.01
STEADY_MINIMUM = 2.0  # the steady window's least length, in (D/g)^½ (W settles within a few)


@dataclass
class JetRange:
    """α's least and largest value, the fastest particle speed, and whether all was finite."""

    alpha_min: float
    alpha_max: float
    speed_max: float
    finite: bool


def jet_range(case: Path, scene: Scene) -> JetRange:
    """Over every written time after opening (every cell: the fill, the orifice, the jet)."""
    low, high, fastest, finite = math.inf, -math.inf, 0.0, True
    for time in time_folders(case):
        if float(time) < scene.flow.fill_time - 1e-12:
            continue
        fields = read_fields(case, time)
        grains = fields.alpha > JET_ALPHA  # where the phase has grains enough for its velocity to mean one
        finite &= bool(np.isfinite(fields.alpha).all() and np.isfinite(fields.U).all())
        low, high = min(low, float(np.nanmin(fields.alpha))), max(high, float(np.nanmax(fields.alpha)))
        speed = np.sqrt((fields.U[:, grains] ** 2).sum(axis=0))
        fastest = max(fastest, float(np.nanmax(speed, initial=0.0)))
    return JetRange(low, high, fastest, finite)


@dataclass
class SiloCheck:
    """The silo's figures and the verdicts of the module docstring."""

    scene: Scene
    fill: FillAtRest
    discharge: Discharge
    window: SteadyWindow | None
    jet: JetRange
    tolerance: float

    @property
    def carries_weight(self) -> bool:
        """The base pressure within the tolerance of the weight (frictionless walls only: else True)."""
        if self.scene.flow.walls != "slip":
            return True
        return abs(self.fill.base_ratio - 1.0) <= self.tolerance

    @property
    def balance_error(self) -> float:
        """The largest relative volume-balance error over the written times after opening."""
        errors = self.discharge.balance_errors
        return float(np.abs(errors).max()) if errors.size else math.inf

    @property
    def steady(self) -> bool:
        """A steady window of at least STEADY_MINIMUM (D/g)^½."""
        flow = self.scene.flow
        least = STEADY_MINIMUM * math.sqrt(flow.orifice / flow.g)
        return self.window is not None and self.window.end - self.window.start >= least

    @property
    def free_fall_speed(self) -> float:
        """(2 g h)^½ from the fill's top to the outlet."""
        mesh = silo_mesh(self.scene)
        drop = self.scene.flow.fill + mesh.collector_rows * mesh.cell
        return math.sqrt(2 * self.scene.flow.g * drop)

    @property
    def jet_finite(self) -> bool:
        """α and U finite, α within [0, alphaMax]."""
        j = self.jet
        return bool(j.finite and j.alpha_min >= 0.0 and j.alpha_max <= ALPHA_MAX)

    @property
    def passed(self) -> bool:
        """Every criterion."""
        return (
            self.carries_weight
            and self.balance_error <= BALANCE_TOLERANCE
            and self.steady
            and self.jet_finite
        )

    def beverloo(self) -> float:
        """Beverloo's 2-D W at this orifice with the reference constants (laws.py) [kg/(m s)]."""
        return beverloo_rate(self.scene)

    def table(self) -> str:
        """The compared figures."""
        f, w = self.fill, self.window
        lines = [
            f"fill before opening: base pressure {f.base_pressure:.4g} Pa (floor {f.base_range[0]:.4g} … "
            f"{f.base_range[1]:.4g}; viscous share {f.viscous_share:.1%}), weight {f.weight:.4g} Pa: "
            f"ratio {f.base_ratio:.4f} "
            f"({'judged' if self.scene.flow.walls == 'slip' else 'not judged: walls carry a share'}, "
            f"tolerance {self.tolerance:g})",
            f"volume balance: largest error {self.balance_error:.2e} (tolerance {BALANCE_TOLERANCE:g})",
        ]
        if w is None:
            lines.append("steady window: none")
        else:
            lines.append(
                f"steady window: {w.start:.3f}–{w.end:.3f} s after opening, W = {w.rate:.4g} kg/(m s) "
                f"(±{w.spread:.1%}); fill {w.fill_height_end / self.scene.flow.orifice:.2f} D high at its end"
            )
            lines.append(
                f"Beverloo (laws.py): W = {self.beverloo():.4g} kg/(m s): measured/Beverloo "
                f"{w.rate / self.beverloo():.3f}"
            )
        j = self.jet
        lines.append(
            f"jet: α in [{j.alpha_min:.3g}, {j.alpha_max:.6g}], fastest grains {j.speed_max:.3g} m/s "
            f"(free fall from the fill's top {self.free_fall_speed:.3g}: reported, not judged), "
            f"finite {j.finite}"
        )
        lines.append("passed" if self.passed else "FAILED")
        return "\n".join(lines)

    def summary(self) -> str:
        """One line."""
        w = self.window
        rate = f"W {w.rate:.4g} kg/(m s)" if w is not None else "no steady W"
        return (
            f"D {self.scene.flow.orifice:g} m: {rate}, base/weight {self.fill.base_ratio:.3f}, "
            f"balance {self.balance_error:.1e}"
        )


def check_silo(case: Path, scene: Scene, fields: CaseFields, tolerance: float) -> SiloCheck:
    """Read the silo's figures from its case and judge them (fields: the kind interface's; unused)."""
    discharge = read_discharge(case, scene)
    return SiloCheck(
        scene,
        fill_at_rest(case, scene),
        discharge,
        steady_window(discharge, scene),
        jet_range(case, scene),
        tolerance,
    )
