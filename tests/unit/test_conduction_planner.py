"""The planner's verdict on conduction (issue 30, item 5; model/planner.py, `compliant-spheres plan`)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from compliant_spheres.model import CompliantSpheres, Material
from compliant_spheres.model.planner import (
    CONDUCTION_ERROR_PER_LENGTH,
    PlanSpec,
    conduction_error,
    format_plan,
    judge_conduction,
    plan_effects,
    plan_from_table,
)
from compliant_spheres.scenes.kinds.inclined_chute import conduction_reference as cr
from compliant_spheres.scenes.registry import SCENE_KINDS

pytestmark = pytest.mark.unit

COMMAND = [sys.executable, "-m", "compliant_spheres"]
SIGMA = 5e-4
GLASS = Material(sigma=SIGMA, rho_p=2500.0, e=0.9, mu=0.5, youngs_modulus=6.3e10)  # benchmarks/h_stop.py
# benchmarks/conduction_error.py (docs/model-notes.md "Conduction", "Planner"): |Δ⟨T⟩|/⟨T⟩ from the local
# model to the 1-D chute with conduction, glass beads, at (θ in degrees, h/σ)
MEASURED_T_CHANGE = {
    (24, 5): 0.8376,
    (24, 40): 0.09996,
    (25, 10): 0.2565,
    (25, 40): 0.06821,
    (27, 40): 0.05297,
    (29, 5): 0.2152,
    (29, 20): 0.09683,
}
NEAR_STOPPING_ANGLE = {(23, 40): 0.2876}  # the model stops below 22.61°: h_stop(23°) = 12.1 σ


@pytest.fixture(scope="module")
def glass() -> CompliantSpheres:
    """The full model of glass beads at glass's stiffness."""
    return CompliantSpheres(GLASS)


def chute_spec(model: CompliantSpheres, theta_deg: float, depth: float, tolerance: float) -> PlanSpec:
    """[plan] of a chute at θ: φ from the free surface (0) to the local φ*, [plan] length = its depth."""
    phi = cr.local_volume_fraction(model, math.radians(theta_deg))
    table = {"phi": [0.0, phi], "shear_rate": [1.0, 300.0], "tolerance": tolerance, "length": depth}
    return plan_from_table({**table, "points": 9})


@pytest.mark.parametrize("value", [0.0, -1e-3, math.inf, math.nan, "1 cm", True, [0.01]])
def test_bad_plan_length(value) -> None:
    """plan.length must be a finite number > 0 (m): anything else names the key and its range."""
    with pytest.raises(ValueError, match=r"^plan.length = .* is out of range; admissible: a number > 0 \(m"):
        plan_from_table({"phi": [0.1, 0.5], "shear_rate": [1.0, 2.0], "tolerance": 0.01, "length": value})


def test_length_round_trips_and_is_optional() -> None:
    """length is kept in the spec and its table; without it the table is as before and nothing is judged."""
    table = {"phi": [0.1, 0.5], "shear_rate": [1.0, 2.0], "tolerance": 0.01}
    spec = plan_from_table({**table, "length": 2e-2})
    assert spec.length == 0.02 and spec.to_table()["length"] == 0.02
    assert plan_from_table(spec.to_table()) == spec
    plain = plan_from_table(table)
    assert plain.length is None and "length" not in plain.to_table()
    plan = plan_effects(GLASS, plan_from_table({**table, "points": 3}))
    assert plan.conduction is None
    lines = [line for line in format_plan(plan).splitlines() if "conduction" in line]
    assert lines == [
        "conduction: cannot judge (no [plan] length: the smallest distance of the flow to walls or free "
        "surface, m)"
    ]


def test_error_estimate_by_hand() -> None:
    """error = CONDUCTION_ERROR_PER_LENGTH λ/h; needed strictly above the tolerance."""
    assert float(conduction_error(1e-3, 0.1)) == pytest.approx(CONDUCTION_ERROR_PER_LENGTH * 0.01, rel=1e-15)
    at = judge_conduction(1e-3, 0.1, CONDUCTION_ERROR_PER_LENGTH * 0.01, 5e-4)
    assert not at.needed and at.error == pytest.approx(at.tolerance, rel=1e-15)
    above = judge_conduction(1e-3, 0.1, 0.99 * CONDUCTION_ERROR_PER_LENGTH * 0.01, 5e-4)
    assert above.needed and "> tolerance" in above.why and "not much thicker" in above.why


def test_estimate_bounds_the_measured_change(glass) -> None:
    """At 24–29° the estimate is at least the 1-D reference's measured change of ⟨T⟩ and at most 3.2 times
    it; at 23°, 0.4° above the model's stopping angle, it falls short (the documented limit)."""
    for (theta, depth), change in MEASURED_T_CHANGE.items():
        lam = cr.local_conduction_length(glass, math.radians(theta)) / SIGMA
        estimate = float(conduction_error(lam, depth))
        assert change <= estimate <= 3.2 * change, (theta, depth)
    for (theta, depth), change in NEAR_STOPPING_ANGLE.items():
        lam = cr.local_conduction_length(glass, math.radians(theta)) / SIGMA
        assert float(conduction_error(lam, depth)) < 0.5 * change


def test_lambda_is_the_chute_references(glass) -> None:
    """On a chute's states the planner's λ is the 1-D reference's λ of the local state at θ (at φ*)."""
    spec = chute_spec(glass, 29.0, 0.05, 0.05)
    verdict = plan_effects(GLASS, spec).conduction
    expected = cr.local_conduction_length(glass, math.radians(29.0))
    assert verdict.conduction_length == pytest.approx(expected, rel=1e-12)
    assert verdict.conduction_length / SIGMA == pytest.approx(1.0601, abs=1e-4)
    assert verdict.phi == pytest.approx(spec.phi[1], rel=1e-15)


def test_thick_chute_at_a_steep_angle_does_not_need_conduction(glass) -> None:
    """29°, h = 100 σ (5 cm, 100 h_stop), tolerance 5 %: error 3.2 × 1.06/100 = 3.4 % — not needed."""
    plan = plan_effects(GLASS, chute_spec(glass, 29.0, 100 * SIGMA, 0.05))
    verdict = plan.conduction
    assert not verdict.needed
    assert verdict.error == pytest.approx(CONDUCTION_ERROR_PER_LENGTH * 1.0601 / 100, rel=1e-4)
    assert verdict.error < 0.05 and verdict.tolerance == 0.05
    text = format_plan(plan)
    assert "conduction: not needed" in text and "kept: the plan's effects carry" not in text
    assert not plan.effects.conduction
    assert "lambda = 0.00053 m = 1.06 sigma" in text and "length = 0.05 m = 100 sigma" in text


def test_layer_near_h_stop_needs_conduction(glass) -> None:
    """25°, h = 1.2 h_stop of the 1-D reference (about 3 σ): error above 100 % — needed, and the text says
    the CFD model here is local and by how much it is expected to be off."""
    stop = cr.h_stop(glass, math.radians(25.0), samples=7, max_depth=5.0, rounds=2)
    assert stop / SIGMA == pytest.approx(2.51, rel=0.01)
    plan = plan_effects(GLASS, chute_spec(glass, 25.0, 1.2 * stop, 0.05))
    verdict = plan.conduction
    assert verdict.needed
    assert verdict.conduction_length / SIGMA == pytest.approx(1.2601, abs=1e-4)
    assert verdict.error == pytest.approx(
        CONDUCTION_ERROR_PER_LENGTH * 1.2601 / (1.2 * stop / SIGMA), rel=1e-3
    )
    assert verdict.error > 1.0
    text = format_plan(plan)
    assert "conduction: needed" in text
    assert "kept: the plan's effects carry +conduction" in text and f"{verdict.error:.0%}" in text
    assert plan.effects.conduction and plan.effects.spelling().endswith("+conduction")
    assert "near h_stop" in text


def test_plan_command_reports_conduction(tmp_path: Path, project_root: Path) -> None:
    """`plan` prints the verdict, --json the same numbers; without length one line and null."""
    text = (project_root / "tutorials" / "fluidisedBed" / "scene.toml").read_text()
    scene = tmp_path / "bed.toml"
    with_length = text.replace("tolerance = 0.01 ", "length = 0.003\ntolerance = 0.01 ")
    # effects = "plan" would now carry +conduction, which fluidisedBed refuses by name (below)
    scene.write_text(with_length.replace('effects = "plan"', 'effects = "all"'))
    done = subprocess.run([*COMMAND, "plan", str(scene)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "conduction: needed" in done.stdout and "length = 0.003 m = 10 sigma" in done.stdout
    done = subprocess.run([*COMMAND, "plan", str(scene), "--json"], capture_output=True, text=True)
    data = json.loads(done.stdout)["conduction"]
    assert data["needed"] and data["length"] == 0.003 and data["length_sigma"] == pytest.approx(10.0)
    assert data["error"] == pytest.approx(CONDUCTION_ERROR_PER_LENGTH * data["conduction_length_sigma"] / 10)
    assert data["tolerance"] == 0.01 and data["quantity"] == "T" and "+conduction" in data["cfd"]
    scene.write_text(with_length)
    done = subprocess.run([*COMMAND, "plan", str(scene)], capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "+conduction' is out of range for scene kind 'fluidisedBed'" in done.stderr
    kinds = ", ".join(kind.name for kind in SCENE_KINDS.values() if kind.conduction)
    assert kinds == "homogeneousShear, settlingColumn, shearedBed, inclinedChute, siloDischarge"
    assert f"a kind that writes T's boundary conditions: {kinds}" in done.stderr
    original = project_root / "tutorials" / "fluidisedBed" / "scene.toml"
    done = subprocess.run([*COMMAND, "plan", str(original), "--json"], capture_output=True, text=True)
    assert json.loads(done.stdout)["conduction"] is None


def test_a_silo_takes_its_orifice_as_the_plan_length(project_root: Path) -> None:
    """A silo's [plan] without length is judged against its orifice (SceneKind.flow_length): the
    planner then calls for conduction (issue 32: a local T holds a hot zone in the converging flow);
    a [plan] length of the scene's own wins, and the case's copy carries only the scene's."""
    from compliant_spheres.scenes import scene_from_dict
    from compliant_spheres.scenes.scene_file import scene_to_toml

    raw = tomllib.loads((project_root / "tutorials" / "siloDischarge" / "scene.toml").read_text())
    assert raw["model"]["effects"] == "plan" and "length" not in raw["plan"]
    raw["plan"]["points"] = 5  # the grid's ends, where λ is largest, are on any grid
    scene = scene_from_dict(raw)
    assert scene.plan.length == raw["flow"]["orifice"] == 0.02
    assert scene.plan.length_origin == "the scene kind's length (flow.orifice, the converging flow's width D)"
    assert scene.model.effects == "all+conduction"
    copy = tomllib.loads(scene_to_toml(scene))
    assert "length" not in copy["plan"] and scene_from_dict(copy) == scene
    plan = plan_effects(scene.grains, scene.plan)
    assert plan.conduction.needed and plan.conduction.length == 0.02
    assert "compared with the scene kind's length (flow.orifice" in format_plan(plan)
    # a length of the scene's own: λ is at most 29 σ here, so 20 m needs no conduction (3.2 λ/h < 0.01)
    raw["plan"] = {**raw["plan"], "length": 20.0}
    own = scene_from_dict(raw)
    assert own.plan.length == 20.0 and own.plan.length_origin == "[plan] length"
    assert own.model.effects == "all" and tomllib.loads(scene_to_toml(own))["plan"]["length"] == 20.0
