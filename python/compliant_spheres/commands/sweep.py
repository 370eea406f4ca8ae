"""`compliant-spheres sweep`: the grid of homogeneous-shear scenes."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .arguments import floats


def register(commands: argparse._SubParsersAction) -> None:
    """`sweep`: the grid of homogeneous-shear scenes."""
    parser = commands.add_parser(
        "sweep",
        help="run a grid of homogeneous-shear scenes (resumable) and report CFD against the reference",
        description="Runs kappa* x phi points (and rigid points) concurrently; a restart reruns only "
        "unfinished points. Writes sweep.csv, report.md and Figs 5-7 with the CFD points.",
    )
    parser.add_argument("--out", type=Path, default=Path("results/sweep"), help="output folder")
    parser.add_argument(
        "--kappa", type=floats, default=None, help="comma-separated kappa* (default 1e1..1e11)"
    )
    parser.add_argument(
        "--phi", type=floats, default=None, help="comma-separated phi (default 0.5,0.56,0.6,0.62)"
    )
    parser.add_argument(
        "--rigid-phi", type=floats, default=None, help="phi of rigid points (default 0.5,0.56)"
    )
    parser.add_argument("--workers", type=int, default=None, help="concurrent runs (default: cores)")
    parser.add_argument("--tolerance", type=float, default=1e-4, help="max relative error allowed")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `sweep`."""
    from ..harness import sweep

    scenes = sweep.sweep_scenes(
        args.kappa or sweep.DEFAULT_KAPPAS,
        args.phi or sweep.DEFAULT_PHIS,
        sweep.RIGID_PHIS if args.rigid_phi is None else args.rigid_phi,
    )
    try:
        outcomes = sweep.run_sweep(args.out, scenes, args.workers, args.tolerance, not args.no_progress)
    except KeyboardInterrupt:
        print(
            "sweep interrupted: finished points are kept; run the same command again to resume",
            file=sys.stderr,
        )
        return 130
    sweep.write_sweep_csv(outcomes, args.out / "sweep.csv")
    figures = sweep.sweep_figures(outcomes, args.out)
    report = sweep.write_report(outcomes, args.out, figures)
    passed = sum(o["passed"] for o in outcomes)
    print(f"sweep: {passed}/{len(outcomes)} points within tolerance")
    print(f"sweep: report {report}, table {args.out / 'sweep.csv'}, figures in {args.out}")
    return 0 if passed == len(outcomes) else 1
