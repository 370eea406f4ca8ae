"""Issue 33, part 4: the `compliant` network onset in the CFD. Homogeneous shear (κ* = 1e5) at φ = 0.580,
in the onset's band just below φc = 0.5819, with the preset `calibratedOnset`: every cell at the
reference of its own preset, whose pressure the onset raises 1.66× above `calibrated`'s (the DEM's p*
is 223.4 there: docs/dem.md "Validation on fresh DEM")."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import run_hard_case
from compliant_spheres.model.rheology import Closures, dimensionless_model
from compliant_spheres.scenes import load_scene


def test_the_compliant_onset_holds_homogeneous_shear_at_its_reference(
    project_root: Path, tmp_path: Path, foam_env: dict
) -> None:
    """0.1 s of shear: uniform, every cell at the `calibratedOnset` reference (measured 2.2e-10), and
    that reference's p is the onset's, not the sharp network's."""
    text = (project_root / "tutorials" / "homogeneousShear" / "scene.toml").read_text()
    text = text.replace("phi = 0.60 ", "phi = 0.58 ").replace("end_time = 0.005", "end_time = 0.1")
    text = text.replace('effects = "all"\n', 'effects = "all"\nclosures = "calibratedOnset"\n')
    path = tmp_path / "onset.toml"
    path.write_text(text)
    scene = load_scene(path)
    assert scene.flow.phi == 0.58 and scene.kappa_star == pytest.approx(1e5)
    outcome = run_hard_case(scene, tmp_path / "case")
    assert outcome.end_time_reached and not outcome.problems, "\n".join(outcome.problems)
    assert "networkOnset compliant" in (tmp_path / "case" / "log.twoPhaseEulerFoam").read_text()
    report = check_case(tmp_path / "case")
    assert report.passed, report.table()
    assert np.ptp(outcome.fields.alpha) < 1e-9
    # the state the cells were checked against: the onset's pressure, 1.66× the sharp network's
    pressures = [
        dimensionless_model(1e5, 0.7, 0.5, closures=Closures.of_preset(name))
        .evaluate(np.array([0.58]), 1.0)
        .p[0]
        for name in ("calibrated", "calibratedOnset")
    ]
    assert pressures[1] / pressures[0] == pytest.approx(1.659, abs=0.005)
