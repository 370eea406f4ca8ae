#!/usr/bin/env python3
"""What the compliant network onset moves in the CFD (issue 33, part 4), and what it costs per step.

The presets `default` (MODEL.md), `calibrated` and `calibratedOnset` (`calibrated` with the
`compliant` onset: docs/model-notes.md) on the scenes whose packed regions feel the onset, one
after the other in one invocation, each a real twoPhaseEulerFoam run:

- the glass settling column at glass's E (tests/hard_cases/glass_settling_column.toml, 63 GPa,
  Δt = 1e-4 s, 4 outer correctors) and at the planner's E (`stiffness = "plan"`, one elastic
  crossing time per step): the bed against its own preset's static elastic bed, its bottom φ;
- the collapse tutorial (tutorials/columnCollapse/scene.toml, glass at 63 GPa, a = 2): run-out,
  height and packing of the deposit;
- homogeneous shear (tutorials/homogeneousShear/scene.toml, κ* = 1e5) for 0.1 s at φ = 0.580, in
  the onset's band just below `calibrated`'s φc = 0.5819, and near random close packing at φ = 0.635
  and 0.639: the kind's exact check (every cell at its preset's reference) and the spread of α.

Each row carries the solver's CPU time and CPU per step (its ExecutionTime lines), so that the
presets' cost per solver step is side by side on the same case (issue 33: ≤ 1.02× the default).

Writes, in --out: onset_in_the_cfd.csv and .md. Runs kept in --out/points/ are reused unless --rerun.

Usage: nice -n 10 .venv/bin/python benchmarks/onset_in_the_cfd.py
       [--presets default,calibrated,calibratedOnset]
       [--scenes glassColumn,plannedColumn,collapse,shear0.580,shear0.635,shear0.639] [--rerun]
       [--out results/benchmarks/onset_in_the_cfd]
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import tomllib
from collections.abc import Callable
from pathlib import Path

import numpy as np
from solver_log import execution_times
from tqdm import tqdm

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.openfoam.read import read_fields, time_folders
from compliant_spheres.scenes import KindReport, scene_from_dict
from compliant_spheres.scenes.kinds.column_collapse.measure import read_history
from compliant_spheres.scenes.kinds.settling_column.check import compare_bed
from compliant_spheres.scenes.schema import Scene

ROOT = Path(__file__).resolve().parent.parent
PRESETS = ("default", "calibrated", "calibratedOnset")
GLASS_COLUMN = ROOT / "tests" / "hard_cases" / "glass_settling_column.toml"
COLLAPSE = ROOT / "tutorials" / "columnCollapse" / "scene.toml"
SHEAR = ROOT / "tutorials" / "homogeneousShear" / "scene.toml"
COLUMNS = (
    "scene",
    "preset",
    "youngs_modulus",
    "delta_t",
    "steps",
    "cpu_s",
    "cpu_per_step_ms",
    "passed",
    "bed_error",
    "phi_max",
    "phi_min",
    "runout",
    "height",
    "rest_s",
    "volume_error",
    "summary",
)


def planned_column(raw: dict) -> dict:
    """The glass column at the planner's E and its elastic time step (test_stiff_grains' other route)."""
    raw["model"]["stiffness"] = "plan"
    raw["numerics"]["elastic_courant"] = 1.0
    return raw


def shear_at(phi: float) -> Callable[[dict], dict]:
    """Homogeneous shear at φ held for 0.1 s (tests/openfoam/test_shear_near_rcp.py's runs)."""

    def edit(raw: dict) -> dict:
        raw["flow"]["phi"] = phi
        raw["numerics"]["end_time"] = 0.1
        return raw

    return edit


SCENES: dict[str, tuple[Path, Callable[[dict], dict]]] = {
    "glassColumn": (GLASS_COLUMN, lambda raw: raw),
    "plannedColumn": (GLASS_COLUMN, planned_column),
    "collapse": (COLLAPSE, lambda raw: raw),
    "shear0.580": (SHEAR, shear_at(0.58)),
    "shear0.635": (SHEAR, shear_at(0.635)),
    "shear0.639": (SHEAR, shear_at(0.639)),
}


def point_scene(name: str, preset: str) -> Scene:
    """The scene `name` with the closure preset, loaded as a user's would be."""
    path, edit = SCENES[name]
    raw = edit(tomllib.loads(path.read_text()))
    raw["scene"]["name"] = f"{name}_{preset}"
    raw["model"]["closures"] = preset
    return scene_from_dict(raw)


def measure(case: Path, scene: Scene, check: KindReport | None) -> dict:
    """The kind's figures of one finished run: the bed, the deposit or the uniform state."""
    fields = read_fields(case, time_folders(case)[-1])
    row = {
        "passed": None if check is None else bool(check.passed),
        "summary": "" if check is None else check.summary(),
        "phi_max": float(fields.alpha.max()),
        "phi_min": float(fields.alpha.min()),
    }
    if scene.kind == "settlingColumn":
        bed = compare_bed(case, scene, fields)
        row.update(bed_error=bed.max_phi_error, volume_error=abs(bed.volume_error))
    elif scene.kind == "columnCollapse":
        history = read_history(case, scene)
        runout, height = history.normalised()
        rest = history.time_to_rest
        deposit = fields.alpha[fields.alpha > 0.5 * scene.reference().phic]
        row.update(
            runout=runout,
            height=height,
            rest_s=math.nan if rest is None else rest,
            volume_error=float(np.abs(history.volume_errors).max()),
            phi_min=float(deposit.min()),
        )
    return row


def unsoftened(scene: Scene) -> bool:
    """A planned scene whose planner kept E within a factor 2 of the grains' own: the run would be
    the glass-E run at an elastic step hundreds of times smaller (the planner's `calibrated` closures:
    s at equal p and u' moves by 1 % between 63 and 47 GPa already), so it is not run."""
    own = scene.model.material_youngs_modulus
    return own is not None and scene.material.young > 0.5 * own


def base_row(name: str, preset: str, scene: Scene, steps: int) -> dict:
    """A row's identity (scene, preset, E, Δt, steps), every figure NaN until measured."""
    row = {key: math.nan for key in COLUMNS}
    row.update(
        scene=name,
        preset=preset,
        youngs_modulus=scene.material.young,
        delta_t=scene.numerics.delta_t,
        steps=steps,
        passed=None,
        summary="",
    )
    return row


def skipped_row(name: str, preset: str, scene: Scene) -> dict:
    """The row of a planned point not run (unsoftened)."""
    row = base_row(name, preset, scene, 0)
    row["summary"] = f"not run: the planner keeps E = {scene.material.young:.3g} Pa (no softening)"
    return row


def run_point(name: str, preset: str, out: Path) -> dict:
    """Run and measure one (scene, preset); the row is kept in out/points/."""
    scene = point_scene(name, preset)
    if unsoftened(scene):
        return skipped_row(name, preset, scene)
    case = out / "cases" / scene.name
    outcome = run_scene(scene, case, overwrite=True)
    check = outcome.check
    if check is None:
        check = check_case(case)
    cpu = execution_times(case / "log.twoPhaseEulerFoam")
    row = base_row(name, preset, scene, int(cpu.size))
    row.update(cpu_s=float(cpu[-1]), cpu_per_step_ms=1e3 * float(cpu[-1]) / max(cpu.size, 1))
    row.update(measure(case, scene, check))
    stored = out / "points" / f"{scene.name}.json"
    stored.parent.mkdir(parents=True, exist_ok=True)
    stored.write_text(json.dumps(row, indent=1))
    return row


def _num(value: float | None, spec: str) -> str:
    """A number formatted, or – for NaN/None."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    return format(value, spec)


def markdown(rows: list[dict]) -> str:
    """One table: every (scene, preset), and the per-step cost against the default's."""
    base = {r["scene"]: r["cpu_per_step_ms"] for r in rows if r["preset"] == "default"}
    lines = [
        "| scene | preset | E [Pa] | Δt [s] | steps | CPU [s] | ms/step | / default | check "
        "| bed max |φ − φ_static| | φ min, max | run-out | H∞/L | at rest [s] | volume |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        if not r["steps"]:
            lines.append(f"| {r['scene']} | {r['preset']} | {r['youngs_modulus']:.3g} | {r['summary']} |")
            continue
        ratio = r["cpu_per_step_ms"] / base[r["scene"]] if r["scene"] in base else math.nan
        verdict = "–" if r["passed"] is None else ("pass" if r["passed"] else "FAIL")
        lines.append(
            f"| {r['scene']} | {r['preset']} | {r['youngs_modulus']:.3g} | {r['delta_t']:.3g} | "
            f"{r['steps']} | "
            f"{r['cpu_s']:.1f} | {r['cpu_per_step_ms']:.2f} | {_num(ratio, '.3f')} | {verdict} | "
            f"{_num(r['bed_error'], '.2e')} | {r['phi_min']:.5f}, {r['phi_max']:.5f} | "
            f"{_num(r['runout'], '.3f')} | {_num(r['height'], '.3f')} | {_num(r['rest_s'], '.3f')} | "
            f"{_num(r['volume_error'], '.1e')} |"
        )
    return "\n".join(lines) + "\n"


def write_outputs(out: Path, rows: list[dict]) -> None:
    """CSV and markdown."""
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "onset_in_the_cfd.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows({key: row.get(key) for key in COLUMNS} for row in rows)
    (out / "onset_in_the_cfd.md").write_text(markdown(rows))


def study(scenes: list[str], presets: list[str], out: Path, rerun: bool) -> list[dict]:
    """Every (scene, preset), presets interleaved per scene; kept points reused unless rerun."""
    rows = []
    for name, preset in tqdm([(s, p) for s in scenes for p in presets], desc="onset in the CFD", unit="run"):
        stored = out / "points" / f"{name}_{preset}.json"
        rows.append(
            json.loads(stored.read_text()) if stored.is_file() and not rerun else run_point(name, preset, out)
        )
        write_outputs(out, rows)
    return rows


def parse_list(text: str, known: tuple[str, ...] | list[str], option: str) -> list[str]:
    """A comma-separated list of known names (ValueError naming the option otherwise)."""
    items = [item.strip() for item in text.split(",") if item.strip()]
    unknown = [item for item in items if item not in known]
    if unknown or not items:
        raise ValueError(f"{option} {text!r} is out of range; admissible: {', '.join(known)}")
    return items


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments, run the study, print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--presets", default=",".join(PRESETS), help=f"comma-separated, of {', '.join(PRESETS)}"
    )
    parser.add_argument("--scenes", default=",".join(SCENES), help=f"comma-separated, of {', '.join(SCENES)}")
    parser.add_argument("--rerun", action="store_true", help="rerun points kept from an earlier study")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "benchmarks" / "onset_in_the_cfd")
    args = parser.parse_args(argv)
    try:
        presets = parse_list(args.presets, PRESETS, "--presets")
        scenes = parse_list(args.scenes, list(SCENES), "--scenes")
    except ValueError as error:
        parser.error(str(error))
    print(markdown(study(scenes, presets, args.out, args.rerun)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
