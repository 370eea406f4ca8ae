"""Issue 14: real grains in packed regions. A glass column (E = 63 GPa) settles to rest at the
planner's numerical stiffness and the elastic time step, with the real Debian solver."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import run_hard_case
from compliant_spheres.model.stiffness import elastic_wave_speed
from compliant_spheres.scenes import load_scene

HARD_CASES = Path(__file__).resolve().parent / "hard_cases"


def test_glass_column_settles_at_the_planned_stiffness(tmp_path: Path, foam_env: dict) -> None:
    """At rest (particle speeds < 1 cm/s), mass kept to 1e-6, 0 ≤ α ≤ alphaMax, finite, and the bed
    is the static elastic bed of the stiffness used; the time step is 100 times the glass's."""
    scene = load_scene(HARD_CASES / "glass_settling_column.toml")
    assert scene.model.material_youngs_modulus == 6.3e10 and scene.material.youngs_modulus < 1e-3 * 6.3e10
    cell = scene.flow.height / scene.mesh.cells_across
    glass_step = cell / elastic_wave_speed(6.3e10, scene.material.rho_p)
    wave = elastic_wave_speed(scene.material.young, scene.material.rho_p)
    assert scene.numerics.delta_t == pytest.approx(cell / wave, rel=0.01)  # elastic_courant = 1
    assert scene.numerics.delta_t > 100 * glass_step

    outcome = run_hard_case(scene, tmp_path / "glass")
    assert outcome.end_time_reached and not outcome.problems, "\n".join(outcome.problems)
    fields = outcome.fields
    assert fields.alpha.min() >= 0 and fields.alpha.max() <= 0.65
    bed = (
        fields.alpha >= 0.5 * scene.reference().phic
    )  # the bed, as its top is defined (settling_column.check)
    assert np.abs(fields.U[:, bed]).max() < 0.01  # at rest (above it, the last stragglers still fall)
    volume = fields.alpha.sum() * cell
    assert volume / (scene.flow.phi0 * scene.flow.height) - 1 == pytest.approx(0.0, abs=1e-6)
    report = check_case(tmp_path / "glass")
    assert report.passed, report.table()
    assert report.max_phi_error < 1e-3
