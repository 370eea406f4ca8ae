"""`compliant-spheres settled-bed`: a finished settling column against the reference's static bed."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(commands: argparse._SubParsersAction) -> None:
    """`settled-bed`: φ(y) of a finished settlingColumn case against the hydrostatic elastic bed."""
    parser = commands.add_parser(
        "settled-bed",
        help="compare a finished settling column with the reference's static elastic bed (exit 1 if off)",
        description="Final phi(y) of a settlingColumn case against the solution of dp/dy = -(rho_p - "
        "rho_air) phi g with the reference's p(phi) at rest; writes a plot.",
    )
    parser.add_argument("case", type=Path, help="case folder (holds scene.toml)")
    parser.add_argument("--plot", type=Path, help="PNG to write (default: CASE/settled_bed.png)")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `settled-bed`."""
    from ..harness.check import check_case
    from ..scenes.kinds.settling_column.check import BedComparison, plot_bed

    comparison = check_case(args.case, latest=True)
    if not isinstance(comparison, BedComparison):
        raise ValueError(f"{args.case}: not a settlingColumn case; admissible: a case of kind settlingColumn")
    print(comparison.table())
    print(f"plot: {plot_bed(comparison, args.plot or args.case / 'settled_bed.png')}")
    return 0 if comparison.passed else 1
