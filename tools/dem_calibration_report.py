"""Markdown tables of issue 17's calibration for docs/dem.md, from docs/dem-calibration/.

    .venv/bin/python tools/dem_calibration_report.py > /tmp/tables.md

Reads points.csv (the DEM averages) and fit.json (`compliant-spheres calibrate --json`) and prints
the DEM points with the default and calibrated model/DEM ratios (a state rerun with more spheres
twice, the smaller run marked superseded), and the held-out validation.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from compliant_spheres.dem import calibration as cal

FOLDER = Path(__file__).resolve().parents[1] / "docs" / "dem-calibration"


def main() -> None:
    """Print the tables."""
    every = cal.read_points_csv(FOLDER / "points.csv")
    points = cal.largest_runs(every)  # the fit's points: a state rerun with more spheres once
    fit = json.loads((FOLDER / "fit.json").read_text())
    pairs = [tuple(pair) for pair in fit["hold_out"]]
    default = cal.ratio_table(every, "default")
    calibrated = cal.ratio_table(every, "calibrated")
    print(
        "| e | μ | κ* | φ | p* DEM | s* DEM | s/p DEM | T* DEM | Z | default p* | s* | s/p |"
        " calibrated p* | s* | s/p | set |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    kept = set(points)
    for point, d, c in zip(every, default, calibrated, strict=True):
        role = "held out" if cal.is_held_out(point, pairs, fit["hold_out_phi"]) else "fitted"
        role = role if point in kept else f"superseded (N = {point.particles}, rerun with more spheres)"
        print(
            f"| {point.e:g} | {point.mu:g} | {point.kappa_star:.0e} | {point.phi:.2f} "
            f"| {point.p_star:.4g} ± {point.p_star_error:.2g} "
            f"| {point.s_star:.4g} ± {point.s_star_error:.2g} "
            f"| {point.ratio:.4f} ± {point.ratio_error:.4f} | {point.T_star:.4g} | {point.coordination:.2f} "
            f"| {d[0]:.3f} | {d[1]:.3f} | {d[2]:.3f} | {c[0]:.3f} | {c[1]:.3f} | {c[2]:.3f} | {role} |"
        )
    held = [p for p in points if cal.is_held_out(p, pairs, fit["hold_out_phi"])]
    ratios = cal.ratio_table(held, "calibrated")
    ok = cal.meets_targets(ratios)
    within = cal.meets_targets_within_error(ratios, held)
    print("\n| e | μ | κ* | φ | p* cal/DEM | s* cal/DEM | s/p cal/DEM | target |")
    print("|---|---|---|---|---|---|---|---|")
    for point, ratio, good, near in zip(held, ratios, ok, within, strict=True):
        verdict = "met" if good else "**missed**" + (" (met within the DEM's standard error)" if near else "")
        print(
            f"| {point.e:g} | {point.mu:g} | {point.kappa_star:.0e} | {point.phi:.2f} "
            f"| {ratio[0]:.3f} | {ratio[1]:.3f} | {ratio[2]:.3f} | {verdict} |"
        )
    inside = [cal.in_target_range(p) for p in held]
    print(
        f"\nheld out: {int(np.sum(ok & inside))}/{int(np.sum(inside))} in range meet every target;"
        f" p* ratio {ratios[:, 0].min():.3f}-{ratios[:, 0].max():.3f},"
        f" s* {ratios[:, 1].min():.3f}-{ratios[:, 1].max():.3f},"
        f" s/p {ratios[:, 2].min():.3f}-{ratios[:, 2].max():.3f}"
    )


if __name__ == "__main__":
    main()
