#!/usr/bin/env python3
"""The cost of the conduction effect in the solver: time per twoPhaseEulerFoam step, with and without.

Issue 30's target: conduction on costs at most 1.3 x the local model per step. Two scenes, each run
with effects `all` and `all+conduction`, alternately (`--repeats` rounds) so that the machine's load
hits both alike:
- the chute of tests/openfoam/test_conduction.py (glass-like beads on soft contacts, 25°, a 10 σ
  layer), 80 cells across and `--along` cells along the slope (default 100: 8000 cells), from the
  1-D solution with conduction;
- homogeneous shear (jammed, φ = 0.61), 80 × `--along` cells, where ∇T = 0.
Reported per scene and variant: the median over the rounds of the solver's CPU time per step
(ExecutionTime, first `--skip` steps excluded), and the ratio conduction/local. Each round's numbers
are appended to `--out`/conduction_cost.csv.

Usage: nice -n 5 .venv/bin/python benchmarks/conduction_cost.py [--steps 40] [--repeats 3] [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import statistics
from pathlib import Path

from solver_log import seconds_per_step
from tqdm import tqdm

from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.scenes import scene_from_dict

TARGET = 1.3
CHUTE = {
    "scene": {"name": "chute", "kind": "inclinedChute"},
    "material": {"sigma": 5e-4, "rho_p": 2500.0, "e": 0.9, "mu": 0.5, "kn": 1000.0},
    "model": {"full_pressure_gradient": "on"},
    "flow": {"theta": 25.0, "depth": 0.005, "height": 0.00625},
    "mesh": {"cells_across": 80},
}
SHEAR = {
    "scene": {"name": "shear", "kind": "homogeneousShear"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kappa_star": 1e9},
    "model": {"nu_max": 1e6},
    "flow": {"phi": 0.61, "wall_velocity": 0.1, "gap": 0.01},
    "mesh": {"cells_across": 80},
}
SCENES = {"chute": (CHUTE, 1.25e-5), "shear": (SHEAR, 1e-4)}
VARIANTS = ("all", "all+conduction")


def scene_of(name: str, effects: str, steps: int, along: int) -> object:
    """The scene `name` with the given effects, run for `steps` steps on `along` cells along the flow."""
    raw, step = SCENES[name]
    table = {section: dict(values) for section, values in raw.items()}
    table["model"]["effects"] = effects
    table["mesh"]["cells_along"] = along
    table["numerics"] = {"delta_t": step, "end_time": steps * step, "write_interval": steps * step}
    table["scene"]["name"] = f"{name}-{effects.replace('+', '-')}"
    return scene_from_dict(table)


def main() -> int:
    """Run the rounds, print the medians and the ratios; exit 1 if a ratio exceeds the target."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--steps", type=int, default=40, help="time steps per run (default 40)")
    parser.add_argument("--skip", type=int, default=5, help="start-up steps left out (default 5)")
    parser.add_argument("--repeats", type=int, default=3, help="rounds (default 3)")
    parser.add_argument("--along", type=int, default=100, help="cells along the flow (default 100)")
    parser.add_argument("--out", type=Path, default=Path("results/benchmarks/conduction_cost"), help="folder")
    args = parser.parse_args()
    if args.steps <= args.skip + 1 or args.repeats < 1 or args.along < 1:
        parser.error("--steps must exceed --skip + 1, --repeats and --along must be >= 1")
    args.out.mkdir(parents=True, exist_ok=True)
    times: dict[tuple[str, str], list[float]] = {}
    runs = [
        (round_, name, effects) for round_ in range(args.repeats) for name in SCENES for effects in VARIANTS
    ]
    with open(args.out / "conduction_cost.csv", "a", newline="") as table:
        writer = csv.writer(table)
        for round_, name, effects in tqdm(runs, desc="conduction cost", unit="run"):
            scene = scene_of(name, effects, args.steps, args.along)
            case = args.out / "cases" / f"{name}-{effects.replace('+', '-')}"
            run_scene(scene, case, overwrite=True)
            seconds = seconds_per_step(case / "log.twoPhaseEulerFoam", args.skip)
            times.setdefault((name, effects), []).append(seconds)
            writer.writerow([round_, name, effects, args.along, args.steps, f"{seconds:.6g}"])
    worst = 0.0
    for name in SCENES:
        local, conducting = (statistics.median(times[(name, effects)]) for effects in VARIANTS)
        worst = max(worst, conducting / local)
        print(
            f"{name:<6} local {local * 1e3:8.2f} ms/step  conduction {conducting * 1e3:8.2f} ms/step  "
            f"ratio {conducting / local:.3f} (target <= {TARGET})"
        )
    return 0 if worst <= TARGET else 1


if __name__ == "__main__":
    raise SystemExit(main())
