"""`compliant-spheres dem-compare`: DEM points over the reference curves of Figs 5–7, with costs."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .arguments import floats

OVERRIDES: tuple[tuple[str, type, str], ...] = (
    ("particles", int, "spheres per point"),
    ("transient_strain", float, "strain discarded"),
    ("averaging_strain", float, "strain averaged"),
    ("block_strain", float, "block length of the error bars"),
    ("dt_fraction", float, "dt/t_c (<= 1/50)"),
    ("seed", int, "random seed of the packings"),
    ("ranks", int, "MPI ranks per point"),
)


def register(commands: argparse._SubParsersAction) -> None:
    """`dem-compare`: the DEM against the model."""
    parser = commands.add_parser(
        "dem-compare",
        help="run or read a kappa* x phi set of DEM points and compare them with the model (Figs 5-7)",
        description="Runs (resumes) each DEM point in turn (or, with --no-run, reads the finished ones), "
        "then writes comparison.csv, comparison.md (model/DEM ratios, DEM wall time, model microseconds "
        "per state) and Figs 5-7 with the DEM points.",
    )
    parser.add_argument("--e", type=float, default=0.7, help="normal restitution (default 0.7)")
    parser.add_argument("--mu", type=float, default=0.5, help="sliding friction (default 0.5)")
    parser.add_argument("--kappa", type=floats, default=None, help="comma-separated kappa* (default 1e4,1e5)")
    parser.add_argument(
        "--phi", type=floats, default=None, help="comma-separated phi (default 0.50,0.54,0.56,0.58,0.60,0.62)"
    )
    parser.add_argument("--scene", type=Path, help="base scene: its material, flow and [dem] (optional)")
    parser.add_argument("--out", type=Path, default=Path("results/dem"), help="output folder")
    for name, kind, text in OVERRIDES:
        parser.add_argument(f"--{name.replace('_', '-')}", type=kind, help=f"[dem] {name}: {text}")
    parser.add_argument("--no-run", action="store_true", help="only read finished points")
    parser.add_argument("--rerun", action="store_true", help="start every point over")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `dem-compare`."""
    from ..dem.compare import comparison_rows, write_comparison
    from ..dem.figures import dem_figures
    from ..dem.grid import DEFAULT_KAPPAS, DEFAULT_PHIS, claim_set_folder, grid_points, run_grid
    from ..dem.runner import sigterm_as_interrupt

    for name in ("kappa", "phi"):
        for value in getattr(args, name) or []:
            if not value > 0:
                raise ValueError(f"--{name} {value!r} is out of range; admissible: > 0")
    overrides = {name: getattr(args, name) for name, _, _ in OVERRIDES if getattr(args, name) is not None}
    claim_set_folder(args.out)  # the tables and figures are written there, even with --no-run
    points = grid_points(
        args.out,
        args.e,
        args.mu,
        args.kappa or DEFAULT_KAPPAS,
        args.phi or DEFAULT_PHIS,
        overrides,
        args.scene,
    )
    try:
        with sigterm_as_interrupt():
            finished = run_grid(points, not args.no_run, args.rerun, not args.no_progress)
    except KeyboardInterrupt:
        print("dem-compare interrupted: finished segments are kept; run again to resume", file=sys.stderr)
        return 130
    print(f"dem-compare: {len(finished)}/{len(points)} points finished")
    if not finished:
        return 1
    results = [r for _, r in finished]
    csv, markdown = write_comparison(comparison_rows(results), args.out)
    figures = dem_figures(results, args.e, args.mu, args.out)
    print(markdown.read_text(), end="")
    for path in [csv, markdown, *figures]:
        print(path)
    return 0 if len(finished) == len(points) else 1
