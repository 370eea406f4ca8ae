"""`compliant-spheres run`: one scene end to end."""

from __future__ import annotations

import argparse
import signal
import sys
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
    parser.add_argument(
        "--resume",
        action="store_true",
        help="continue an interrupted run of the same scene in CASE from its latest time "
        "(default: regenerate the case and start from 0)",
    )
    parser.add_argument(
        "--overwrite",
        action="store_true",
        help="regenerate CASE even if it holds results of an earlier run (they are deleted)",
    )
    parser.set_defaults(handler=handle)


def _interrupt(signum: int, frame: object) -> None:
    """SIGTERM: stop the solver (run_step does) and keep what it wrote."""
    raise KeyboardInterrupt


def handle(args: argparse.Namespace) -> int:
    """Handle `run`."""
    from ..harness.pipeline import run_scene, written_times
    from ..harness.scene import load_scene

    scene = load_scene(args.scene)
    case = args.case or Path("results") / "cases" / scene.name
    written = written_times(case)
    if written and not (args.resume or args.overwrite):
        raise ValueError(
            f"{case} holds the results of an earlier run (times {written[0]} … {written[-1]}); "
            "add --resume to carry on from them or --overwrite to delete them and start afresh"
        )
    previous = signal.signal(signal.SIGTERM, _interrupt)  # SIGTERM behaves like Ctrl-C
    try:
        outcome = run_scene(
            scene, case, progress=not args.no_progress, tolerance=args.tolerance, resume=args.resume
        )
    except KeyboardInterrupt:
        print(
            f"run interrupted: the time folders written in {case} are kept; "
            "add --resume to the same command to carry on",
            file=sys.stderr,
        )
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
    seconds = ", ".join(f"{name} {value:.1f} s" for name, value in outcome.run.seconds.items())
    print(f"{case}: {seconds}")
    if outcome.check is None:
        return 0
    print(outcome.check.table())
    return 0 if outcome.check.passed else 1
