"""`compliant-spheres calibrate`: fit a preset's free constants to DEM points, validate on held-out ones."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from .arguments import floats


def register(commands: argparse._SubParsersAction) -> None:
    """`calibrate`: the fit of the preset's constants to DEM points."""
    parser = commands.add_parser(
        "calibrate",
        help="fit the free constants of a closure preset to DEM points and validate on held-out points",
        description="Reads DEM points (folders of `compliant-spheres dem` results.json, searched recursively,"
        " or points CSV files), leaves out the held-out (e, mu) pairs and phi values, fits the preset's free "
        "constants to the rest (residuals r: ln(model/DEM) of p*, s* and 4 ln of s/p; minimising "
        "sum r^2 (1 + (r/ln 1.5)^2), least squares that weigh misses of the targets more) and prints the "
        "constants, the residuals of the fitted points and the model/DEM ratios of the held-out points "
        "with the targets (p*, s* within 1.5x, s/p within 10 %, at 0.50 <= phi <= 0.62, kappa* >= 1e3).",
    )
    parser.add_argument("points", type=Path, nargs="+", help="DEM point folders or points CSV files")
    parser.add_argument("--preset", default="calibrated", help="the preset whose constants are fitted")
    parser.add_argument("--hold-out", default="", help="held-out (e, mu) pairs, e.g. 0.7:0.3,0.9:0.5")
    parser.add_argument("--hold-out-phi", type=floats, default=[], help="held-out phi values, e.g. 0.56")
    parser.add_argument("--free", default="", help="comma-separated constants to fit (default: the preset's)")
    parser.add_argument(
        "--radial", default="", help="replace the preset's radial distribution (a structure to try)"
    )
    parser.add_argument(
        "--correlation", default="", help="replace the preset's correlation length (likewise)"
    )
    parser.add_argument("--network", default="", help="replace the preset's network stress ratio (likewise)")
    parser.add_argument("--onset", default="", help="replace the preset's network onset (likewise)")
    parser.add_argument(
        "--cross-validate",
        action="store_true",
        help="also leave each fitted (e, mu) pair out in turn, fit the rest and score it",
    )
    parser.add_argument("--write-points", type=Path, help="also store the points as a CSV (small form)")
    parser.add_argument("--json", type=Path, help="write the fit and the tables as JSON")
    parser.add_argument("--figures", type=Path, help="write Figs 5-7 per (e, mu): default, fitted, DEM")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `calibrate`."""
    from ..dem import calibration as cal
    from ..model.presets import PRESETS, check_preset
    from ..model.rheology import Closures

    check_preset(args.preset)
    pairs = cal.parse_pairs(args.hold_out)
    # a structure to try: the preset with a family replaced (else the preset by name)
    overridden = args.radial or args.correlation or args.network or args.onset
    model = (
        Closures.of_preset(
            args.preset,
            radial=args.radial,
            correlation=args.correlation,
            network=args.network,
            onset=args.onset,
        )
        if overridden
        else args.preset
    )

    named = tuple(name.strip() for name in args.free.split(",") if name.strip())
    free = named or PRESETS[args.preset].free or tuple(cal.FREE_CONSTANTS)
    for name in free:
        if name not in cal.FREE_CONSTANTS:
            raise ValueError(
                f"--free {name!r} is out of range; admissible: {' or '.join(cal.FREE_CONSTANTS)}"
            )
    every = cal.read_points(args.points)
    if args.write_points:
        print(f"points: {cal.write_points_csv(every, args.write_points)}")
    points = cal.largest_runs(every)  # a state rerun with more spheres counts once, by that run
    held = [p for p in points if cal.is_held_out(p, pairs, args.hold_out_phi)]
    fitted = [p for p in points if not cal.is_held_out(p, pairs, args.hold_out_phi)]
    print(
        f"calibrate: {len(points)} points ({len(every) - len(points)} superseded by larger runs),"
        f" {len(fitted)} fitted, {len(held)} held out; preset {args.preset}"
    )

    from tqdm import tqdm

    with tqdm(desc="fit", unit="eval", disable=args.no_progress, leave=False) as bar:
        fit = cal.fit_constants(fitted, model, free, progress=lambda: bar.update(1))
    print(f"fit: {fit.evaluations} evaluations, cost {fit.cost:.6g}, rms residual {fit.rms:.4f}")
    for name in free:
        print(f"  {name} = {getattr(fit.constants, name):.6g}")

    tables: dict[str, list] = {"fitted": [], "held": []}  # both in the JSON, empty or not
    for title, group in (("fitted", fitted), ("held out (validation)", held)):
        if not group:
            continue
        ratios = cal.ratio_table(group, model, fit.constants)
        ok = cal.meets_targets(ratios)
        within = cal.meets_targets_within_error(ratios, group)
        print(f"\n{title}: model/DEM")
        print(f"{'e':>4} {'mu':>4} {'kappa*':>7} {'phi':>5} {'p*':>6} {'s*':>6} {'s/p':>6}  target")
        rows = []
        for point, ratio, good, near in zip(group, ratios, ok, within, strict=True):
            scope = "met" if good else "MISSED"
            scope = scope if cal.in_target_range(point) else "(outside range)"
            note = " (met within the DEM's standard error)" if scope == "MISSED" and near else ""
            print(
                f"{point.e:4.2g} {point.mu:4.2g} {point.kappa_star:7.0e} {point.phi:5.3f} "
                f"{ratio[0]:6.3f} {ratio[1]:6.3f} {ratio[2]:6.3f}  {scope}{note}"
            )
            rows.append(
                {
                    "e": point.e,
                    "mu": point.mu,
                    "kappa_star": point.kappa_star,
                    "phi": point.phi,
                    "p_ratio": ratio[0],
                    "s_ratio": ratio[1],
                    "ratio_ratio": ratio[2],
                    "target": scope,
                    "met_within_dem_error": bool(near),
                }
            )
        inside = [r for r in rows if r["target"] != "(outside range)"]
        within_error = sum(r["target"] == "MISSED" and r["met_within_dem_error"] for r in inside)
        print(
            f"targets met at {sum(r['target'] == 'met' for r in inside)}/{len(inside)} points in range"
            + (f"; {within_error} more within the DEM's standard error" if within_error else "")
        )
        tables[title.split()[0]] = rows
    if args.cross_validate:
        print_cross_validation(fitted, model, free, args.no_progress)
    if args.figures:
        from ..dem.figures import calibration_figures

        for e, mu in sorted({(p.e, p.mu) for p in points}):
            held_pair = any(abs(e - a) < 1e-9 and abs(mu - b) < 1e-9 for a, b in pairs)
            for path in calibration_figures(points, e, mu, args.figures, held_pair, model, fit.constants):
                print(path)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        record = {
            "preset": args.preset,
            "hold_out": pairs,
            "hold_out_phi": args.hold_out_phi,
            "constants": {name: getattr(fit.constants, name) for name in free},
            "cost": fit.cost,
            "rms": fit.rms,
            "evaluations": fit.evaluations,
            **tables,
        }
        args.json.write_text(json.dumps(record, indent=2) + "\n")
        print(args.json)
    return 0


def print_cross_validation(points, model, free, no_progress: bool) -> None:
    """Leave-one-pair-out scores of the fitted points: per pair, and in all."""
    import numpy as np
    from tqdm import tqdm

    from ..dem import calibration as cal

    with tqdm(desc="cross-validate", unit="eval", disable=no_progress, leave=False) as bar:
        scores = cal.cross_validate(points, model, free, progress=lambda: bar.update(1))
    print("\ncross-validation (each pair left out of the fit in turn): targets met")
    for score in scores:
        print(f"  e {score.e:g}, mu {score.mu:g}: {score.met}/{score.in_range}")
    everything = np.concatenate([score.residuals for score in scores])
    met, total = sum(s.met for s in scores), sum(s.in_range for s in scores)
    print(f"cross-validation: {met}/{total} points, rms residual {np.sqrt(np.mean(everything**2)):.4f}")
