"""Issue 35: the adaptive time step (`[numerics] max_courant`) with the real Debian solver. The glass
settling column at glass's own E (63 GPa) with an adaptive step: the bed at rest on glass's static
bed, written times exact, the step bounded by maxCo and maxDeltaT, fewer steps than the fixed step;
and an interrupted adaptive run resumes from its latest time with the step it had."""

from __future__ import annotations

import re
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import run_hard_case
from compliant_spheres.openfoam.read import cell_count, fields_complete, time_folders
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.scene_file import scene_to_toml

HARD_CASES = Path(__file__).resolve().parents[1] / "hard_cases"
STEP = re.compile(r"^deltaT = (\S+)$", re.M)
COURANT = re.compile(r"^Courant Number mean: \S+ max: (\S+)$", re.M)
RELATIVE_COURANT = re.compile(r"^Max Ur Courant Number = (\S+)$", re.M)


def adaptive_glass_column(end_time: float = 0.3, write_interval: float = 0.05):
    """The glass column (hard case) with 3 outer correctors and an adaptive step (maxCo 0.5, ≤ 1e-3 s)."""
    scene = load_scene(HARD_CASES / "glass_settling_column.toml")
    numerics = replace(
        scene.numerics,
        outer_correctors=3,
        max_courant=0.5,
        max_delta_t=1e-3,
        end_time=end_time,
        write_interval=write_interval,
    )
    return replace(scene, name="adaptive_glass_column", numerics=numerics)


def test_adaptive_glass_column_comes_to_rest_on_its_static_bed(tmp_path: Path, foam_env: dict) -> None:
    """maxCo 0.5: the bed at rest on glass's static bed (φ within 1e-4, the kind's check), the particle
    volume kept to 1e-7, every written time hit exactly, the Courant numbers held at maxCo (within the
    1.2 a step the step may grow by) and its Δt at most maxDeltaT (stretched by at most a step per written
    interval to land on it), and fewer than half the steps of 1e-4 s."""
    scene = adaptive_glass_column()
    case = tmp_path / "adaptive"
    outcome = run_hard_case(scene, case)
    assert outcome.end_time_reached and not outcome.problems, "\n".join(outcome.problems)
    report = check_case(case)
    assert report.passed, report.table()
    assert report.max_phi_error < 1e-4 and abs(report.volume_error) < 1e-7
    bed = outcome.fields.alpha >= 0.5 * scene.reference().phic
    assert np.abs(outcome.fields.U[:, bed]).max() < 0.01
    assert time_folders(case) == ["0.05", "0.1", "0.15", "0.2", "0.25", "0.3"]
    log = (case / "log.twoPhaseEulerFoam").read_text()
    steps = np.array([float(s) for s in STEP.findall(log)])
    courant = np.maximum(
        [float(c) for c in COURANT.findall(log)], [float(c) for c in RELATIVE_COURANT.findall(log)]
    )
    # adjustableRunTime stretches a step by at most one step per written interval to land on it
    assert steps.max() <= 1e-3 * (1 + 1e-3 / 0.05) and np.unique(steps).size > 10
    # the Courant numbers a step prints are those of the step before at its Δt, which setDeltaT.H then
    # shrinks at once (and grows by at most 1.2 a step)
    assert 0.45 < courant[5:].max() <= 0.5 * 1.2
    assert steps.size < 0.5 * scene.numerics.end_time / 1e-4


def test_interrupted_adaptive_run_resumes_with_its_step(tmp_path: Path, foam_env: dict) -> None:
    """SIGINT after two written times, then `run --resume`: it carries on from the latest complete time
    with the step that time recorded (not the scene's first step), ends at end_time and passes."""
    scene = adaptive_glass_column(end_time=0.3, write_interval=0.02)
    path, case = tmp_path / "scene.toml", tmp_path / "case"
    path.write_text(scene_to_toml(scene))
    command = [sys.executable, "-m", "compliant_spheres", "run", str(path), "--case", str(case)]
    command.append("--no-progress")
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and (not case.exists() or len(time_folders(case)) < 3):
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130, stderr
    # the latest time the interrupt left whole (under load SIGINT can land while a time is written:
    # the resume sets such a time aside and starts from the one before)
    wanted = sorted(p.name for p in (case / "0").iterdir() if p.is_file())
    cells = cell_count(case)
    written = [
        t
        for t in time_folders(case)
        if (case / t / "uniform" / "time").is_file() and fields_complete(case / t, wanted, cells) is None
    ]
    latest = max(written, key=float)
    clock = (case / latest / "uniform" / "time").read_text()
    recorded = float(re.search(r"^deltaT\s+(\S+);", clock, re.M)[1])
    assert recorded != pytest.approx(scene.numerics.delta_t, rel=1e-6)  # the step had adapted
    resumed = subprocess.run([*command, "--resume"], capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0, resumed.stdout + resumed.stderr
    assert check_case(case).passed
    log = (case / "log.twoPhaseEulerFoam").read_text()
    first_time = float(log.split("\nTime = ", 1)[1].split()[0])
    assert first_time > float(latest)  # carried on, did not restart
    assert float(STEP.findall(log)[0]) == pytest.approx(first_time - float(latest), rel=1e-6)
    assert first_time - float(latest) > 1.5 * scene.numerics.delta_t  # with the adapted step
    assert max(time_folders(case), key=float) == "0.3"


def test_fluidised_bed_case_takes_the_adaptive_step(tmp_path: Path, project_root: Path) -> None:
    """The fluidisedBed kind (Debian's example's own controlDict) writes the scene's adaptive step too."""
    from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

    from compliant_spheres.harness.pipeline import prepare_case

    scene = load_scene(project_root / "tutorials" / "fluidisedBed" / "scene.toml")
    adaptive = replace(scene, numerics=replace(scene.numerics, max_courant=0.5, max_delta_t=4e-4))
    case = prepare_case(adaptive, tmp_path / "bed")
    controls = ParsedParameterFile(str(case / "system" / "controlDict"))
    assert (controls["adjustTimeStep"], controls["maxCo"], controls["maxDeltaT"]) == ("yes", 0.5, 4e-4)
    assert controls["writeControl"] == "adjustableRunTime" and controls["deltaT"] == scene.numerics.delta_t
    fixed = ParsedParameterFile(str(prepare_case(scene, tmp_path / "fixed") / "system" / "controlDict"))
    assert fixed["adjustTimeStep"] in ("no", False) and fixed["writeControl"] == "runTime"


def test_fluidised_bed_case_follows_the_scenes_numerics_and_decomposition(
    tmp_path: Path, project_root: Path
) -> None:
    """The fluidisedBed kind edits Debian's example's own fvSolution and decomposeParDict with the
    scene's `[numerics] momentum = "face"` (faceMomentum yes) and `[parallel] method` and the mesh's
    split; without them the example's PIMPLE stays as Debian ships it."""
    from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

    from compliant_spheres.harness.pipeline import prepare_case

    scene = load_scene(project_root / "tutorials" / "fluidisedBed" / "scene.toml")
    changed = replace(
        scene,
        numerics=replace(scene.numerics, momentum="face"),
        parallel=replace(scene.parallel, ranks=2, method="hierarchical"),
    )
    case = prepare_case(changed, tmp_path / "bed")
    pimple = ParsedParameterFile(str(case / "system" / "fvSolution"))["PIMPLE"]
    assert pimple["faceMomentum"] in ("yes", True)
    split = ParsedParameterFile(str(case / "system" / "decomposeParDict"))
    assert (split["method"], split["numberOfSubdomains"], split["coeffs"]["order"]) == (
        "hierarchical",
        2,
        "xyz",
    )
    assert str(split["coeffs"]["n"]).split() == ["(1", "2", "1)"]  # 30 × 200 cells: cut along the height
    stock = ParsedParameterFile(str(prepare_case(scene, tmp_path / "stock") / "system" / "fvSolution"))
    assert "faceMomentum" not in stock["PIMPLE"]
