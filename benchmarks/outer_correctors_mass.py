#!/usr/bin/env python3
"""The glass settling column at glass's own stiffness by outer-corrector count and MPI ranks: the
bed against glass's static elastic bed, the particle volume kept, and the CPU it took.

The hard case `glass_settling_column` (30 mm, 1 mm cells, E = 63 GPa, Δt = 1e-4 s, 0.3 s) with
`[numerics] outer_correctors` and `[parallel] ranks` replaced, run by the harness as the hard
cases are (`run_hard_case`) and checked by its kind (`check_case`). The runs follow one another.

    nice -n 5 .venv/bin/python benchmarks/outer_correctors_mass.py [--outer 3 4 6 8] [--ranks 1 2]

Prints the markdown table of docs/hard-cases.md section 5a ("The α solver").
"""

from __future__ import annotations

import argparse
import tempfile
from dataclasses import replace
from pathlib import Path

from solver_log import execution_times
from tqdm import tqdm

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import run_hard_case
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.schema import Scene

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "tests" / "hard_cases" / "glass_settling_column.toml"


def variant(outer: int, ranks: int) -> Scene:
    """The hard case with `outer` outer correctors on `ranks` ranks."""
    scene = load_scene(SCENE)
    numerics = replace(scene.numerics, outer_correctors=outer)
    return replace(scene, numerics=numerics, parallel=replace(scene.parallel, ranks=ranks))


def cpu_seconds(case: Path) -> float:
    """The solver's last ExecutionTime (CPU of rank 0)."""
    return float(execution_times(case / "log.twoPhaseEulerFoam")[-1])


def row(outer: int, ranks: int, case: Path) -> str:
    """Run one variant; its table row."""
    scene = variant(outer, ranks)
    outcome = run_hard_case(scene, case)
    if outcome.problems or not outcome.end_time_reached:
        return f"| {outer} | {ranks} | failed: {'; '.join(outcome.problems)[:120]} | – | – |"
    report = check_case(case)
    volume = outcome.fields.alpha.sum() / (scene.flow.phi0 * scene.mesh.cells_across) - 1
    return f"| {outer} | {ranks} | {report.max_phi_error:.1e} | {volume:+.1e} | {cpu_seconds(case):.0f} s |"


def main(argv: list[str] | None = None) -> int:
    """Run the variants and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--outer", type=int, nargs="+", default=[3, 4, 6, 8], help="outer correctors")
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2], help="MPI ranks")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    for value in args.outer:
        if not 1 <= value <= 50:
            parser.error(f"--outer {value} is out of range; admissible: 1..50")
    for value in args.ranks:
        if not 1 <= value <= 30:
            parser.error(f"--ranks {value} is out of range; admissible: 1..30 (cells across)")
    pairs = [(outer, ranks) for outer in args.outer for ranks in args.ranks]
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for outer, ranks in tqdm(pairs, desc="glass column", unit="run", disable=args.no_progress):
            rows.append(row(outer, ranks, Path(folder) / f"outer{outer}_ranks{ranks}"))
    print("| outer correctors | ranks | max |φ − φ_static| | volume change | CPU |")
    print("|---|---|---|---|---|")
    print("\n".join(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
