"""tutorials/inclinedChute: the CFD profiles of φ, u, T and p against the 1-D solution of the rheology.

    python -m compliant_spheres.harness.inclined_chute_tutorial compare CASE [CASE ...] [--plot P]

reads the latest time of each case (generated from an inclinedChute scene and run), computes the
1-D solution of the case's own scene (chute_profile.py) and reports, over the layer's interior
(cells whose centre lies below `interior` × depth: the free surface's cells are a different,
diffuse interface in the CFD), the largest deviations

- φ: max |α − φ*| / φ*;
- u: max |u − u_ref| / u_ref(h) (relative to the reference's surface velocity);
- T: max |T − T_ref| / T_ref(0) (relative to the reference's base temperature);
- p: max |p − p_ref| / p_ref(0) (relative to the reference's base pressure, the layer's weight);

and the change of u over the last written interval relative to the surface velocity (how steady
the run is). `--plot` draws the four profiles of every case with the reference.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .chute_profile import ChuteProfile
from .inclined_chute import cell_centres_y, reference_profile
from .read import CaseFields, read_fields
from .scene_file import load_case_scene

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


def _previous_time(case: Path, time: str) -> str | None:
    """The written time before `time` (None if there is none after 0)."""
    names = [
        d.name
        for d in case.iterdir()
        if d.is_dir() and _is_number(d.name) and 0 < float(d.name) < float(time)
    ]
    return max(names, key=float) if names else None


def _is_number(text: str) -> bool:
    """Whether a folder name is a time."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def compare_case(case: Path, interior: float = 0.8) -> ChuteComparison:
    """The deviations of a run chute case from the 1-D solution of its scene."""
    case = Path(case)
    scene = load_case_scene(case)
    reference = reference_profile(scene)
    fields = read_fields(case)
    y = cell_centres_y(scene)
    inside = y < interior * scene.flow.depth
    u = fields.U[0]
    ref = {
        "phi": np.interp(y, reference.y, reference.phi),
        "u": np.interp(y, reference.y, reference.u),
        "T": np.interp(y, reference.y, reference.T),
        "p": np.interp(y, reference.y, reference.p),
    }
    scales = {"phi": reference.phi[0], "u": reference.u[-1], "T": reference.T[0], "p": reference.p[0]}
    cfd = {"phi": fields.alpha, "u": u, "T": fields.T, "p": fields.p}
    deviations = {q: float(np.max(np.abs(cfd[q] - ref[q])[inside]) / scales[q]) for q in QUANTITIES}
    previous = _previous_time(case, fields.time)
    unsteadiness = math.nan
    if previous is not None:
        before = read_fields(case, previous).U[0]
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
    for q in QUANTITIES:
        lines.append(f"  {names[q]:<28} max {c.deviations[q]:.3g}")
    lines.append(f"  {'unsteadiness |du|/u_ref(h)':<28} {c.unsteadiness:.3g} over the last write interval")
    return "\n".join(lines)


def plot(comparisons: list[ChuteComparison], path: Path) -> Path:
    """φ, u, T and p against y for every case, with the 1-D solution."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, 4, figsize=(14, 4.2), sharey=True)
    reference = comparisons[0].reference
    ref_values = {"phi": reference.phi, "u": reference.u, "T": reference.T, "p": reference.p}
    labels = {"phi": "φ", "u": "u [m/s]", "T": "T [m²/s²]", "p": "p [Pa]"}
    for ax, q in zip(axes, QUANTITIES, strict=True):
        ax.plot(ref_values[q], reference.y * 1e3, "k-", lw=1.5, label="1-D solution (Python reference)")
        for k, c in enumerate(comparisons):
            values = {"phi": c.fields.alpha, "u": c.fields.U[0], "T": c.fields.T, "p": c.fields.p}[q]
            label = f"CFD, fullPressureGradient {c.full_pressure_gradient} (t = {c.time:g} s)"
            ax.plot(values, c.y * 1e3, "o", ms=3.5, color=f"C{k}", mfc="none", label=label)
        ax.set(xlabel=labels[q])
        ax.axhline(reference.depth * 1e3, color="0.6", lw=0.8, ls=":")
        ax.grid(alpha=0.3)
    axes[0].set(ylabel="y (normal to the base) [mm]")
    # the layer's ranges (in the air above, the particle phase's T of an empty cell means nothing)
    for ax, q in zip(axes, QUANTITIES, strict=True):
        top = {"phi": 0.7, "u": 1.3 * reference.u[-1], "T": 1.3 * reference.T[0], "p": 1.2 * reference.p[0]}[
            q
        ]
        ax.set_xlim(-0.02 * top, top)
    axes[0].legend(fontsize=7, loc="lower left")
    figure.suptitle(f"inclined chute, θ = {math.degrees(reference.theta):.2f}°: CFD against the 1-D solution")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def main(argv: list[str] | None = None) -> int:
    """compare CASE [CASE ...]: print the deviations, optionally plot."""
    parser = argparse.ArgumentParser(
        prog="python -m compliant_spheres.harness.inclined_chute_tutorial",
        description="Compare run inclinedChute cases with the 1-D solution of their rheology.",
    )
    parser.add_argument("action", choices=("compare",), help="compare run cases with the 1-D solution")
    parser.add_argument("cases", type=Path, nargs="+", help="run inclinedChute case folders")
    parser.add_argument("--plot", type=Path, help="write the profiles' figure (PNG) here")
    args = parser.parse_args(argv)
    comparisons = [compare_case(case) for case in args.cases]
    for c in comparisons:
        print(format_comparison(c))
    if args.plot is not None:
        print(f"plot: {plot(comparisons, args.plot)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
