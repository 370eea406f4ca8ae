#!/usr/bin/env python3
"""Parallel scaling: Debian's fluidisedBed with compliantSpheres on 1 and 2 MPI ranks; speedup and efficiency.

The example at twice its resolution in each direction (default 60 x 400 = 24,000 cells),
prepared by compliant_spheres.scenes.kinds.fluidised_bed, decomposed into horizontal slabs
(scenes.case_files.decompose_par_dict, `simple`), run with mpirun, the rank counts alternating
(1, 2, 1, 2, …) for `--repeats` rounds. Per run: the solver's wall time and its CPU time per
step (ExecutionTime of rank 0, first `--skip` steps excluded; MPI ranks poll while they wait,
so rank 0's CPU time tracks its wall time). Speedup S = median t(1)/median t(n), efficiency
S/n. The 1-minute load average before each run is recorded: on a shared machine other work
inflates the multi-rank times most.

(The homogeneous-shear scene is no scaling case: at tens of thousands of cells its p_rgh and
energy solves stop at the harness's 50-iteration cap every step, see docs/performance.md.)

Usage: nice -n 10 .venv/bin/python benchmarks/parallel_scaling.py [--cells 60,400] [--steps 30]
       [--repeats 3] [--ranks 1,2] [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import os
import statistics
from pathlib import Path

from solver_log import seconds_per_step
from tqdm import tqdm

from compliant_spheres.openfoam.foam_files import write_dictionary
from compliant_spheres.openfoam.run import run_step
from compliant_spheres.scenes.case_files import decompose_par_dict
from compliant_spheres.scenes.kinds.fluidised_bed.case import prepare_fluidised_bed

SOLVER = "twoPhaseEulerFoam"
DELTA_T = 2e-4  # s, the example's


def prepare(case: Path, cells: tuple[int, int], steps: int, ranks: int) -> Path:
    """The bed with compliantSpheres, meshed, filled (setFields) and, for ranks > 1, decomposed."""
    end_time = steps * DELTA_T
    prepare_fluidised_bed(case, "compliantSpheres", end_time=end_time, write_interval=end_time, cells=cells)
    write_dictionary(case / "system" / "decomposeParDict", decompose_par_dict(ranks))
    run_step(case, ["blockMesh"], "blockMesh")
    run_step(case, ["setFields"], "setFields")
    if ranks > 1:
        run_step(case, ["decomposePar", "-force"], "decomposePar")
    return case


def solver_command(ranks: int) -> list[str]:
    """The solver, under mpirun for ranks > 1 (as openfoam.run does)."""
    if ranks == 1:
        return [SOLVER]
    return ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), SOLVER, "-parallel"]


def measure_once(case: Path, ranks: int, skip: int) -> dict[str, float]:
    """Run the prepared case once: solver wall s, CPU s/step, the load average before."""
    load = os.getloadavg()[0]
    wall = run_step(case, solver_command(ranks), SOLVER)
    return {
        "wall_s": wall,
        "cpu_per_step": seconds_per_step(case / f"log.{SOLVER}", skip),
        "load_before": load,
    }


def main() -> None:
    """Alternate the rank counts, print medians, speedup and efficiency, write CSV."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", default="60,400", help="cells across,up (default 60,400: 24,000 cells)")
    parser.add_argument("--steps", type=int, default=30, help="time steps per run (default 30)")
    parser.add_argument("--skip", type=int, default=5, help="first steps excluded from the per-step time")
    parser.add_argument("--repeats", type=int, default=3, help="alternating rounds; medians are reported")
    parser.add_argument("--ranks", default="1,2", help="comma-separated rank counts (first: the baseline)")
    parser.add_argument("--out", default="results/benchmarks/parallel_scaling", help="cases and CSV files")
    args = parser.parse_args()
    ranks = [int(r) for r in args.ranks.split(",")]
    cells = tuple(int(c) for c in args.cells.split(","))
    if len(cells) != 2 or min(cells) < 1 or min(ranks) < 1 or cells[1] < max(ranks):
        raise SystemExit(f"--cells = {args.cells!r}, --ranks = {args.ranks!r}: need two cell counts >= ranks")
    if not args.steps >= args.skip + 2:
        raise SystemExit(f"--steps = {args.steps} is out of range; admissible: >= skip + 2 = {args.skip + 2}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cases = {n: prepare(out / f"ranks{n}", cells, args.steps, n) for n in ranks}
    runs = []
    with tqdm(total=args.repeats * len(ranks), desc="parallel scaling", unit="run") as bar:
        for repeat in range(args.repeats):
            for n, case in cases.items():
                runs.append({"ranks": n, "repeat": repeat, **measure_once(case, n, args.skip)})
                bar.update()
    medians = {
        n: {
            key: statistics.median(r[key] for r in runs if r["ranks"] == n)
            for key in ("wall_s", "cpu_per_step")
        }
        for n in ranks
    }
    baseline = medians[ranks[0]]
    rows = []
    for n in ranks:
        wall_speedup = baseline["wall_s"] / medians[n]["wall_s"]
        step_speedup = baseline["cpu_per_step"] / medians[n]["cpu_per_step"]
        rows.append(
            {
                "ranks": n,
                "cells": cells[0] * cells[1],
                "steps": args.steps,
                "wall_s": f"{medians[n]['wall_s']:.4g}",
                "cpu_per_step_s": f"{medians[n]['cpu_per_step']:.4g}",
                "speedup_wall": f"{wall_speedup:.3f}",
                "efficiency_wall": f"{wall_speedup * ranks[0] / n:.3f}",
                "speedup_per_step": f"{step_speedup:.3f}",
                "efficiency_per_step": f"{step_speedup * ranks[0] / n:.3f}",
                "repeats": args.repeats,
            }
        )
    for name, table in (("runs.csv", runs), ("summary.csv", rows)):
        with open(out / name, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(table[0]))
            writer.writeheader()
            writer.writerows(table)
    loads = [r["load_before"] for r in runs]
    print(
        f"fluidisedBed (compliantSpheres), {cells[0]} x {cells[1]} cells, {args.steps} steps, "
        f"median of {args.repeats} (1-min load average before the runs: "
        f"{min(loads):.2f}..{max(loads):.2f}, {os.cpu_count()} CPUs)"
    )
    print(f"{'ranks':>5s} {'wall s':>8s} {'S':>6s} {'E':>6s} {'CPU s/step':>11s} {'S':>6s} {'E':>6s}")
    for r in rows:
        print(
            f"{r['ranks']:>5d} {r['wall_s']:>8s} {r['speedup_wall']:>6s} {r['efficiency_wall']:>6s} "
            f"{r['cpu_per_step_s']:>11s} {r['speedup_per_step']:>6s} {r['efficiency_per_step']:>6s}"
        )
    print(f"CSV: {out / 'summary.csv'}, {out / 'runs.csv'}")


if __name__ == "__main__":
    main()
