"""One DEM point: inputs, LAMMPS runs, samples and averages kept together in one folder.

Folder contents: scene.toml (as given), point.json (what the point is: resuming needs the
same), in.prep + log.prep + prep.restart (the packing), in.shear + log.shear.NNN (one per
segment; the latest shear.NNN.restart is kept), progress.json (finished runs and their wall
times), samples.csv (every sample) and results.json (the averages).

Resuming: finished runs are listed in progress.json (written after LAMMPS exits cleanly), so
an interrupted point restarts from the last segment's restart file; `rerun` starts over.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from .averaging import after, as_dict, averages, drift, read_thermo, samples_from_rows
from .contact import Contact, contact
from .lammps_input import PREP_INPUT, PREP_RESTART, SHEAR_INPUT, Schedule, schedule, write_inputs
from .runner import run_lammps
from .scene import DemScene

POINT_FILE = "point.json"
PROGRESS_FILE = "progress.json"
RESULTS_FILE = "results.json"
SAMPLES_FILE = "samples.csv"
RUN_FILES = ("in.*", "log.*", "*.restart", PROGRESS_FILE, RESULTS_FILE, SAMPLES_FILE, "scene.toml")


def _write_json(path: Path, data: Any) -> None:
    """Write JSON atomically (a crash leaves the old file or the new one)."""
    temporary = path.with_suffix(".tmp")
    temporary.write_text(json.dumps(data, indent=2) + "\n")
    os.replace(temporary, path)


def _read_json(path: Path) -> Any:
    """A JSON file, or None if missing."""
    return json.loads(path.read_text()) if path.is_file() else None


def describe(dem_scene: DemScene) -> tuple[dict[str, Any], Contact, Schedule]:
    """What the point is (point.json), its contact and its schedule."""
    scene, dem = dem_scene.scene, dem_scene.dem
    material = scene.material
    spring = contact(dem_scene.kappa_star, material.e, material.mu)
    plan = schedule(scene.flow.phi, spring, dem)
    identity = {
        "phi": scene.flow.phi,
        "kappa_star": dem_scene.kappa_star,
        "e": material.e,
        "mu": material.mu,
        "dem": asdict(dem),
        "contact": asdict(spring),
        "schedule": asdict(plan),
    }
    return identity, spring, plan


def segment_log(index: int) -> str:
    """The log of shear segment `index` (1-based)."""
    return f"log.shear.{index:03d}"


def segment_restart(index: int) -> str:
    """The restart file a segment writes (0: the packing)."""
    return PREP_RESTART if index == 0 else f"shear.{index:03d}.restart"


def clean(folder: Path) -> None:
    """Remove what a DEM run wrote in folder (for a clean rerun)."""
    for pattern in (*RUN_FILES, POINT_FILE):
        for path in folder.glob(pattern):
            path.unlink()


def prepare(dem_scene: DemScene, folder: Path, rerun: bool = False) -> tuple[dict, Contact, Schedule]:
    """Create or reopen the folder of a point; refuse to mix two different points."""
    folder.mkdir(parents=True, exist_ok=True)
    identity, spring, plan = describe(dem_scene)
    existing = _read_json(folder / POINT_FILE)
    if rerun:
        clean(folder)
    elif existing is not None and existing != identity:
        changed = sorted(key for key in identity if existing.get(key) != identity[key])
        raise ValueError(
            f"{folder} holds a DEM point with other settings ({', '.join(changed)} differ); "
            "give another folder or --rerun to start it over"
        )
    _write_json(folder / POINT_FILE, identity)
    (folder / "scene.toml").write_text(dem_scene.text)
    write_inputs(folder, dem_scene.scene.flow.phi, spring, dem_scene.dem, plan)
    return identity, spring, plan


def run_point(dem_scene: DemScene, folder: Path, rerun: bool = False, progress: bool = True) -> dict:
    """Run (or resume) the point's LAMMPS runs, then average; return results.json's content."""
    folder = Path(folder)
    _, _, plan = prepare(dem_scene, folder, rerun)
    state = _read_json(folder / PROGRESS_FILE) or {"prep_seconds": None, "segment_seconds": []}
    ranks = dem_scene.dem.ranks
    if state["prep_seconds"] is None:
        state["prep_seconds"] = run_lammps(folder, PREP_INPUT, "log.prep", ranks=ranks)
        _write_json(folder / PROGRESS_FILE, state)
    total = plan.segments * plan.segment_steps
    done = len(state["segment_seconds"])
    bar = tqdm(
        total=total,
        initial=done * plan.segment_steps,
        desc=folder.name,
        unit="step",
        disable=not progress,
        leave=False,
    )
    try:
        for index in range(done + 1, plan.segments + 1):
            first = (index - 1) * plan.segment_steps
            variables = {
                "restart_in": segment_restart(index - 1),
                "restart_out": segment_restart(index),
                "steps": str(plan.segment_steps),
            }
            seconds = run_lammps(
                folder,
                SHEAR_INPUT,
                segment_log(index),
                variables,
                ranks,
                (first, first + plan.segment_steps),
                bar,
            )
            state["segment_seconds"].append(seconds)
            _write_json(folder / PROGRESS_FILE, state)
            if index > 1:  # the latest restart suffices to resume
                (folder / segment_restart(index - 1)).unlink(missing_ok=True)
    finally:
        bar.close()
    results = average_point(folder, dem_scene, plan, state)
    _write_json(folder / RESULTS_FILE, results)
    return results


def collect_samples(folder: Path, plan: Schedule, segments: int):
    """Every complete sample of the finished segments, in order."""
    rows = [
        read_thermo(folder / segment_log(i), (i - 1) * plan.segment_steps) for i in range(1, segments + 1)
    ]
    return samples_from_rows(np.vstack(rows), plan.time_step)


def average_point(folder: Path, dem_scene: DemScene, plan: Schedule, state: dict) -> dict:
    """Averages after the transient, error bars, drift, overlaps and costs of a finished point."""
    dem, scene = dem_scene.dem, dem_scene.scene
    samples = collect_samples(folder, plan, len(state["segment_seconds"]))
    _write_samples(folder / SAMPLES_FILE, samples)
    steady = after(samples, dem.transient_strain)
    means = averages(steady, dem.block_strain)
    unit_stress = scene.material.rho_p * scene.material.sigma**2 * scene.flow.shear_rate**2
    wall = state["prep_seconds"] + sum(state["segment_seconds"])
    return {
        "phi": scene.flow.phi,
        "kappa_star": dem_scene.kappa_star,
        "e": scene.material.e,
        "mu": scene.material.mu,
        "particles": dem.particles,
        "time_step": plan.time_step,
        "strain_averaged": float(steady.strain[-1] - steady.strain[0] + plan.sample_steps * plan.time_step),
        "transient_strain": dem.transient_strain,
        "samples": int(steady.strain.size),
        "means": as_dict(means),
        "drift_in_error_bars": drift(steady, dem.block_strain),
        "max_overlap": float(1.0 - steady.min_distance.min()),
        "pressure_Pa": means["p_star"].value * unit_stress,
        "shear_stress_Pa": means["s_star"].value * unit_stress,
        "temperature_m2_s2": means["T_star"].value * (scene.material.sigma * scene.flow.shear_rate) ** 2,
        "wall_seconds": wall,
        "steps": plan.segments * plan.segment_steps,
        "ranks": dem.ranks,
    }


def _write_samples(path: Path, samples) -> None:
    """samples.csv: strain, p*, s*, T*, Z, min distance of every sample."""
    table = np.column_stack(
        [
            samples.strain,
            samples.p_star,
            samples.s_star,
            samples.T_star,
            samples.coordination,
            samples.min_distance,
        ]
    )
    np.savetxt(
        path,
        table,
        delimiter=",",
        header="strain,p_star,s_star,T_star,coordination,min_distance",
        comments="",
    )


def read_results(folder: Path) -> dict | None:
    """results.json of a finished point, or None."""
    return _read_json(Path(folder) / RESULTS_FILE)
