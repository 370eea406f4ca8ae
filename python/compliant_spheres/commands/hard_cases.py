"""`compliant-spheres hard-cases`: rerun issue 5's hard cases and rewrite docs/hard-cases.md."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(commands: argparse._SubParsersAction) -> None:
    """`hard-cases`: the stress matrix, the CFD hard cases and the bad-input counts, as a page."""
    parser = commands.add_parser(
        "hard-cases",
        help="rerun the stress matrix and the CFD hard cases; write docs/hard-cases.md",
        description="Run the pointwise stress matrix (Python, and C++ = Python on a stride of it), the "
        "CFD hard cases of tests/hard_cases/, count the bad-input tests, and write the page.",
    )
    parser.add_argument(
        "--out", type=Path, help="page to write (default: docs/hard-cases.md of the checkout)"
    )
    parser.add_argument("--cases", type=Path, help="where to run the cases (default: results/hard_cases)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `hard-cases`."""
    from ..harness import hard_cases_report as report

    page, passed = report.write_report(args.out, args.cases, progress=not args.no_progress)
    print(f"hard cases: {'all passed' if passed else 'FAILURES'}; page {page}")
    return 0 if passed else 1
