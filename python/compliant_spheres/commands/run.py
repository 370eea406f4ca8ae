"""`compliant-spheres run`: one scene end to end."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(commands: argparse._SubParsersAction) -> None:
    """`run`: one scene end to end."""
    parser = commands.add_parser(
        "run",
        help="generate, run and check one scene (a TOML file)",
        description="Write the OpenFOAM case of SCENE, run twoPhaseEulerFoam with compliantSpheres, check.",
    )
    parser.add_argument("scene", type=Path, help="scene file (TOML)")
    parser.add_argument("--case", type=Path, help="case folder (default: results/cases/<scene name>)")
    parser.add_argument(
        "--tolerance", type=float, default=1e-4, help="max relative error allowed (default 1e-4)"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `run`."""
    from ..harness.pipeline import run_scene
    from ..harness.scene import load_scene

    scene = load_scene(args.scene)
    case = args.case or Path("results") / "cases" / scene.name
    outcome = run_scene(scene, case, progress=not args.no_progress, tolerance=args.tolerance)
    seconds = ", ".join(f"{name} {value:.1f} s" for name, value in outcome.run.seconds.items())
    print(f"{case}: {seconds}")
    if outcome.check is None:
        return 0
    print(outcome.check.table())
    return 0 if outcome.check.passed else 1
