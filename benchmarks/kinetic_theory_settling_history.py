#!/usr/bin/env python3
"""Debian's kineticTheory + JohnsonJacksonSchaeffer on the glass settling column, written every 0.05 s.

The column, settings and stock model of `settling_vs_kinetic_theory.py` (hard case
`glass_settling_column`, Δt = 1e-4 s, the stock PIMPLE), run longer and with each form of the gas's
energy, to show whether its bed comes to rest: per written time, the largest α, the bed's cells
(α > 0.3), its fastest particle speed and α at the bottom.

    nice -n 5 .venv/bin/python benchmarks/kinetic_theory_settling_history.py [--end-time 1.0]
"""

from __future__ import annotations

import argparse
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
from settling_vs_kinetic_theory import SCENE, particle_fields, run_variant

from compliant_spheres.openfoam.read import time_folders
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.schema import GAS_ENERGIES

BED_ALPHA = 0.3


def history(case: Path) -> list[str]:
    """One markdown row per written time: max α, bed cells, max |U| in the bed, α at the bottom."""
    rows = []
    for time in time_folders(case):
        fields = particle_fields(case, time)
        bed = fields.alpha > BED_ALPHA
        speed = float(np.abs(fields.U[:, bed]).max()) if bed.any() else 0.0
        rows.append(
            f"| {time} | {fields.alpha.max():.4f} | {int(bed.sum())} | {speed:.3g} | {fields.alpha[0]:.4f} |"
        )
    return rows


def main(argv: list[str] | None = None) -> int:
    """Run the stock model with each gas energy and print its history."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--end-time", type=float, default=1.0, help="simulated time, s (default 1.0)")
    args = parser.parse_args(argv)
    if not args.end_time > 0:
        raise SystemExit(f"--end-time = {args.end_time} is out of range; admissible: > 0")
    column = load_scene(SCENE)
    numerics = replace(column.numerics, end_time=args.end_time, write_interval=0.05, outer_correctors=None)
    with tempfile.TemporaryDirectory() as folder:
        for energy in GAS_ENERGIES:
            scene = replace(column, numerics=numerics, fluid=replace(column.fluid, energy=energy))
            row = run_variant(f"kineticTheory_{energy}", scene, Path(folder), kinetic=True)
            print(f"\n{energy}: wall {row['wall_s']:.0f} s, volume {row['volume_error']:.2g}")
            print("| t [s] | max α | bed cells | max |U| in the bed [m/s] | α bottom |")
            print("|---|---|---|---|---|")
            print("\n".join(history(Path(folder) / f"kineticTheory_{energy}")))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
