"""tutorials/fluidisedBed and the fluidisedBed kind: Debian's bed with both particle models, run for real.

The tutorial runs 1.5 s on 15 × 100 cells; here both models run 0.3 s on 10 × 60 cells (the same
scene, shortened), and the tutorial's own checks must pass on that.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fluidfoam import readscalar
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile
from tutorial_scripts import compare_script

from compliant_spheres.cli import main
from compliant_spheres.scenes.kinds.fluidised_bed.case import example_path, prepare_fluidised_bed
from compliant_spheres.scenes.kinds.fluidised_bed.history import bed_history

tutorial = compare_script("fluidisedBed")


def coefficients(case: Path) -> dict:
    """The RAS dictionary of the particles."""
    return ParsedParameterFile(str(case / "constant" / "turbulenceProperties.particles"))["RAS"]


def test_prepare_both_models(tmp_path: Path) -> None:
    """kineticTheory with equilibrium on; compliantSpheres with the library, effects and its div scheme."""
    stock = prepare_fluidised_bed(tmp_path / "kt", "kineticTheory", end_time=0.5, delta_t=1e-4)
    ras = coefficients(stock)
    assert ras["RASModel"] == "kineticTheory" and ras["kineticTheoryCoeffs"]["equilibrium"] in ("on", True)
    control = ParsedParameterFile(str(stock / "system" / "controlDict"))
    assert control["endTime"] == 0.5 and control["deltaT"] == 1e-4 and "libs" not in control
    ours = prepare_fluidised_bed(
        tmp_path / "cs", "compliantSpheres", effects="friction+correlation", cells=(6, 40)
    )
    ras = coefficients(ours)
    assert ras["RASModel"] == "compliantSpheres"
    assert list(ras["compliantSpheresCoeffs"]["effects"]) == ["friction", "correlation"]
    assert "E" not in ras["compliantSpheresCoeffs"]  # rigid spheres need no stiffness
    assert ParsedParameterFile(str(ours / "system" / "controlDict"))["libs"] == ['"libcompliantSpheres.so"']
    schemes = ParsedParameterFile(str(ours / "system" / "fvSchemes"))["divSchemes"]
    assert "div((alphaRhoNu.particles*dev2(T(grad(U.particles)))))" in schemes
    assert not (ours / "0" / "Theta.particles").exists() and not list(ours.rglob("*.gz"))


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (
            {"particle_model": "phasePressure"},
            r"particle_model = 'phasePressure' is out of range; admissible",
        ),
        ({"end_time": -1.0}, r"endTime = -1.0 is out of range; admissible: > 0"),
        ({"cells": (0, 10)}, r"cells = \(0, 10\) is out of range"),
        ({"effects": "gravity"}, r"effects = 'gravity' is out of range"),
    ],
)
def test_prepare_bad_arguments(tmp_path: Path, arguments: dict, message: str) -> None:
    """Bad arguments are ValueErrors naming them."""
    with pytest.raises(ValueError, match=message):
        prepare_fluidised_bed(tmp_path / "case", **{"particle_model": "compliantSpheres", **arguments})


def test_initial_bed_is_what_setfields_makes(tmp_path: Path, foam_env: dict) -> None:
    """0/alpha.particles written by prepare equals Debian's setFields on the same mesh, cell by cell."""
    case = prepare_fluidised_bed(tmp_path / "bed", "kineticTheory", cells=(7, 34))
    ours = ParsedParameterFile(str(case / "0" / "alpha.particles"))["internalField"].val
    for step in ("blockMesh", "setFields"):
        done = subprocess.run([step], cwd=case, env=foam_env, capture_output=True, text=True)
        assert done.returncode == 0, done.stdout[-2000:]
    theirs = readscalar(str(case), "0", "alpha.particles", verbose=False)
    assert len(ours) == 7 * 34 and np.array_equal(np.asarray(ours, dtype=float), theirs)
    assert np.isclose(theirs.mean(), 0.55 * 17 / 34)  # the 17 rows whose centres lie below y = 0.5 m


def test_committed_cases_are_generated_from_the_scene(tmp_path: Path, project_root: Path) -> None:
    """The tutorial's committed cases are what `prepare` writes from its scene.toml today."""
    copy = tmp_path / "fluidisedBed"
    copy.mkdir()
    shutil.copy(project_root / "tutorials" / "fluidisedBed" / "scene.toml", copy)
    tutorial.prepare(copy)
    for model in tutorial.MODELS:
        for name in ("constant/turbulenceProperties.particles", "system/controlDict", "system/fvSchemes"):
            committed = ParsedParameterFile(str(project_root / "tutorials" / "fluidisedBed" / model / name))
            fresh = ParsedParameterFile(str(copy / model / name))
            assert committed.content == fresh.content, f"{model}/{name}"
    effects = coefficients(copy / "compliantSpheres")["compliantSpheresCoeffs"]["effects"]
    assert list(effects) == ["pairDistribution", "friction", "correlation"]  # the planner's choice


def test_generate_writes_the_tutorials_case(tmp_path: Path, project_root: Path) -> None:
    """One case writer: `generate scene.toml` writes the tutorial's compliantSpheres case, file for file."""
    tutorial_folder = project_root / "tutorials" / "fluidisedBed"
    case = tmp_path / "case"
    assert main(["generate", str(tutorial_folder / "scene.toml"), "--case", str(case)]) == 0
    written = sorted(path.relative_to(case) for path in case.rglob("*") if path.is_file())
    committed = sorted(
        path.relative_to(tutorial_folder / "compliantSpheres")
        for path in (tutorial_folder / "compliantSpheres").rglob("*")
        if path.is_file() and "polyMesh" not in path.parts and not path.name.startswith("log.")
    )
    assert written == committed and len(written) > 20
    for name in written:
        assert (case / name).read_bytes() == (tutorial_folder / "compliantSpheres" / name).read_bytes(), name


def test_outer_correctors_reach_the_examples_pimple(tmp_path: Path, project_root: Path) -> None:
    """`[numerics] outer_correctors` edits the example's own PIMPLE (it keeps its other entries);
    absent, the example's PIMPLE is as shipped."""
    text = (project_root / "tutorials" / "fluidisedBed" / "scene.toml").read_text()
    scene = tmp_path / "scene.toml"
    scene.write_text(text.replace("delta_t = 2e-4 ", "outer_correctors = 5\ndelta_t = 2e-4 "))
    assert main(["generate", str(scene), "--case", str(tmp_path / "case")]) == 0
    pimple = ParsedParameterFile(str(tmp_path / "case" / "system" / "fvSolution"))["PIMPLE"]
    shipped = ParsedParameterFile(str(example_path() / "system" / "fvSolution"))["PIMPLE"]
    assert pimple["nOuterCorrectors"] == 5 and str(pimple["turbOnFinalIterOnly"]) == "false"
    assert {key: pimple[key] for key in shipped if key != "nOuterCorrectors"} == {
        key: value for key, value in shipped.items() if key != "nOuterCorrectors"
    }
    assert "turbOnFinalIterOnly" not in shipped


def test_shortened_tutorial_runs_both_models_and_passes_its_checks(
    tmp_path: Path, project_root: Path
) -> None:
    """Both models, 0.3 s on 10 × 60 cells: finite, bounded, fluidised, expanded, and alike."""
    copy = tmp_path / "fluidisedBed"
    copy.mkdir()
    shutil.copy(project_root / "tutorials" / "fluidisedBed" / "scene.toml", copy)
    tutorial.prepare(copy, end_time=0.3, cells=(10, 60))
    checks = tutorial.run(copy, progress=False)
    failed = [c for c in checks if not c.passed]
    assert not failed, tutorial.format_checks(checks)
    assert (copy / "fluidisedBed.png").stat().st_size > 10000 and (copy / "history.csv").is_file()
    ours = bed_history(copy / "compliantSpheres")
    # the physics the checks rest on: the bed's weight per area, ρp g Σ α V / A
    assert ours.weight_per_area == pytest.approx(
        2500 * 9.81 * 0.55 * 0.5, rel=1e-12
    )  # half the column at 0.55
    assert ours.times[-1] == pytest.approx(0.3) and len(ours.times) == 7
    log = (copy / "compliantSpheres" / "log.twoPhaseEulerFoam").read_text()
    assert "effects pairDistribution+friction+correlation" in log
    assert example_path().is_dir()
