"""`compliant-spheres curves`: the paper's Figs 5–7 and their numbers."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..curves import DEFAULT_KAPPAS, compute_curves, write_curves_csv
from ..model import critical_volume_fraction
from .arguments import floats


def register(commands: argparse._SubParsersAction) -> None:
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
        type=floats,
        default=list(DEFAULT_KAPPAS),
        help="comma-separated kappa* values (default 1e1,1e3,...,1e11)",
    )
    parser.add_argument("--out", type=Path, default=Path("results/curves"), help="output folder")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `curves`."""
    from ..plots import plot_curves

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
