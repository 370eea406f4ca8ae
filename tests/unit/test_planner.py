"""The planner (model/planner.py, `compliant-spheres plan`): validation, errors, minimality, the case."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from compliant_spheres.model import CompliantSpheres, Effects, Limiters, Material
from compliant_spheres.model.planner import (
    QUANTITIES,
    PlanSpec,
    admissible_subsets,
    plan_effects,
    plan_from_table,
    relative_error,
)
from compliant_spheres.scenes import load_scene, scene_from_dict
from compliant_spheres.scenes.scene_file import scene_to_toml

COMMAND = [sys.executable, "-m", "compliant_spheres"]
GLASS = Material(sigma=3e-4, rho_p=2500.0, e=0.8, mu=0.3, youngs_modulus=6.3e10)  # tutorials/fluidisedBed
SOFT = Material(sigma=1e-3, rho_p=2500.0, e=0.7, mu=0.5, kn=25.0)  # tutorials/homogeneousShear


def spec(**table) -> PlanSpec:
    """A plan spec from keyword entries (the [plan] table)."""
    return plan_from_table({"shear_rate": [1.0, 100.0], "tolerance": 0.01, **table})


def direct_errors(material: Material, effects: Effects, plan: PlanSpec) -> dict[str, float]:
    """Max relative errors of p, s, T against the full model, computed here without the planner."""
    phi, rate, div_u = plan.grid()
    limiters = Limiters()  # the theory: rigid spheres at phi >= phic are NaN
    full = CompliantSpheres(material, "all", limiters=limiters).evaluate(phi, rate, div_u)
    other = CompliantSpheres(material, effects, limiters=limiters).evaluate(phi, rate, div_u)
    errors = {}
    for q in QUANTITIES:
        a, b = getattr(other, q), getattr(full, q)
        if np.any(np.isnan(a)):
            errors[q] = math.inf
            continue
        with np.errstate(divide="ignore", invalid="ignore"):
            errors[q] = float(np.max(np.where(a == b, 0.0, np.abs(a - b) / np.abs(b))))
    return errors


@pytest.mark.parametrize(
    ("table", "message"),
    [
        (
            {"phi": [0.6, 0.3]},
            r"plan.phi = \[0.6, 0.3\] is out of range; admissible: \[lo, hi\] with 0 <= lo",
        ),
        ({"phi": [0.0, 1.2]}, r"plan.phi = \[0.0, 1.2\] is out of range"),
        ({"phi": 0.5}, r"plan.phi = 0.5 must be a range"),
        ({"phi": [0.1, 0.5], "shear_rate": [0.0, 10.0]}, r"plan.shear_rate = \[0.0, 10.0\] .*0 < lo <= hi"),
        ({"phi": [0.1, 0.5], "div_u": [1.0, -1.0]}, r"plan.div_u = \[1.0, -1.0\] is out of range"),
        ({"phi": [0.1, 0.5], "tolerance": -0.1}, r"plan.tolerance.p = -0.1 is out of range; admissible: 0 <"),
        ({"phi": [0.1, 0.5], "tolerance": {"p": 0.1, "s": 0.1}}, r"plan.tolerance = .*a table of p, s, T"),
        ({"phi": [0.1, 0.5], "tolerance": "small"}, r"plan.tolerance = 'small' must be a finite number"),
        (
            {"phi": [0.1, 0.5], "points": 1},
            r"plan.points = 1 is out of range; admissible: an integer in 2..200",
        ),
        ({"phi": [0.1, 0.5], "range": 1}, r"unknown key plan.range; known: phi, shear_rate"),
    ],
)
def test_bad_plan_table(table: dict, message: str) -> None:
    """Every bad [plan] entry is a ValueError naming the key, its value and its admissible range."""
    with pytest.raises(ValueError, match=message):
        spec(**table)


def test_missing_plan_keys_and_plan_without_table() -> None:
    """A missing key is named; effects = "plan" needs a [plan] table."""
    with pytest.raises(ValueError, match=r"missing key plan.phi"):
        plan_from_table({"shear_rate": [1.0, 2.0], "tolerance": 0.01})
    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kn": 25.0}
    with pytest.raises(ValueError, match=r'model.effects = "plan" needs a \[plan\] table'):
        scene_from_dict({"material": material, "model": {"effects": "plan"}})
    with pytest.raises(ValueError, match=r"material.kn = None is out of range"):
        scene_from_dict(
            {
                "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5},
                "model": {"effects": "plan"},
                "plan": {"phi": [0.1, 0.5], "shear_rate": [1.0, 2.0], "tolerance": 0.01},
            }
        )


def test_admissible_subsets() -> None:
    """24 of the 32 switch combinations: contactNetwork only with compliance."""
    subsets = admissible_subsets()
    assert len(subsets) == 24 and len(set(subsets)) == 24
    assert all(s.compliance or not s.contactNetwork for s in subsets)


def test_relative_error_rules() -> None:
    """NaN where the reference is finite is infinite error; 0 = 0 is no error; 0 → x is infinite."""
    assert relative_error(np.array([1.0, np.nan]), np.array([1.0, 2.0])) == math.inf
    assert relative_error(np.array([0.0, 2.2]), np.array([0.0, 2.0])) == pytest.approx(0.1)
    assert relative_error(np.array([1e-9]), np.array([0.0])) == math.inf


def test_rigid_above_phic_keeps_compliance() -> None:
    """A range reaching phic: without compliance the model is inadmissible there → inf, kept."""
    plan = plan_effects(SOFT, spec(phi=[0.3, 0.62]))
    row = next(d for d in plan.decisions if d.effect == "compliance")
    assert row.kept and all(math.isinf(row.alone.errors[q]) for q in QUANTITIES)
    assert "inadmissible" in row.why
    assert plan.effects.compliance and plan.effects.contactNetwork  # the elastic stress: p off by ~100 %
    network = next(d for d in plan.decisions if d.effect == "contactNetwork")
    assert network.alone.errors["p"] > 0.5 and network.kept


def test_glass_beads_drop_compliance_up_to_just_below_phic() -> None:
    """Glass (kappa* ~ 1e14) is rigid to 1 % until phi = 0.595; at 0.5955 the tolerance is exceeded."""
    below = plan_effects(GLASS, spec(phi=[0.0, 0.595], shear_rate=[0.1, 100.0]))
    assert below.effects.spelling() == "pairDistribution+friction+correlation"
    assert 0.005 < below.chosen.errors["p"] < 0.01 and below.chosen.errors["T"] == 0.0
    above = plan_effects(GLASS, spec(phi=[0.0, 0.5955], shear_rate=[0.1, 100.0]))
    assert above.effects.compliance
    assert next(d for d in above.decisions if d.effect == "compliance").alone.errors["p"] > 0.01


@pytest.mark.parametrize(
    ("material", "table"),
    [
        (GLASS, {"phi": [0.0, 0.595], "shear_rate": [0.1, 100.0]}),
        (SOFT, {"phi": [0.2, 0.45], "tolerance": 0.2}),
        (SOFT, {"phi": [0.2, 0.45], "tolerance": 0.5, "div_u": [-5.0, 5.0], "points": 9}),
        (SOFT, {"phi": [0.55, 0.63], "tolerance": {"p": 0.05, "s": 0.05, "T": 0.5}}),
    ],
)
def test_chosen_set_is_within_tolerance_and_smallest(material: Material, table: dict) -> None:
    """The chosen set's errors are what a direct evaluation gives; no smaller set is within tolerance."""
    plan_spec = spec(**table)
    plan = plan_effects(material, plan_spec)
    tolerance = plan_spec.tolerance
    direct = direct_errors(material, plan.effects, plan_spec)
    for q in QUANTITIES:
        assert plan.chosen.errors[q] == pytest.approx(direct[q], rel=1e-12, abs=1e-15)
        assert direct[q] <= tolerance[q]
    size = len(plan.effects.enabled())
    for subset in admissible_subsets():
        if len(subset.enabled()) < size:
            errors = direct_errors(material, subset, plan_spec)
            assert any(errors[q] > tolerance[q] for q in QUANTITIES), subset.spelling()


def test_dilute_range_drops_correlation() -> None:
    """Below phi = 0.49 correlation does nothing (L = sigma, MODEL.md): dropped at round-off cost."""
    plan = plan_effects(SOFT, spec(phi=[0.2, 0.45], tolerance=0.2))
    rows = {d.effect: d for d in plan.decisions}
    assert max(rows["correlation"].alone.errors.values()) < 1e-14
    assert not rows["correlation"].kept and "correlation" not in plan.effects.enabled()
    assert rows["friction"].kept and rows["friction"].alone.errors["p"] > 0.2


def test_effects_plan_resolved_when_the_scene_is_loaded(project_root: Path) -> None:
    """The tutorial scene's effects = "plan" becomes the planner's set; [plan] survives the round trip."""
    scene = load_scene(project_root / "tutorials" / "fluidisedBed" / "scene.toml")
    assert scene.model.effects == "pairDistribution+friction+correlation"
    assert scene.plan is not None and scene.plan.phi == (0.0, 0.595)
    again = scene_from_dict(tomllib.loads(scene_to_toml(scene)))
    assert again == scene


def test_plan_command_table_json_and_case(tmp_path: Path, project_root: Path) -> None:
    """`plan` prints the table, --json the same numbers, --case a case with only the kept effects."""
    scene = project_root / "tutorials" / "fluidisedBed" / "scene.toml"
    done = subprocess.run([*COMMAND, "plan", str(scene)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lines = {line.split()[0]: line for line in done.stdout.splitlines() if line.strip()}
    assert "dropped" in lines["compliance"] and "kept" in lines["correlation"]
    assert "chosen effects: pairDistribution+friction+correlation" in done.stdout
    done = subprocess.run([*COMMAND, "plan", str(scene), "--json"], capture_output=True, text=True)
    data = json.loads(done.stdout)
    assert data["effects"] == "pairDistribution+friction+correlation" and data["subsets_tried"] == 24
    compliance = next(d for d in data["decisions"] if d["effect"] == "compliance")
    assert not compliance["kept"] and 0.005 < compliance["errors_if_dropped"]["p"] < 0.01
    case = tmp_path / "bed"
    done = subprocess.run([*COMMAND, "plan", str(scene), "--case", str(case)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    coeffs = ParsedParameterFile(str(case / "constant" / "turbulenceProperties.particles"))["RAS"][
        "compliantSpheresCoeffs"
    ]
    assert list(coeffs["effects"]) == ["pairDistribution", "friction", "correlation"]
    assert (case / "0" / "alpha.particles").is_file() and (case / "system" / "blockMeshDict").is_file()


@pytest.mark.openfoam
def test_planned_case_runs(tmp_path: Path, project_root: Path, foam_env: dict) -> None:
    """The fluidisedBed case `plan --case` writes runs in Debian's solver with the planned effects."""
    case = tmp_path / "bed"
    scene = project_root / "tutorials" / "fluidisedBed" / "scene.toml"
    done = subprocess.run([*COMMAND, "plan", str(scene), "--case", str(case)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    control = ParsedParameterFile(str(case / "system" / "controlDict"))
    control["endTime"] = 10 * control["deltaT"]
    control.writeFile()
    for command in ("blockMesh", "twoPhaseEulerFoam"):
        run = subprocess.run([command], cwd=case, env=foam_env, capture_output=True, text=True)
        assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    assert "effects pairDistribution+friction+correlation" in run.stdout
    assert "compliantSpheres: cells 1500, jammed 0" in run.stdout


def test_plan_command_errors(tmp_path: Path, project_root: Path) -> None:
    """A scene without [plan] and a bad [plan] end with exit 2 and the message."""
    done = subprocess.run(
        [*COMMAND, "plan", str(project_root / "tutorials" / "homogeneousShear" / "scene.toml")],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2 and "no [plan] table" in done.stderr
    bad = tmp_path / "bad.toml"
    text = (project_root / "tutorials" / "fluidisedBed" / "scene.toml").read_text()
    bad.write_text(text.replace("phi = [0.0, 0.595]", "phi = [0.0, 1.5]"))
    done = subprocess.run([*COMMAND, "plan", str(bad)], capture_output=True, text=True)
    assert done.returncode == 2 and "plan.phi = [0.0, 1.5] is out of range" in done.stderr
    done = subprocess.run([*COMMAND, "plan", "--help"], capture_output=True, text=True)
    assert done.returncode == 0 and "usage: compliant-spheres plan" in done.stdout
