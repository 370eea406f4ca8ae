"""`compliant-spheres generate`: write a scene's OpenFOAM case."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(commands: argparse._SubParsersAction) -> None:
    """`generate`: write a scene's case without running it."""
    parser = commands.add_parser(
        "generate",
        help="write the OpenFOAM case of a scene (no run)",
        description="Validate SCENE and write its twoPhaseEulerFoam case (0/, constant/, system/, scene).",
    )
    parser.add_argument("scene", type=Path, help="scene file (TOML)")
    parser.add_argument(
        "--case", type=Path, required=True, help="case folder to write: new, empty, or a case written before"
    )
    parser.add_argument(
        "--overwrite",
        action="store_true",
        help="replace a case compliant-spheres wrote in CASE before (its results are deleted); "
        "a folder it did not write is never touched",
    )
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `generate`."""
    from ..harness.pipeline import prepare_case
    from ..scenes import load_scene

    scene = load_scene(args.scene)
    print(prepare_case(scene, args.case, overwrite=args.overwrite))
    return 0
