"""Issue 14: homogeneous shear near random close packing, held for 0.1 s.

With MODEL.md's correlation length the model's shear stress falls with φ above φ* = 0.622 at fixed
u' (tests/unit/test_shear_softening_near_rcp.py): the uniform state softens and the CFD bands. With
the `calibrated` closures (issue 17: the correlation length saturates at φc, `softenedJammingSaturated`) s
keeps rising with φ, and the same runs stay uniform at the reference's state in every cell.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import run_hard_case
from compliant_spheres.scenes import load_scene


def near_rcp_scene(project_root: Path, folder: Path, phi: float, closures: str):
    """The homogeneousShear tutorial (κ* = 1e5) at φ, for 0.1 s, with a closure preset."""
    text = (project_root / "tutorials" / "homogeneousShear" / "scene.toml").read_text()
    text = text.replace("phi = 0.60 ", f"phi = {phi} ").replace("end_time = 0.005", "end_time = 0.1")
    text = text.replace('effects = "all"\n', f'effects = "all"\nclosures = "{closures}"\n')
    path = folder / f"shear_{phi}_{closures}.toml"
    path.write_text(text)
    scene = load_scene(path)
    assert scene.flow.phi == phi and scene.numerics.end_time == 0.1 and scene.model.closures == closures
    return scene


@pytest.mark.parametrize("phi", [0.635, 0.639])
def test_calibrated_closures_hold_homogeneous_shear_without_bands(
    project_root: Path, tmp_path: Path, foam_env: dict, phi: float
) -> None:
    """Every cell at the reference's T, p, s, s/p and u to 1e-4 after 0.1 s (measured: 1e-10)."""
    scene = near_rcp_scene(project_root, tmp_path, phi, "calibrated")
    outcome = run_hard_case(scene, tmp_path / "case")
    assert outcome.end_time_reached and not outcome.problems, "\n".join(outcome.problems)
    report = check_case(tmp_path / "case")
    assert report.passed, report.table()


def test_default_closures_band_there(project_root: Path, tmp_path: Path, foam_env: dict) -> None:
    """The paper's closures at φ = 0.635: bands within 0.1 s, which the check reports (T off by
    10³ of the reference in places, measured), not a numerical failure: the run reaches its end."""
    scene = near_rcp_scene(project_root, tmp_path, 0.635, "default")
    outcome = run_hard_case(scene, tmp_path / "case")
    assert outcome.end_time_reached
    assert [problem.split(":")[0] for problem in outcome.problems] == ["differs from the reference"]
    report = check_case(tmp_path / "case")
    assert not report.passed
    assert outcome.fields.alpha.max() - outcome.fields.alpha.min() > 5e-3
