#!/usr/bin/env python3
"""What stiffness costs in time: the glass settling column at numerical Young's moduli 5e4 … 6.3e10 Pa.

For each E, side by side in one run:
- the stiffness planner's errors against glass (E = 6.3e10) at equal p and u' (φ, s/p, T over
  p ∈ [1, 1000] Pa, u' ∈ [0.01, 10] 1/s: model/stiffness.py);
- the elastic time step Δt = Δx/c, c = ((π/8) E/ρp)^½, 1 mm cells (elastic_courant = 1);
- the wall time of twoPhaseEulerFoam per step, measured on `--steps` steps of the 50 mm column, and
  the wall time to settle (0.5 s) from it; for E up to `--settle-up-to` the column is run to 0.5 s,
  and its final φ(y) compared with the static elastic bed of glass (max |φ − φ_glass| in the bed)
  and of the E used, with the mass change.

With `--outer-correctors N` the other route: every E at the flow's time step (1e-4 s) with the
particle model re-evaluated in each of N outer correctors ([numerics] outer_correctors), all run
to 0.5 s.

    nice -n 10 .venv/bin/python benchmarks/stiffness_cost.py [--steps 300] [--settle-up-to 1e7]
    nice -n 10 .venv/bin/python benchmarks/stiffness_cost.py --outer-correctors 4

Prints a markdown table (docs/performance.md "Stiffness") and writes results/benchmarks/stiffness_cost.csv.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
import tomllib
from dataclasses import replace
from pathlib import Path

import numpy as np
from tqdm import tqdm

from compliant_spheres.harness.pipeline import prepare_case
from compliant_spheres.model import Effects
from compliant_spheres.model.stiffness import StiffnessPlanner, elastic_wave_speed
from compliant_spheres.openfoam.read import read_fields
from compliant_spheres.openfoam.run import run_case
from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.kinds.settling_column.case import hydrostatic_profile

ROOT = Path(__file__).resolve().parent.parent
GLASS = 6.3e10
MODULI = (5e4, 1e6, 4.78e6, 1e7, 1e8, 1e9, 1e10, GLASS)
SETTLE = 0.5  # s: the 50 mm column is at rest well before


def scene_at(youngs_modulus: float, delta_t: float, end_time: float, name: str, outer: int | None = None):
    """The settledBed tutorial's column (50 mm, 1 mm cells, default ν_max) at one E and Δt (and the
    outer correctors, each re-evaluating the model, when `outer` is given)."""
    raw = tomllib.loads((ROOT / "tutorials" / "settledBed" / "scene.toml").read_text())
    raw["scene"]["name"] = name
    raw["material"]["youngs_modulus"] = youngs_modulus
    raw["model"].pop("nu_max", None)
    steps_per_write = max(1, round(end_time / 5 / delta_t))
    raw["numerics"] = {"delta_t": delta_t, "end_time": end_time, "write_interval": steps_per_write * delta_t}
    raw["numerics"]["end_time"] = 5 * raw["numerics"]["write_interval"]
    if outer is not None:
        raw["numerics"]["outer_correctors"] = outer
    return scene_from_dict(raw)


def bed_profile(case: Path, scene) -> tuple[np.ndarray, np.ndarray]:
    """Cell centres y and φ of the last written time."""
    fields = read_fields(case)
    cell = scene.flow.height / scene.mesh.cells_across
    return (np.arange(scene.mesh.cells_across) + 0.5) * cell, fields.alpha


def measure(
    youngs_modulus: float, steps: int, settle: bool, work: Path, planner: StiffnessPlanner, outer: int | None
) -> dict:
    """One row of the table."""
    errors = planner.errors(youngs_modulus)
    cell = 1e-3
    delta_t = cell / elastic_wave_speed(youngs_modulus, 2500.0) if outer is None else 1e-4
    delta_t = min(delta_t, 1e-4)  # the flow's own step: softer beads need no smaller one
    short = scene_at(youngs_modulus, delta_t, steps * delta_t, f"E{youngs_modulus:g}_short", outer)
    case = prepare_case(short, work / short.name, overwrite=True)
    started = time.perf_counter()
    run_case(case, short.numerics.end_time, 1, False)
    per_step = (time.perf_counter() - started) / round(short.numerics.end_time / delta_t)
    row = {
        "E": youngs_modulus,
        "phi_error": errors["phi"],
        "s_over_p_error": errors["s"],
        "T_error": errors["T"],
        "delta_t": delta_t,
        "wall_per_step": per_step,
        "wall_to_settle": per_step * SETTLE / delta_t,
        "settled": "",
        "phi_vs_glass_bed": math.nan,
        "phi_vs_own_bed": math.nan,
        "mass_change": math.nan,
    }
    if settle:
        full = scene_at(youngs_modulus, delta_t, SETTLE, f"E{youngs_modulus:g}", outer)
        case = prepare_case(full, work / full.name, overwrite=True)
        started = time.perf_counter()
        run_case(case, full.numerics.end_time, 1, False)
        row["wall_to_settle"] = time.perf_counter() - started
        y, phi = bed_profile(case, full)
        own = hydrostatic_profile(full, y)
        glass = hydrostatic_profile(replace(full, material=replace(full.material, youngs_modulus=GLASS)), y)
        inside = y < min(own.bed_top, glass.bed_top) - 2e-3
        row["settled"] = "run"
        row["phi_vs_glass_bed"] = float(np.max(np.abs(phi[inside] - glass.phi[inside])))
        row["phi_vs_own_bed"] = float(np.max(np.abs(phi[inside] - own.phi[inside])))
        row["mass_change"] = float(phi.sum() * 1e-3 / (full.flow.phi0 * full.flow.height) - 1)
    return row


def table(rows: list[dict]) -> str:
    """The markdown table."""
    lines = [
        "| E [Pa] | φ / s/p / T error vs glass at equal p, u' | Δt [s] | wall per step [ms] | "
        "wall to settle 0.5 s | max |φ − φ_glass bed| | max |φ − φ_own bed| | mass change |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        settle = f"{r['wall_to_settle']:.0f} s" + (" (run)" if r["settled"] else " (extrapolated)")
        lines.append(
            f"| {r['E']:.3g} | {r['phi_error']:.2g} / {r['s_over_p_error']:.2g} / {r['T_error']:.2g} | "
            f"{r['delta_t']:.2g} | {1e3 * r['wall_per_step']:.2f} | {settle} | {r['phi_vs_glass_bed']:.2g} | "
            f"{r['phi_vs_own_bed']:.2g} | {r['mass_change']:.2g} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Measure every E and print the table."""
    summary = __doc__.split("\n\n")[0]
    parser = argparse.ArgumentParser(prog="benchmarks/stiffness_cost.py", description=summary)
    parser.add_argument("--steps", type=int, default=300, help="steps timed per E (default 300)")
    parser.add_argument(
        "--settle-up-to", type=float, default=1e7, help="run the column to rest up to this E (default 1e7 Pa)"
    )
    parser.add_argument(
        "--outer-correctors",
        type=int,
        default=None,
        help="Δt = 1e-4 s for every E, the model re-evaluated in N outer correctors (all run to 0.5 s)",
    )
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "benchmarks", help="output folder")
    args = parser.parse_args(argv)
    if args.steps < 10:
        parser.error(f"--steps = {args.steps} is out of range; admissible: >= 10")
    outer = args.outer_correctors
    if outer is not None and not 1 <= outer <= 50:
        parser.error(f"--outer-correctors = {outer} is out of range; admissible: 1..50")
    settle_up_to = GLASS if outer is not None else args.settle_up_to
    work = args.out / ("stiffness_cost" if outer is None else f"stiffness_cost_outer{outer}")
    work.mkdir(parents=True, exist_ok=True)
    glass = scene_at(GLASS, 1e-4, 1e-3, "glass").material
    planner = StiffnessPlanner(glass, Effects.all(), None, None, (1.0, 1000.0), (0.01, 10.0))
    rows = [
        measure(E, args.steps, E <= settle_up_to, work, planner, outer)
        for E in tqdm(MODULI, desc="stiffness", unit="E")
    ]
    with open(args.out / f"{work.name}.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
