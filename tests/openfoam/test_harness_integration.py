"""Real twoPhaseEulerFoam runs of homogeneous-shear scenes, checked against the reference."""

from __future__ import annotations

import csv
import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.openfoam.read import read_fields
from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.schema import Parallel

BASE = {
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5},
    "flow": {"wall_velocity": 0.1, "gap": 0.01},
    "model": {"nu_max": 1e6},
    "numerics": {"delta_t": 1e-4, "end_time": 0.005},
}
SCENES = {
    "collisional": {"material": {"kappa_star": 1e5}, "flow": {"phi": 0.52}},
    "jammed": {"material": {"kappa_star": 1e9}, "flow": {"phi": 0.61}},
    "rigid": {"model": {"effects": "pairDistribution+friction+correlation"}, "flow": {"phi": 0.56}},
}


def scene_of(kind: str, **extra: dict) -> object:
    """A scene from BASE with one kind's overrides."""
    raw = {section: dict(values) for section, values in BASE.items()}
    for section, values in {**SCENES[kind], **extra}.items():
        raw.setdefault(section, {}).update(values)
    return scene_from_dict({**raw, "scene": {"name": kind}})


@pytest.mark.parametrize("kind", list(SCENES))
def test_homogeneous_shear_matches_reference(kind: str, tmp_path: Path, foam_env: dict) -> None:
    """Every cell's T, p, s within 1e-4 of the reference; the velocity profile linear to 1e-4."""
    outcome = run_scene(scene_of(kind), tmp_path / kind)
    report = outcome.check
    assert report is not None and report.passed, report.table()
    errors = {e.quantity: e.max_error for e in report.errors}
    assert max(errors["T"], errors["p"], errors["s"], errors["U"]) <= 1e-4
    assert report.regime.startswith(
        {"collisional": "collisional", "jammed": "jammed", "rigid": "collisional"}[kind]
    )
    log = (tmp_path / kind / "log.twoPhaseEulerFoam").read_text()
    assert "Selecting RAS turbulence model compliantSpheres" in log


def test_parallel_run_equals_serial(tmp_path: Path, foam_env: dict) -> None:
    """2 MPI ranks give the serial fields to 1e-10 relative (over 10 steps).

    The ranks' linear solvers round differently, and the difference grows with the steps
    (T: 1.3e-11 after 2 steps, 5e-11 after 10, 1.2e-10 after 50), so 10 steps are run.
    """
    serial_scene = scene_of("jammed", numerics={"end_time": 0.001})
    parallel_scene = replace(serial_scene, parallel=Parallel(ranks=2))
    run_scene(serial_scene, tmp_path / "serial")
    run_scene(parallel_scene, tmp_path / "parallel")
    assert (tmp_path / "parallel" / "processor1").is_dir()
    serial, parallel = read_fields(tmp_path / "serial"), read_fields(tmp_path / "parallel")
    assert serial.time == parallel.time
    for name in ("alpha", "T", "p", "nut"):
        np.testing.assert_allclose(getattr(parallel, name), getattr(serial, name), rtol=1e-10, atol=0)
    # U relative to the wall speed (its y, z components are round-off around 0)
    np.testing.assert_allclose(parallel.U, serial.U, rtol=0, atol=1e-10 * serial_scene.flow.wall_velocity)


def sweep_command(out: Path) -> list[str]:
    """A five-point sweep, one run at a time (so that an interrupt lands between points)."""
    return [
        sys.executable,
        "-m",
        "compliant_spheres",
        "sweep",
        "--out",
        str(out),
        "--kappa",
        "1e3,1e7",
        "--phi",
        "0.5,0.6",
        "--rigid-phi",
        "0.55",
        "--workers",
        "1",
        "--no-progress",
    ]


def test_interrupted_sweep_resumes(tmp_path: Path, foam_env: dict) -> None:
    """SIGTERM mid-sweep keeps the finished points; the restart runs only the rest, each once."""
    out = tmp_path / "sweep"
    process = subprocess.Popen(sweep_command(out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and len(list(out.glob("points/*/outcome.json"))) < 2:
        time.sleep(0.05)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130, stderr
    first = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("points/*/outcome.json")}
    assert 2 <= len(first) < 5
    assert not (out / "sweep.csv").exists()
    done = subprocess.run(sweep_command(out), capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    after = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("points/*/outcome.json")}
    assert len(after) == 5
    assert all(after[name] == stamp for name, stamp in first.items())  # finished points not rerun
    with open(out / "sweep.csv", newline="") as handle:
        names = [row["name"] for row in csv.DictReader(handle)]
    assert sorted(names) == sorted(after) and len(set(names)) == 5
    assert "5/5 points within tolerance" in done.stdout


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (("flow", "phii", 0.5), "unknown key flow.phii"),
        (("material", "e", 1.5), "material.e = 1.5 is out of range; admissible: 0 < e < 1"),
        (("numerics", "delta_t", -1.0), "numerics.delta_t = -1.0 is out of range"),
        (("model", "effects", "contactNetwork"), "model.effects = 'contactNetwork'"),
        (("model", "radial", "Carnahan"), "model.radial = 'Carnahan'"),
        (("mesh", "cells_across", 2.5), "mesh.cells_across = 2.5 must be an integer"),
    ],
)
def test_bad_scene_fails_before_any_case_is_written(edit: tuple, message: str, tmp_path: Path) -> None:
    """A bad value or unknown key is named, and no case folder appears."""
    section, key, value = edit
    text = (
        "[scene]\nname = 'bad'\n[material]\nsigma = 1e-3\nrho_p = 2500.0\ne = 0.7\nmu = 0.5\n"
        "kappa_star = 1e5\n[flow]\nphi = 0.5\n[numerics]\n[mesh]\n[model]\n"
    )
    if key in ("e",):
        text = text.replace("e = 0.7", f"e = {value!r}")
    else:
        literal = f"'{value}'" if isinstance(value, str) else repr(value)
        text = text.replace(f"[{section}]\n", f"[{section}]\n{key} = {literal}\n", 1)
    scene = tmp_path / "bad.toml"
    scene.write_text(text)
    case = tmp_path / "case"
    done = subprocess.run(
        [sys.executable, "-m", "compliant_spheres", "run", str(scene), "--case", str(case)],
        capture_output=True,
        text=True,
    )
    assert done.returncode != 0 and message in done.stderr, done.stderr
    assert not case.exists()


def test_malformed_scene_file(tmp_path: Path) -> None:
    """Not TOML at all: the file and the parser's complaint are named."""
    scene = tmp_path / "broken.toml"
    scene.write_text("[material\nsigma = \n")
    done = subprocess.run(
        [sys.executable, "-m", "compliant_spheres", "run", str(scene)], capture_output=True, text=True
    )
    assert done.returncode != 0 and "broken.toml: not valid TOML" in done.stderr


def test_tutorial_allrun(tmp_path: Path, project_root: Path, foam_env: dict) -> None:
    """tutorials/homogeneousShear/Allrun on a copy of the committed case: mesh, solve, check passes."""
    tutorial = tmp_path / "homogeneousShear"
    shutil.copytree(project_root / "tutorials" / "homogeneousShear", tutorial)
    env = {**os.environ, "COMPLIANT_SPHERES_DIR": str(project_root)}
    done = subprocess.run(
        ["bash", str(tutorial / "Allrun")], capture_output=True, text=True, env=env, timeout=300
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "PASS" in done.stdout
    assert subprocess.run(["bash", str(tutorial / "Allclean")]).returncode == 0
    assert not (tutorial / "case" / "constant" / "polyMesh").exists()
