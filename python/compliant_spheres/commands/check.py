"""`compliant-spheres check`: a finished case against the reference."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(commands: argparse._SubParsersAction) -> None:
    """`check`: a finished case against the reference."""
    parser = commands.add_parser(
        "check",
        help="compare a finished case with the reference (exit 1 above tolerance)",
        description="The case's scene kind checks it against its reference: homogeneousShear cell by cell "
        "(T, p, s, s/p, U), settlingColumn against the static elastic bed, shearedBed its plug, "
        "inclinedChute against the 1-D solution.",
    )
    parser.add_argument("case", type=Path, help="case folder (holds scene.toml)")
    parser.add_argument(
        "--tolerance",
        type=float,
        help="max error allowed (default: the kind's: 1e-4 relative for homogeneousShear)",
    )
    parser.add_argument(
        "--latest",
        action="store_true",
        help="check the latest time even if the run stopped before its end time (default: refuse, exit 2)",
    )
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `check`."""
    from ..harness.check import check_case

    report = check_case(args.case, args.tolerance, args.latest)
    print(report.table())
    return 0 if report.passed else 1
