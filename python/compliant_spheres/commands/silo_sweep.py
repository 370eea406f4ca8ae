"""`compliant-spheres silo-sweep`: a siloDischarge scene over the orifice's width, against Beverloo."""

from __future__ import annotations

import argparse
from pathlib import Path

from .arguments import add_kind_sweep_options, floats


def register(commands: argparse._SubParsersAction) -> None:
    """`silo-sweep`: a silo over the orifice width D (resumable)."""
    parser = commands.add_parser(
        "silo-sweep",
        help="run a siloDischarge scene over orifice widths (resumable) and fit Beverloo's 2-D law",
        description="Runs SCENE (kind siloDischarge) at every orifice width D, keeping its cell size, silo, "
        "fill, material and model; a restart reruns only unfinished points. Writes silo_sweep.csv, "
        "silo_sweep.md (with the fitted C, k and exponent against the published 2-D constants) and a "
        "log-log plot of W against D - k sigma.",
    )
    parser.add_argument("scene", type=Path, help="the base scene (TOML, kind siloDischarge)")
    parser.add_argument(
        "--width",
        type=floats,
        default=None,
        help="comma-separated orifice widths D in m (default 6,10,14,20,28,40 grain diameters), "
        "each rounded to whole cells of the base scene's",
    )
    parser.add_argument(
        "--similar",
        action="store_true",
        help="scale the base silo with D instead: the same cells across the orifice, silo width, fill "
        "height and collector depth in D, time step in proportion to D (it must divide the fill's time "
        "and the write interval) and discharge time in (D/g)^1/2",
    )
    add_kind_sweep_options(parser, "results/silo-sweep", "the check's tolerance on the fill's base pressure")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `silo-sweep`."""
    from ..harness import kind_sweep, sweep
    from ..scenes.kinds.silo_discharge import orifice_sweep
    from ..scenes.kinds.silo_discharge.check import check_silo
    from ..scheduler.options import sweep_batch

    base, tolerance = kind_sweep.base_scene(args, "silo-sweep", check_silo, "siloDischarge")
    sigma = base.material.sigma
    widths = args.width or [n * sigma for n in orifice_sweep.DEFAULT_ORIFICES_IN_GRAINS]
    scenes = orifice_sweep.orifice_scenes(base, widths, sweep.point_name, args.similar)
    command = kind_sweep.point_command(args, "silo-sweep", "--width", widths)
    if args.similar:
        command.append("--similar")
    status = sweep_batch(args, "silo-sweep", scenes, command)
    if status is not None:
        return status
    try:
        points, scenes, unfinished = kind_sweep.run_or_gather(args, "silo-sweep", scenes)
    except kind_sweep.SweepInterruptedError:
        return 130
    rows = [
        orifice_sweep.outcome_row(
            check_silo(points / s.name, s, None, tolerance), kind_sweep.point_seconds(points / s.name)
        )
        for s in scenes
    ]
    if not rows:
        kind_sweep.report_unfinished("silo-sweep", unfinished)
        return 1
    fitted = orifice_sweep.fits(rows, base)
    table = orifice_sweep.write_table(rows, args.out / "silo_sweep.csv")
    figure = orifice_sweep.plot_sweep(rows, fitted, base, args.out / "silo_sweep.png")
    report = orifice_sweep.write_report(rows, fitted, args.out / "silo_sweep.md", figure)
    for row in rows:
        rate = "no steady W" if row["W_kg_per_m_s"] is None else f"W = {row['W_kg_per_m_s']:.4g} kg/(m s)"
        print(f"D/σ = {row['D_over_sigma']:.3g}: {rate}, {'pass' if row['passed'] else 'FAIL'}")
    for label, fit in fitted.items():
        print(f"Beverloo fit ({label}): C = {fit.C:.3g}, k = {fit.k:.3g}, exponent = {fit.exponent:.3g}")
    print(f"silo-sweep: report {report}, table {table}, figure {figure}")
    kind_sweep.report_unfinished("silo-sweep", unfinished)
    return 0 if all(row["passed"] for row in rows) and not unfinished else 1
