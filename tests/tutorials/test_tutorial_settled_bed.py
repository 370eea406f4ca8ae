"""tutorials/settledBed, shortened, and hard case (2) of issue 5: the same settling column.

The tutorial's Allrun runs on a copy whose case is regenerated from tests/hard_cases/
settling_column.toml — the tutorial's scene with a 30 mm column, 30 cells and 0.3 s instead of
50 mm, 50 cells and 0.5 s. Asserted: `settled-bed` passes (φ(y) in the bed within 2e-3 of the
reference's static elastic bed, its slope within 15 %, the bed top within two cells, the particle
volume conserved) and the hard-case conditions (finite fields, T ≥ 0, 0 ≤ α ≤ alphaMax, the
log's counts: jammed cells and ν-capped cells in the bed, no rigid limiting).
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import alpha_max, field_problems, log_counts
from compliant_spheres.harness.pipeline import prepare_case
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.kinds.settling_column.case import hydrostatic_profile

HARD_CASES = Path(__file__).resolve().parents[1] / "hard_cases"  # the scenes of issue 5

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "settledBed"
SHORTENED = HARD_CASES / "settling_column.toml"


def test_shortened_scene_is_the_tutorials() -> None:
    """The test's column is the tutorial's in every respect but its height, cells and duration."""
    tutorial, short = load_scene(TUTORIAL / "scene.toml"), load_scene(SHORTENED)
    assert (short.material, short.model, short.fluid, short.numerics.delta_t) == (
        tutorial.material,
        tutorial.model,
        tutorial.fluid,
        tutorial.numerics.delta_t,
    )
    assert short.flow.phi0 == tutorial.flow.phi0 and short.flow.g == tutorial.flow.g
    cell = tutorial.flow.height / tutorial.mesh.cells_across
    assert short.flow.height / short.mesh.cells_across == pytest.approx(cell)


def test_committed_case_is_the_generated_one(tmp_path: Path) -> None:
    """tutorials/settledBed/case is what `generate scene.toml` writes (no hand edits)."""
    generated = prepare_case(load_scene(TUTORIAL / "scene.toml"), tmp_path / "case")
    for path in generated.rglob("*"):
        if path.is_file():
            committed = TUTORIAL / "case" / path.relative_to(generated)
            assert committed.is_file(), committed
            assert committed.read_text() == path.read_text(), committed


def test_reference_bed_is_the_elastic_hydrostatic_solution() -> None:
    """The reference's static bed: p = (π/8)E(φ − φc) at rest and dp/dy = −(ρp − ρ_air) φ g."""
    scene = load_scene(TUTORIAL / "scene.toml")
    y = np.linspace(0.0, 0.02, 41)
    bed = hydrostatic_profile(scene, y)
    model = scene.reference()
    elastic = np.pi / 8 * model.youngs_modulus * (bed.phi - model.phic)
    np.testing.assert_allclose(bed.p, elastic, rtol=1e-6, atol=1e-9)
    weight = (scene.material.rho_p - 1.1587) * 9.81  # ρ_air of air at 1e5 Pa, 300 K
    slope = np.gradient(bed.p, y)
    np.testing.assert_allclose(slope[1:-1], -weight * bed.phi[1:-1], rtol=2e-3)
    assert 0.025 < bed.bed_top < 0.0255  # 0.3 × 50 mm of particles at φ ≈ 0.596


def test_settled_bed_allrun_shortened(tmp_path: Path, project_root: Path, foam_env: dict) -> None:
    """Allrun on the shortened column: the check passes, the plot is drawn, the hard-case conditions hold."""
    tutorial = tmp_path / "settledBed"
    shutil.copytree(TUTORIAL, tutorial)
    shutil.rmtree(tutorial / "case")
    scene = load_scene(SHORTENED)
    prepare_case(scene, tutorial / "case")
    env = {**os.environ, "COMPLIANT_SPHERES_DIR": str(project_root)}
    done = subprocess.run(
        ["bash", str(tutorial / "Allrun")], capture_output=True, text=True, env=env, timeout=600
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "PASS" in done.stdout and (tutorial / "case" / "settled_bed.png").stat().st_size > 10000

    case = tutorial / "case"
    comparison = check_case(case)
    assert comparison.passed, comparison.table()
    assert comparison.fields.time == "0.3"
    assert comparison.max_phi_error <= 2e-3 and comparison.slope_error <= 0.15
    assert comparison.fields.alpha[0] > comparison.scene.reference().phic + 0.008  # compacted, loaded

    assert not field_problems(comparison.fields, alpha_max(scene)), field_problems(comparison.fields, 0.65)
    counts = log_counts((case / "log.twoPhaseEulerFoam").read_text())
    assert len(counts) == 3001
    final = counts[-1]
    bed_cells = int(np.count_nonzero(comparison.reference.phi > 0))
    assert final["rigidLimited"] == 0 and final["rcpLimited"] == 0
    assert abs(final["jammed"] - bed_cells) <= 2, (final, bed_cells)  # the bed is jammed
    assert 1 <= final["nuCapped"] <= final["jammed"]  # the resting bed is ν-capped
    assert max(step["jammed"] for step in counts[:100]) == 0  # it started as a suspension

    assert subprocess.run(["bash", str(tutorial / "Allclean")]).returncode == 0
    assert not (case / "constant" / "polyMesh").exists() and not (case / "0.3").exists()
