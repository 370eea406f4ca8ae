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
    parser.add_argument("--case", type=Path, required=True, help="case folder to write (replaced if present)")
    parser.add_argument(
        "--overwrite", action="store_true", help="replace CASE even if it holds results of a run (deleted)"
    )
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `generate`."""
    from ..harness.pipeline import prepare_case, written_times
    from ..harness.scene import load_scene

    scene = load_scene(args.scene)
    written = written_times(args.case)
    if written and not args.overwrite:
        raise ValueError(
            f"{args.case} holds the results of a run (times {written[0]} … {written[-1]}); "
            "add --overwrite to delete them and write the case afresh"
        )
    print(prepare_case(scene, args.case))
    return 0
