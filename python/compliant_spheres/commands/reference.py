"""`compliant-spheres reference`: write docs/reference.md from the code's own tables."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(commands: argparse._SubParsersAction) -> None:
    """`reference`: the reference page of keywords, closures and scene keys."""
    parser = commands.add_parser(
        "reference",
        help="write docs/reference.md (every OpenFOAM keyword, closure and scene key) from the code",
        description=(
            "Write the reference page from the code's own tables: every keyword of "
            "compliantSpheresCoeffs, muICoeffs, the fvOption uniformAccelerationSource and the patch "
            "field bumpyBaseTemperature (openfoam/keywords.py, checked against the C++ readers by the "
            "tests), every closure table and preset, and every scene section and key per scene kind "
            "(the scene dataclasses' fields, defaults and comments). With --check, write nothing and "
            "exit 1 if the page differs from what would be written."
        ),
    )
    parser.add_argument(
        "--output",
        type=Path,
        default=Path("docs/reference.md"),
        help="the page to write (default: docs/reference.md, from the repository's top folder)",
    )
    parser.add_argument(
        "--check",
        action="store_true",
        help="only compare OUTPUT with the page the code gives (exit 1 if off)",
    )
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `reference`."""
    from ..reference_page import COMMAND, render

    page = render()
    if args.check:
        current = args.output.read_text() if args.output.is_file() else None
        if current != page:
            state = "is missing" if current is None else "differs from the code"
            print(f"{args.output} {state}: run `{COMMAND} --output {args.output}`", file=sys.stderr)
            return 1
        print(f"{args.output} is current")
        return 0
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(page)
    print(f"wrote {args.output}")
    return 0
