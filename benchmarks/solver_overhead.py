#!/usr/bin/env python3
"""Model overhead in the solver: time per twoPhaseEulerFoam step, compliantSpheres vs Debian's kineticTheory.

The same case — Debian's fluidisedBed example (30 x 200 = 6000 cells, Δt = 2e-4 s), prepared by
compliant_spheres.scenes.kinds.fluidised_bed — runs with Debian's own `kineticTheory` (`equilibrium
on`) and with `compliantSpheres` (the full model, the full model with the `calibrated` closures of
issue 17, with the `calibratedOnset` preset of issue 33, and each effects subset), alternately
(stock, full, calibrated, calibratedOnset, subsets, stock, full, … for `--repeats` rounds) so that a
change of machine load hits every variant alike. Reported per variant: the median over the rounds of
the solver's own CPU time per step (ExecutionTime, first `--skip` steps excluded), of the solver's
wall time, of the p_rgh GAMG iterations per step (the physics changes the pressure solve: a model
that makes the pressure solve harder costs time that is not its own), and the ratios to the stock
model. Targets: compliantSpheres full model <= 1.05 x stock (issue 6); the presets' cost per step is
printed as a ratio to the full model's (issue 17 sets the calibrated closures' target, 1.1 x, per
state in the C++ core: benchmarks/core_throughput.sh; issue 33 sets calibratedOnset's, 1.02 x per
step).

Usage: nice -n 10 .venv/bin/python benchmarks/solver_overhead.py [--steps 60] [--repeats 3] [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import os
import statistics
from pathlib import Path

from solver_log import linear_iterations_per_step, seconds_per_step
from tqdm import tqdm

from compliant_spheres.model import Effects
from compliant_spheres.model.effects import EFFECT_NAMES
from compliant_spheres.scenes.kinds.fluidised_bed.case import prepare_fluidised_bed, run_fluidised_bed

STOCK = "kineticTheory"
DELTA_T = 2e-4  # s, the example's
TARGET = 1.05


FULL, CALIBRATED = "compliantSpheres all", "compliantSpheres calibrated"
CALIBRATED_ONSET = "compliantSpheres calibratedOnset"


def variants(subsets: bool) -> dict[str, tuple[str, str, dict[str, str]]]:
    """Name → (particle model, effects, coefficients): stock, full, calibrated, each effect dropped, none."""
    chosen = {
        STOCK: (STOCK, "all", {}),
        FULL: ("compliantSpheres", "all", {}),
        CALIBRATED: ("compliantSpheres", "all", {"closures": "calibrated"}),
        CALIBRATED_ONSET: ("compliantSpheres", "all", {"closures": "calibratedOnset"}),
    }
    if subsets:
        for name in EFFECT_NAMES:
            dropped = Effects.all().without(name).spelling()
            chosen[f"compliantSpheres -{name}"] = ("compliantSpheres", dropped, {})
        chosen["compliantSpheres none"] = ("compliantSpheres", "none", {})
    return chosen


def folder_name(variant: str) -> str:
    """A case folder name for a variant."""
    return variant.replace(" ", "_").replace("-", "no_")


def measure_once(case: Path, skip: int) -> dict[str, float]:
    """Run a prepared case once; its CPU s/step, wall s and p_rgh iterations/step."""
    load = os.getloadavg()[0]
    record = run_fluidised_bed(case)
    log = record.logs["twoPhaseEulerFoam"]
    return {
        "cpu_per_step": seconds_per_step(log, skip),
        "wall_s": record.seconds["twoPhaseEulerFoam"],
        "p_rgh_iterations_per_step": linear_iterations_per_step(log, skip, "p_rgh"),
        "load_before": load,
    }


def summarise(runs: list[dict], names: list[str]) -> list[dict]:
    """Medians per variant and ratios to the stock model's medians."""
    medians = {}
    for name in names:
        mine = [run for run in runs if run["variant"] == name]
        medians[name] = {
            key: statistics.median(r[key] for r in mine)
            for key in mine[0]
            if key not in ("variant", "repeat", "load_before")
        }
    stock = medians[STOCK]
    rows = []
    for name in names:
        m = medians[name]
        rows.append(
            {
                "variant": name,
                "cpu_per_step_s": f"{m['cpu_per_step']:.5g}",
                "cpu_ratio": f"{m['cpu_per_step'] / stock['cpu_per_step']:.4g}",
                "wall_s": f"{m['wall_s']:.4g}",
                "wall_ratio": f"{m['wall_s'] / stock['wall_s']:.4g}",
                "p_rgh_iterations_per_step": f"{m['p_rgh_iterations_per_step']:.4g}",
                "repeats": sum(run["variant"] == name for run in runs),
            }
        )
    return rows


def write_csv(path: Path, rows: list[dict]) -> None:
    """Rows of dicts with the same keys to CSV."""
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def main() -> None:
    """Prepare every variant, run them alternately, print and write medians and ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=60, help="time steps per run (default 60)")
    parser.add_argument("--skip", type=int, default=10, help="first steps excluded from the per-step time")
    parser.add_argument("--repeats", type=int, default=3, help="alternating rounds; medians are reported")
    parser.add_argument("--no-subsets", action="store_true", help="only the stock and the full model")
    parser.add_argument("--out", default="results/benchmarks/solver_overhead", help="cases and CSV files")
    args = parser.parse_args()
    if not args.steps >= args.skip + 2:
        raise SystemExit(f"--steps = {args.steps} is out of range; admissible: >= skip + 2 = {args.skip + 2}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    chosen = variants(not args.no_subsets)
    end_time = args.steps * DELTA_T
    cases = {
        name: prepare_fluidised_bed(
            out / folder_name(name),
            model,
            effects,
            end_time=end_time,
            write_interval=end_time,
            coefficients=coefficients,
        )
        for name, (model, effects, coefficients) in chosen.items()
    }
    runs = []
    with tqdm(total=args.repeats * len(cases), desc="solver overhead", unit="run") as bar:
        for repeat in range(args.repeats):
            for name, case in cases.items():
                runs.append({"variant": name, "repeat": repeat, **measure_once(case, args.skip)})
                bar.update()
    rows = summarise(runs, list(cases))
    write_csv(out / "runs.csv", runs)
    write_csv(out / "summary.csv", rows)
    loads = [run["load_before"] for run in runs]
    print(
        f"1-minute load average before the runs: {min(loads):.2f}..{max(loads):.2f} on {os.cpu_count()} CPUs"
    )
    print(
        f"fluidisedBed, 6000 cells, {args.steps} steps (first {args.skip} excluded), median of {args.repeats}"
    )
    print(
        f"{'variant':34s} {'CPU s/step':>10s} {'ratio':>7s} {'wall s':>7s} {'ratio':>7s} "
        f"{'p_rgh it/step':>13s}"
    )
    for r in rows:
        print(
            f"{r['variant']:34s} {r['cpu_per_step_s']:>10s} {r['cpu_ratio']:>7s} {r['wall_s']:>7s} "
            f"{r['wall_ratio']:>7s} {r['p_rgh_iterations_per_step']:>13s}"
        )
    full = next(r for r in rows if r["variant"] == FULL)
    met = float(full["cpu_ratio"]) <= TARGET
    print(f"target: compliantSpheres all <= {TARGET} x {STOCK} per step: {'met' if met else 'MISSED'}")
    for name in (CALIBRATED, CALIBRATED_ONSET):
        preset = next(r for r in rows if r["variant"] == name)
        print(
            f"{name.split()[1]} closures: "
            f"{float(preset['cpu_per_step_s']) / float(full['cpu_per_step_s']):.3f} x"
            " the full model's CPU per step (issue 33's target for calibratedOnset: <= 1.02)"
        )
    print(f"CSV: {out / 'summary.csv'}, {out / 'runs.csv'}")


if __name__ == "__main__":
    main()
