#!/usr/bin/env python3
"""tutorials/inclinedChute: both cases' profiles of φ, u, T and p against the 1-D solution, and a plot.

    ../../.venv/bin/python compare.py compare case caseDefaultGradient --plot inclinedChute.png

The comparison is the inclinedChute kind's own check (`compliant-spheres check CASE` on any chute
case; compliant_spheres/scenes/kinds/inclined_chute/check.py); this script prints it for the
tutorial's cases and draws their profiles with the reference's.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from compliant_spheres.harness.check import check_case
from compliant_spheres.scenes.kinds.inclined_chute.check import QUANTITIES, ChuteComparison, format_comparison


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
        prog="compare.py",
        description="Compare run inclinedChute cases with the 1-D solution of their rheology.",
    )
    parser.add_argument("action", choices=("compare",), help="compare run cases with the 1-D solution")
    parser.add_argument("cases", type=Path, nargs="+", help="run inclinedChute case folders")
    parser.add_argument("--plot", type=Path, help="write the profiles' figure (PNG) here")
    args = parser.parse_args(argv)
    comparisons = [check_case(case, latest=True) for case in args.cases]
    for c in comparisons:
        print(format_comparison(c))
    if args.plot is not None:
        print(f"plot: {plot(comparisons, args.plot)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
