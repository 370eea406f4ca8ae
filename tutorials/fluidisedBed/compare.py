#!/usr/bin/env python3
"""tutorials/fluidisedBed: Debian's bed with compliantSpheres (planner's effects) against stock kineticTheory.

    ../../.venv/bin/python compare.py prepare .   # the two cases, from scene.toml
    ../../.venv/bin/python compare.py run .       # run, plot, check

`prepare` writes ./compliantSpheres, the case of scene.toml (what `compliant-spheres generate
scene.toml --case compliantSpheres` writes: our model; material, effects — `effects = "plan"`
resolves to the planner's set — mesh and numerics of the scene) and ./kineticTheory, the same
scene with `flow.particle_model = "kineticTheory"` (Debian's model, the same mesh and numerics);
both with Debian's own constant/ and system/ files (the fluidisedBed kind's writer, which
replaces only cases it marked, with --overwrite). `run` meshes and solves both,
one after the other, then writes history.csv and fluidisedBed.png (bed centroid, bed surface and
pressure drop / bed weight over time for both models) and checks (`check_bed`):

- every field finite and 0 <= α <= alphaMax at every written time;
- fluidised: after `settle` s the time-averaged pressure drop carries the bed's weight per area
  within `weight_tolerance` (the walls and the startup transient carry the rest);
- expanded: the particles' centroid has risen above its initial height;
- our model stays inside the [plan] range of φ the effects were chosen for (max α <= its top
  + 0.005, the rigid-sphere limiter's reach);
- the two models' final centroids agree within `centroid_tolerance` (relative).
"""

from __future__ import annotations

import argparse
import csv
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from compliant_spheres.harness.pipeline import prepare_case
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.kinds.fluidised_bed.case import run_fluidised_bed
from compliant_spheres.scenes.kinds.fluidised_bed.flow import PARTICLE_MODELS as MODELS
from compliant_spheres.scenes.kinds.fluidised_bed.history import BedHistory, bed_history


@dataclass(frozen=True)
class BedCheck:
    """One numeric assertion of the tutorial and its outcome."""

    name: str
    value: float
    limit: str
    passed: bool


def prepare(
    tutorial: Path,
    end_time: float | None = None,
    cells: tuple[int, int] | None = None,
    overwrite: bool = False,
) -> dict[str, Path]:
    """Write both cases of the tutorial from its scene.toml (shorter or coarser if asked)."""
    tutorial = Path(tutorial)
    scene = load_scene(tutorial / "scene.toml")
    if end_time is not None:
        n = scene.numerics
        shorter = min(n.write_interval or n.end_time, end_time)
        scene = replace(scene, numerics=replace(n, end_time=end_time, write_interval=shorter))
    if cells is not None:
        scene = replace(scene, mesh=replace(scene.mesh, cells_across=cells[0], cells_along=cells[1]))
    return {
        model: prepare_case(
            replace(scene, flow=replace(scene.flow, particle_model=model)), tutorial / model, overwrite
        )
        for model in MODELS
    }


def histories(tutorial: Path) -> dict[str, BedHistory]:
    """The bed history of each of the tutorial's runs."""
    return {model: bed_history(Path(tutorial) / model) for model in MODELS}


def check_bed(
    runs: dict[str, BedHistory],
    phi_top: float,
    settle: float = 0.1,
    weight_tolerance: float = 0.25,
    centroid_tolerance: float = 0.15,
) -> list[BedCheck]:
    """The tutorial's numeric assertions (see the module docstring)."""
    checks = []
    for model, h in runs.items():
        checks.append(BedCheck(f"{model}: fields finite", float(h.finite.all()), "= 1", bool(h.finite.all())))
        low, high = float(h.alpha_min.min()), float(h.alpha_max.max())
        checks.append(BedCheck(f"{model}: min alpha", low, ">= 0", low >= 0.0))
        checks.append(
            BedCheck(
                f"{model}: max alpha",
                high,
                f"<= alphaMax {h.alpha_max_allowed:g}",
                high <= h.alpha_max_allowed,
            )
        )
        late = h.times > settle
        ratio = float(np.mean(h.pressure_drop[late]) / h.weight_per_area) if late.any() else float("nan")
        checks.append(
            BedCheck(
                f"{model}: mean pressure drop / bed weight after {settle:g} s",
                ratio,
                f"1 +- {weight_tolerance:g}",
                abs(ratio - 1.0) <= weight_tolerance,
            )
        )
        rise = float(h.centroid[-1] - h.centroid[0])
        checks.append(BedCheck(f"{model}: centroid rise [m]", rise, "> 0", rise > 0.0))
    ours = runs["compliantSpheres"]
    top = float(ours.alpha_max.max())
    checks.append(
        BedCheck(
            "compliantSpheres: max alpha within the plan",
            top,
            f"<= {phi_top + 0.005:g}",
            top <= phi_top + 0.005,
        )
    )
    a, b = ours.centroid[-1], runs["kineticTheory"].centroid[-1]
    difference = float(abs(a - b) / b)
    checks.append(
        BedCheck(
            "final centroid: |ours - kineticTheory| / kineticTheory",
            difference,
            f"<= {centroid_tolerance:g}",
            difference <= centroid_tolerance,
        )
    )
    return checks


def write_csv(runs: dict[str, BedHistory], path: Path) -> Path:
    """history.csv: one row per model and written time."""
    with open(path, "w", newline="") as stream:
        writer = None
        for model, h in runs.items():
            for row in h.rows():
                if writer is None:
                    writer = csv.DictWriter(stream, fieldnames=["model", *row])
                    writer.writeheader()
                writer.writerow({"model": model, **row})
    return path


def plot(runs: dict[str, BedHistory], path: Path) -> Path:
    """fluidisedBed.png: centroid, surface and pressure drop / weight against time, both models."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (expansion, pressure) = plt.subplots(1, 2, figsize=(11, 4.2))
    styles = {
        "compliantSpheres": ("C0", "compliantSpheres (planned effects)"),
        "kineticTheory": ("C3", "kineticTheory (stock)"),
    }
    for model, h in runs.items():
        colour, label = styles[model]
        expansion.plot(h.times, h.centroid, color=colour, label=f"{label}: centroid")
        expansion.plot(h.times, h.surface, color=colour, ls="--", label=f"{label}: surface (row α ≥ 0.1)")
        pressure.plot(h.times[1:], h.pressure_drop[1:] / h.weight_per_area, color=colour, label=label)
    expansion.set(xlabel="t [s]", ylabel="height [m]", title="bed expansion")
    pressure.axhline(1.0, color="k", lw=0.8, ls=":", label="bed weight per area")
    pressure.set(xlabel="t [s]", ylabel="Δp (bottom − top) / (ρp g V_p / A)", title="pressure drop")
    expansion.set_ylim(0.0, 1.25)  # room for the legend above the column's 1 m
    for axes in (expansion, pressure):
        axes.grid(alpha=0.3)
        axes.legend(fontsize=7, loc="upper left")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def run(tutorial: Path, progress: bool = True) -> list[BedCheck]:
    """Run both cases, write history.csv and fluidisedBed.png, return the checks."""
    tutorial = Path(tutorial)
    scene = load_scene(tutorial / "scene.toml")
    for model in MODELS:
        record = run_fluidised_bed(tutorial / model, progress=progress)
        print(f"{model}: twoPhaseEulerFoam {record.seconds['twoPhaseEulerFoam']:.1f} s")
    runs = histories(tutorial)
    write_csv(runs, tutorial / "history.csv")
    plot(runs, tutorial / "fluidisedBed.png")
    phi_top = scene.plan.phi[1] if scene.plan is not None else 1.0
    return check_bed(runs, phi_top)


def format_checks(checks: list[BedCheck]) -> str:
    """The checks as lines `PASS name: value (limit)`."""
    return "\n".join(f"{'PASS' if c.passed else 'FAIL'}  {c.name}: {c.value:.4g} ({c.limit})" for c in checks)


def main(argv: list[str] | None = None) -> int:
    """prepare | run a fluidisedBed tutorial folder."""
    parser = argparse.ArgumentParser(
        prog="compare.py",
        description="The fluidisedBed tutorial: prepare its two cases, or run, plot and check them.",
    )
    parser.add_argument("action", choices=("prepare", "run"), help="prepare the cases, or run them")
    parser.add_argument("tutorial", type=Path, help="the tutorial folder (with scene.toml)")
    parser.add_argument("--end-time", type=float, help="prepare: shorter runs (s)")
    parser.add_argument("--cells", type=int, nargs=2, metavar=("NX", "NY"), help="prepare: another mesh")
    parser.add_argument("--overwrite", action="store_true", help="prepare: replace the cases written earlier")
    parser.add_argument("--no-progress", action="store_true", help="run: no progress bars")
    args = parser.parse_args(argv)
    if args.action == "prepare":
        cells = tuple(args.cells) if args.cells else None
        for model, case in prepare(args.tutorial, args.end_time, cells, args.overwrite).items():
            print(f"{model}: {case}")
        return 0
    checks = run(args.tutorial, progress=not args.no_progress)
    print(format_checks(checks))
    print(f"plot: {args.tutorial / 'fluidisedBed.png'}; table: {args.tutorial / 'history.csv'}")
    return 0 if all(c.passed for c in checks) else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except ValueError as error:  # bad input: the message, no traceback (exit 2, as the CLI)
        print(f"compare.py: error: {error}", file=sys.stderr)
        sys.exit(2)
