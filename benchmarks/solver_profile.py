#!/usr/bin/env python3
"""Where a twoPhaseEulerFoam step's work goes: instructions per step of each particle model (callgrind).

Timings on a shared 2-core machine are noisy; instruction counts are not. For Debian's
`kineticTheory` (equilibrium on) and for `compliantSpheres` (effects `--effects`) on the same
fluidisedBed case, valgrind's callgrind counts the instructions of the whole solver and of the
particle model's own entry points (correct, divDevRhoReff, pPrime, pPrimef: inclusive counts,
which do not call each other). Each model runs twice, `--short` and `--long` steps; the
difference divided by the extra steps is the per-step count, free of the start-up. With `--closures`,
compliantSpheres also runs with each named closure preset (issue 33: `calibratedOnset` per step
against the default closures, a load-independent count where timings scatter by ±15 % here).

Usage: nice -n 10 .venv/bin/python benchmarks/solver_profile.py [--short 2] [--long 6]
       [--closures calibrated,calibratedOnset] [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import re
import subprocess
from pathlib import Path

from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from compliant_spheres.openfoam.run import run_step
from compliant_spheres.scenes.kinds.fluidised_bed.case import prepare_fluidised_bed

DELTA_T = 2e-4  # s, the example's
PRESETS = ("default", "calibrated", "calibratedOnset")
CLASSES = {"kineticTheory": "kineticTheoryModel", "compliantSpheres": "compliantSpheresModel"}
ENTRY_POINTS = ("correct()", "divDevRhoReff(", "pPrime()", "pPrimef()")
LINE = re.compile(r"^\s*([0-9,]+) \([ 0-9.]+%\)\s+\S*?:(.*)$")


def instruction_counts(profile: Path, class_name: str) -> dict[str, int]:
    """Total instructions and the inclusive count of each of the model class's entry points."""
    text = subprocess.run(
        ["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(profile)],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    counts = {"total": 0, **{entry: 0 for entry in ENTRY_POINTS}}
    for line in text.splitlines():
        if "PROGRAM TOTALS" in line:
            counts["total"] = int(line.split()[0].replace(",", ""))
        match = LINE.match(line)
        if not match or f"RASModels::{class_name}::" not in match.group(2):
            continue
        member = match.group(2).split(f"{class_name}::", 1)[1]
        for entry in ENTRY_POINTS:
            if member.startswith(entry):
                counts[entry] += int(match.group(1).replace(",", ""))
    return counts


def profile_run(case: Path, steps: int) -> Path:
    """Run the solver under callgrind for `steps` steps; return the profile file."""
    control = ParsedParameterFile(str(case / "system" / "controlDict"))
    control["endTime"] = steps * DELTA_T
    control["writeInterval"] = 1.0  # write nothing but the end
    control.writeFile()
    profile = (case / f"callgrind.{steps}").resolve()  # valgrind runs in the case folder
    command = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={profile}", "twoPhaseEulerFoam"]
    run_step(case, command, f"callgrind.{steps}")
    return profile


def per_step(
    model: str, effects: str, short: int, long: int, out: Path, closures: str = ""
) -> dict[str, float]:
    """Instructions per step (total and the model's entry points) from a short and a long run, with
    compliantSpheres' closure preset `closures` if given."""
    coefficients = {"closures": closures} if closures else None
    folder = out / (f"{model}_{closures}" if closures else model)
    case = prepare_fluidised_bed(folder, model, effects, coefficients=coefficients)
    run_step(case, ["blockMesh"], "blockMesh")
    run_step(case, ["setFields"], "setFields")
    counts = [instruction_counts(profile_run(case, steps), CLASSES[model]) for steps in (short, long)]
    return {key: (counts[1][key] - counts[0][key]) / (long - short) for key in counts[0]}


def main() -> None:
    """Profile both models, print instructions per step, the model's share and the ratio."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--short", type=int, default=2, help="steps of the short run (default 2)")
    parser.add_argument("--long", type=int, default=6, help="steps of the long run (default 6)")
    parser.add_argument("--effects", default="all", help="compliantSpheres effects (default all)")
    parser.add_argument(
        "--closures", default="", help="compliantSpheres closure presets to profile too, comma-separated"
    )
    parser.add_argument("--out", default="results/benchmarks/solver_profile", help="cases, profiles, CSV")
    args = parser.parse_args()
    if not 1 <= args.short < args.long:
        raise SystemExit(f"--short = {args.short}, --long = {args.long}: admissible 1 <= short < long")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    presets = [name.strip() for name in args.closures.split(",") if name.strip()]
    unknown = [name for name in presets if name not in PRESETS]
    if unknown:
        raise SystemExit(f"--closures {args.closures!r} is out of range; admissible: {', '.join(PRESETS)}")
    variants = [(model, "") for model in CLASSES] + [("compliantSpheres", name) for name in presets]
    rows = []
    for model, closures in variants:
        counts = per_step(model, args.effects, args.short, args.long, out, closures)
        own = sum(counts[entry] for entry in ENTRY_POINTS)
        rows.append(
            {
                "model": f"{model} {closures}".strip(),
                "instructions_per_step": f"{counts['total']:.4g}",
                "model_instructions_per_step": f"{own:.4g}",
                "model_share": f"{own / counts['total']:.4f}",
                **{f"{entry.rstrip('()')}_per_step": f"{counts[entry]:.4g}" for entry in ENTRY_POINTS},
            }
        )
    with open(out / "profile.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"fluidisedBed, 6000 cells, instructions per step (callgrind, steps {args.short}..{args.long})")
    print(f"{'model':34s} {'solver total':>13s} {'model own':>11s} {'share':>7s}")
    for row in rows:
        print(
            f"{row['model']:34s} {row['instructions_per_step']:>13s} "
            f"{row['model_instructions_per_step']:>11s} {float(row['model_share']):7.2%}"
        )
    ratio = float(rows[1]["instructions_per_step"]) / float(rows[0]["instructions_per_step"])
    print(f"compliantSpheres / kineticTheory, instructions per step: {ratio:.3f}")
    for row in rows[2:]:
        preset = float(row["instructions_per_step"]) / float(rows[1]["instructions_per_step"])
        print(f"{row['model']} / compliantSpheres (default closures), instructions per step: {preset:.4f}")
    print(f"CSV: {out / 'profile.csv'}")


if __name__ == "__main__":
    main()
