"""inclinedChute's check: the CFD profiles of φ, u, T and p against the 1-D solution of the rheology.

`compliant-spheres check CASE` reads the latest time of a run inclinedChute case, computes the
1-D solution of the case's own scene (reference.py) and reports, over the layer's interior
(cells whose centre lies below `interior` × depth: the free surface's cells are a different,
diffuse interface in the CFD), the largest deviations

- φ: max |α − φ*| / φ*;
- u: max |u − u_ref| / u_ref(h) (relative to the reference's surface velocity);
- T: max |T − T_ref| / T_ref(0) (relative to the reference's base temperature);
- p: max |p − p_ref| / p_ref(0) (relative to the reference's base pressure, the layer's weight);

and the change of u over the last written interval relative to the surface velocity (how steady
the run is). It passes when every deviation is within the tolerance (default 2 %). Below the
rheology's stopping angle the 1-D solution is a layer at rest (u = T = 0): u and T are then
measured against the layer's own scales, (g h)^½ and g h.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ....openfoam.read import CaseFields, read_fields, time_folders
from .case import cell_centres_y, reference_profile
from .reference import ChuteProfile

if TYPE_CHECKING:
    from ...schema import Scene

TOLERANCE = 0.02  # relative deviation from the 1-D solution (issue 15's acceptance)
QUANTITIES = ("phi", "u", "T", "p")


@dataclass(frozen=True)
class ChuteComparison:
    """One case's profiles against the reference and the deviations (see the module docstring)."""

    case: Path
    time: float
    y: np.ndarray
    fields: CaseFields
    reference: ChuteProfile
    deviations: dict[str, float]
    unsteadiness: float  # max |u(t) − u(t − Δt_write)| / u_ref(h) in the interior
    full_pressure_gradient: str
    tolerance: float = TOLERANCE

    @property
    def quantities(self) -> tuple[str, ...]:
        """The compared quantities (the reference's: μ(I) has no T)."""
        return self.reference.quantities

    @property
    def passed(self) -> bool:
        """Every deviation within tolerance."""
        return all(value <= self.tolerance for value in self.deviations.values())

    def summary(self) -> str:
        """The deviations in one line."""
        worst = ", ".join(f"{q} {self.deviations[q]:.2g}" for q in self.quantities)
        verdict = "pass" if self.passed else "FAIL"
        return f"{verdict}; vs the 1-D solution: {worst} (tolerance {self.tolerance:g})"

    def table(self) -> str:
        """The deviations and the verdict, for the terminal."""
        return format_comparison(self) + "\n" + ("PASS" if self.passed else "FAIL")


def column_mean(values: np.ndarray, scene: Scene) -> np.ndarray:
    """A field's profile across the layer: the mean over the cells along the slope (blockMesh's order:
    x fastest), which are alike in a periodic chute (one column with cells_along = 1)."""
    return np.asarray(values).reshape(scene.mesh.cells_across, scene.mesh.cells_along).mean(axis=1)


def _previous_time(case: Path, time: str) -> str | None:
    """The written time before `time` (None if there is none after 0)."""
    earlier = [name for name in time_folders(case) if 0 < float(name) < float(time)]
    return earlier[-1] if earlier else None


def compare_case(
    case: Path, scene: Scene, fields: CaseFields, tolerance: float = TOLERANCE, interior: float = 0.8
) -> ChuteComparison:
    """The deviations of a run chute case's fields from the 1-D solution of its scene."""
    case = Path(case)
    reference = reference_profile(scene)
    y = cell_centres_y(scene)
    inside = y < interior * scene.flow.depth
    u = column_mean(fields.U[0], scene)
    ref = {
        "phi": np.interp(y, reference.y, reference.phi),
        "u": np.interp(y, reference.y, reference.u),
        "T": np.interp(y, reference.y, reference.T),
        "p": np.interp(y, reference.y, reference.p),
    }
    scales = {"phi": reference.phi[0], "u": reference.u[-1], "T": reference.T[0], "p": reference.p[0]}
    if scales["u"] == 0.0:  # below the stopping angle the 1-D solution is a layer at rest: the
        gravity = scene.flow.g * scene.flow.depth  # layer's own scales, (g h)^½ and g h, measure u and T
        scales["u"], scales["T"] = math.sqrt(gravity), gravity
    cfd = {q: column_mean(v, scene) for q, v in (("phi", fields.alpha), ("T", fields.T), ("p", fields.p))}
    cfd["u"] = u
    deviations = {q: float(np.max(np.abs(cfd[q] - ref[q])[inside]) / scales[q]) for q in reference.quantities}
    previous = _previous_time(case, fields.time)
    unsteadiness = math.nan
    if previous is not None:
        before = column_mean(read_fields(case, previous).U[0], scene)
        unsteadiness = float(np.max(np.abs(u - before)[inside]) / scales["u"])
    return ChuteComparison(
        case=case,
        time=float(fields.time),
        y=y,
        fields=fields,
        reference=reference,
        deviations=deviations,
        unsteadiness=unsteadiness,
        full_pressure_gradient=scene.model.full_pressure_gradient,
        tolerance=tolerance,
    )


def format_comparison(c: ChuteComparison) -> str:
    """One line per quantity."""
    lines = [f"{c.case} (t = {c.time:g} s, fullPressureGradient {c.full_pressure_gradient}):"]
    names = {
        "phi": "phi  |a - phi*|/phi*",
        "u": "u    |u - u_ref|/u_ref(h)",
        "T": "T    |T - T_ref|/T_ref(0)",
    }
    names["p"] = "p    |p - p_ref|/p_ref(0)"
    for q in c.quantities:
        lines.append(f"  {names[q]:<28} max {c.deviations[q]:.3g}")
    lines.append(f"  {'unsteadiness |du|/u_ref(h)':<28} {c.unsteadiness:.3g} over the last write interval")
    return "\n".join(lines)
