"""tutorials/columnCollapse: the committed case is what its scene generates, at glass's own
stiffness, and its first 10 ms with compare.py (the whole 0.4 s run takes about 2 minutes; the
collapse to rest is tests/openfoam/test_column_collapse_run.py's shortened one)."""

from __future__ import annotations

import filecmp
import shutil
import subprocess
from pathlib import Path

from foam_helpers import run, set_entry
from tutorial_scripts import compare_script

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.pipeline import prepare_case
from compliant_spheres.model.stiffness import elastic_wave_speed
from compliant_spheres.scenes import load_scene


def differing_files(left: Path, right: Path) -> list[str]:
    """Files that differ between two case folders (recursively), or exist in one only."""
    compared = filecmp.dircmp(left, right)
    found = [*compared.left_only, *compared.right_only, *compared.diff_files]
    for name in compared.common_dirs:
        found += [f"{name}/{item}" for item in differing_files(left / name, right / name)]
    return found


def test_committed_case_is_the_scenes(tmp_path: Path, project_root: Path) -> None:
    """`generate scene.toml` writes the committed case, file for file, at glass's own stiffness and a
    time step 160 elastic crossings long, the model re-evaluated in each of 3 outer correctors."""
    tutorial = project_root / "tutorials" / "columnCollapse"
    scene = load_scene(tutorial / "scene.toml")
    assert scene.model.stiffness == "material" and scene.material.youngs_modulus == 6.3e10
    crossing = 0.002 / elastic_wave_speed(6.3e10, scene.material.rho_p)
    assert scene.numerics.delta_t == 1e-4 and scene.numerics.delta_t > 150 * crossing
    assert scene.numerics.outer_correctors == 3
    generated = prepare_case(scene, tmp_path / "case")
    assert differing_files(generated, tutorial / "case") == []


def test_first_milliseconds_and_compare_script(tmp_path: Path, project_root: Path, foam_env: dict) -> None:
    """10 ms of the tutorial's case: it runs, keeps its volume, and compare.py reports and draws it."""
    tutorial = tmp_path / "columnCollapse"
    shutil.copytree(project_root / "tutorials" / "columnCollapse", tutorial)
    case = tutorial / "case"
    for keyword, value in (("endTime", "0.01"), ("writeInterval", "0.005")):
        set_entry(case / "system" / "controlDict", keyword, value)
    for command in (["blockMesh"], ["twoPhaseEulerFoam"]):
        done = run(command, case, foam_env)
        assert done.returncode == 0, done.describe()
    compare = compare_script("columnCollapse")
    picture = tmp_path / "collapse.png"
    assert compare.main([str(case)]) == 2  # stopped before the scene's end: refused without --latest
    assert compare.main([str(case), "--latest", "--plot", str(picture)]) == 1  # not at rest: FAIL
    assert picture.stat().st_size > 10_000
    report = check_case(case, latest=True)
    assert report.volume_error < 1e-6 and report.within_free_fall and report.in_domain
    assert any("Lube et al. 2005" in line for line in compare.law_lines(report))
    allrun = subprocess.run(["bash", "-n", str(tutorial / "Allrun")], capture_output=True, text=True)
    assert allrun.returncode == 0, allrun.stderr
