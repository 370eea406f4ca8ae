"""The `compliant-spheres` command: a thin layer over the package's functions."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from .curves import DEFAULT_KAPPAS, compute_curves, write_curves_csv
from .model import RADIAL_MODELS, RESTITUTION_MODELS, critical_volume_fraction, kappa_star
from .table import RowError, evaluate_table, format_value, model_from_key


def _floats(text: str) -> list[float]:
    """Parse a comma-separated list of numbers."""
    return [float(item) for item in text.split(",") if item.strip()]


def _add_evaluate(commands: argparse._SubParsersAction) -> None:
    """`evaluate`: one state from flags, or a table from --input/--output."""
    parser = commands.add_parser(
        "evaluate",
        help="evaluate the model at one state or for a CSV table of states",
        description="Evaluate T, p, s, s/p, L, regime, collision frequency and pPrime (MODEL.md).",
    )
    parser.add_argument("--input", type=Path, help="CSV of states (see README for the columns)")
    parser.add_argument("--output", type=Path, help="CSV to write: the input columns plus the outputs")
    parser.add_argument("--phi", type=float, help="solid volume fraction, 0 <= phi < 1")
    parser.add_argument("--shear-rate", type=float, help="shear rate u' (1/s), >= 0")
    parser.add_argument("--div-u", type=float, default=0.0, help="divergence of the velocity (1/s)")
    parser.add_argument("--kn", type=float, help="contact stiffness (N/m), > 0; needed with compliance")
    parser.add_argument("--rho-p", type=float, help="particle density (kg/m3), > 0")
    parser.add_argument("--sigma", type=float, help="sphere diameter (m), > 0")
    parser.add_argument("--e", type=float, help="normal restitution, 0 < e < 1")
    parser.add_argument("--mu", type=float, help="sliding friction, >= 0")
    parser.add_argument("--beta0", type=float, default=0.0, help="tangential restitution, -1..1")
    parser.add_argument("--phic", type=float, help="critical volume fraction (default: from mu)")
    parser.add_argument("--effects", default="all", help="all, none or names joined by +")
    parser.add_argument("--radial", default="seed", choices=RADIAL_MODELS, help="radial distribution")
    parser.add_argument(
        "--restitution",
        default="JenkinsZhang2002",
        choices=RESTITUTION_MODELS,
        help="effective restitution closure",
    )
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    parser.set_defaults(handler=_run_evaluate)


def _run_evaluate(args: argparse.Namespace) -> int:
    """Handle `evaluate`."""
    if args.input or args.output:
        if not (args.input and args.output):
            raise ValueError("--input and --output go together")
        count = evaluate_table(args.input, args.output)
        print(f"evaluated {count} states into {args.output}", file=sys.stderr)
        return 0
    required = {
        "--phi": args.phi,
        "--shear-rate": args.shear_rate,
        "--rho-p": args.rho_p,
        "--sigma": args.sigma,
        "--e": args.e,
        "--mu": args.mu,
    }
    missing = [flag for flag, value in required.items() if value is None]
    if missing:
        raise ValueError(f"missing {', '.join(missing)} (or give --input/--output)")
    key = (
        args.kn,
        args.rho_p,
        args.sigma,
        args.e,
        args.mu,
        args.beta0,
        args.phic,
        args.effects,
        args.radial,
        args.restitution,
    )
    model = model_from_key(key)
    out = model.evaluate(args.phi, args.shear_rate, args.div_u)
    values: dict[str, object] = {
        "T": float(out.T),
        "p": float(out.p),
        "s": float(out.s),
        "ratio": float(out.ratio),
        "L": float(out.L),
        "regime": str(out.regime),
        "collision_frequency": float(out.collision_frequency),
        "pPrime": float(out.p_prime),
        "nu": float(out.nu),
        "phic": model.phic,
        "epsilon": model.epsilon,
        "J": model.pair_correction,
        "contact_duration": model.contact_duration,
        "T_star": float(out.T_star),
        "p_star": float(out.p_star),
        "s_star": float(out.s_star),
    }
    if args.kn is not None and args.shear_rate > 0:
        values["kappa_star"] = kappa_star(args.kn, args.rho_p, args.sigma, args.shear_rate)
    if args.json:
        print(json.dumps({k: (v if isinstance(v, str) else float(v)) for k, v in values.items()}))
    else:
        for name, value in values.items():
            print(f"{name:20s} {format_value(value)}")
    return 0


def _add_curves(commands: argparse._SubParsersAction) -> None:
    """`curves`: the paper's Figs 5–7."""
    parser = commands.add_parser(
        "curves",
        help="draw the paper's Figs 5-7 (p*, s*, s/p vs phi by kappa*) and write their CSV",
        description="Write fig5_pressure.png, fig6_shear_stress.png, fig7_stress_ratio.png and curves.csv.",
    )
    parser.add_argument("--e", type=float, default=0.7, help="normal restitution (default 0.7)")
    parser.add_argument("--mu", type=float, default=0.5, help="sliding friction (default 0.5)")
    parser.add_argument(
        "--kappa",
        type=_floats,
        default=list(DEFAULT_KAPPAS),
        help="comma-separated kappa* values (default 1e1,1e3,...,1e11)",
    )
    parser.add_argument("--out", type=Path, default=Path("results/curves"), help="output folder")
    parser.set_defaults(handler=_run_curves)


def _run_curves(args: argparse.Namespace) -> int:
    """Handle `curves`."""
    from .plots import plot_curves

    for kappa in args.kappa:
        if not kappa > 0:
            raise ValueError(f"kappa = {kappa!r} is out of range; admissible: > 0")
    curves = compute_curves(args.e, args.mu, args.kappa)
    args.out.mkdir(parents=True, exist_ok=True)
    write_curves_csv(curves, args.out / "curves.csv")
    phic = critical_volume_fraction(args.mu)
    paths = plot_curves(curves, phic, args.out, f"e = {args.e}, μ = {args.mu}")
    for path in [args.out / "curves.csv", *paths]:
        print(path)
    return 0


def _add_run(commands: argparse._SubParsersAction) -> None:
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
    parser.set_defaults(handler=_run_run)


def _run_run(args: argparse.Namespace) -> int:
    """Handle `run`."""
    from .harness.pipeline import run_scene
    from .harness.scene import load_scene

    scene = load_scene(args.scene)
    case = args.case or Path("results") / "cases" / scene.name
    outcome = run_scene(scene, case, progress=not args.no_progress, tolerance=args.tolerance)
    seconds = ", ".join(f"{name} {value:.1f} s" for name, value in outcome.run.seconds.items())
    print(f"{case}: {seconds}")
    if outcome.check is None:
        return 0
    print(outcome.check.table())
    return 0 if outcome.check.passed else 1


def _add_generate(commands: argparse._SubParsersAction) -> None:
    """`generate`: write a scene's case without running it."""
    parser = commands.add_parser(
        "generate",
        help="write the OpenFOAM case of a scene (no run)",
        description="Validate SCENE and write its twoPhaseEulerFoam case (0/, constant/, system/, scene).",
    )
    parser.add_argument("scene", type=Path, help="scene file (TOML)")
    parser.add_argument("--case", type=Path, required=True, help="case folder to write (replaced if present)")
    parser.set_defaults(handler=_run_generate)


def _run_generate(args: argparse.Namespace) -> int:
    """Handle `generate`."""
    from .harness.pipeline import prepare_case
    from .harness.scene import load_scene

    scene = load_scene(args.scene)
    print(prepare_case(scene, args.case))
    return 0


def _add_check(commands: argparse._SubParsersAction) -> None:
    """`check`: a finished case against the reference."""
    parser = commands.add_parser(
        "check",
        help="compare a finished case with the reference (exit 1 above tolerance)",
        description="Per-quantity max and mean relative error of T, p, s, s/p and U against the reference.",
    )
    parser.add_argument("case", type=Path, help="case folder (holds scene.toml)")
    parser.add_argument(
        "--tolerance", type=float, default=1e-4, help="max relative error allowed (default 1e-4)"
    )
    parser.set_defaults(handler=_run_check)


def _run_check(args: argparse.Namespace) -> int:
    """Handle `check`."""
    from .harness.check import check_case

    report = check_case(args.case, args.tolerance)
    print(report.table())
    return 0 if report.passed else 1


def _add_sweep(commands: argparse._SubParsersAction) -> None:
    """`sweep`: the grid of homogeneous-shear scenes."""
    parser = commands.add_parser(
        "sweep",
        help="run a grid of homogeneous-shear scenes (resumable) and report CFD against the reference",
        description="Runs kappa* x phi points (and rigid points) concurrently; a restart reruns only "
        "unfinished points. Writes sweep.csv, report.md and Figs 5-7 with the CFD points.",
    )
    parser.add_argument("--out", type=Path, default=Path("results/sweep"), help="output folder")
    parser.add_argument(
        "--kappa", type=_floats, default=None, help="comma-separated kappa* (default 1e1..1e11)"
    )
    parser.add_argument(
        "--phi", type=_floats, default=None, help="comma-separated phi (default 0.5,0.56,0.6,0.62)"
    )
    parser.add_argument(
        "--rigid-phi", type=_floats, default=None, help="phi of rigid points (default 0.5,0.56)"
    )
    parser.add_argument("--workers", type=int, default=None, help="concurrent runs (default: cores)")
    parser.add_argument("--tolerance", type=float, default=1e-4, help="max relative error allowed")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(handler=_run_sweep)


def _run_sweep(args: argparse.Namespace) -> int:
    """Handle `sweep`."""
    from .harness import sweep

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


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="compliant-spheres",
        description="The compliant-sphere rheology of Jenkins & Berzi: reference model and OpenFOAM harness.",
    )
    commands = parser.add_subparsers(dest="command", required=True)
    _add_evaluate(commands)
    _add_curves(commands)
    _add_generate(commands)
    _add_run(commands)
    _add_check(commands)
    _add_sweep(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command; bad input ends with its message and exit status 2."""
    args = build_parser().parse_args(argv)
    try:
        return args.handler(args)
    except (RowError, ValueError, FileNotFoundError, RuntimeError) as error:
        print(f"compliant-spheres {args.command}: error: {error}", file=sys.stderr)
        return 2
