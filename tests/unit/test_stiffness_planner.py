"""The stiffness planner (model/stiffness.py, `[model] stiffness = "plan"`): what a softer numerical
Young's modulus costs in accuracy at equal pressure and shear rate, and the softest one allowed."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.model import CompliantSpheres, Effects, Material
from compliant_spheres.model.stiffness import StiffnessPlanner, volume_fraction_at_pressure
from compliant_spheres.scenes import load_scene

GLASS = Material(sigma=1e-3, rho_p=2500.0, e=0.7, mu=0.5, youngs_modulus=6.3e10)
TOLERANCE = dict.fromkeys(("p", "s", "T"), 0.01)
COMMAND = [sys.executable, "-m", "compliant_spheres"]


@pytest.fixture(scope="module")
def planner() -> StiffnessPlanner:
    """Glass beads of a 5 cm bed: 1 Pa … 1 kPa, u' from 0.01 to 10 1/s."""
    return StiffnessPlanner(GLASS, Effects.all(), None, None, (1.0, 1000.0), (0.01, 10.0))


def test_inverse_pressure_is_exact() -> None:
    """φ(p, u') found by bisection gives back p, in both regimes."""
    model = CompliantSpheres(GLASS, "all")
    pressure = np.array([1.0, 30.0, 1000.0, 1e5])
    phi = volume_fraction_at_pressure(model, pressure, 1.0)
    # φ is found to round-off (1e-16); glass turns that into (π/8)E·1e-16 = 2.5e-6 Pa of p
    np.testing.assert_allclose(model.evaluate(phi, 1.0, 0.0).p, pressure, rtol=1e-9)
    assert phi[-1] > model.phic > phi[0]  # 100 kPa jams glass at u' = 1/s; 1 Pa does not


def test_errors_vanish_at_the_material_and_grow_as_it_softens(planner: StiffnessPlanner) -> None:
    """0 at the grains' own E; then monotone, and φ's error is the elastic strain p/((π/8)E φc)."""
    assert planner.errors(GLASS.young) == {"phi": 0.0, "s": 0.0, "T": 0.0}
    errors = [planner.errors(E) for E in (1e9, 1e8, 1e7, 1e6)]
    for quantity in ("phi", "s", "T"):
        values = [e[quantity] for e in errors]
        assert values == sorted(values) and values[0] > 0
    phic = CompliantSpheres(GLASS, "all").phic
    for E, e in zip((1e7, 1e6), errors[2:], strict=True):
        strain = 1000.0 / (math.pi / 8 * E) / phic  # the largest pressure, jammed: Δφ/φ
        assert e["phi"] == pytest.approx(strain, rel=0.1)


def test_the_choice_is_the_softest_within_tolerance(planner: StiffnessPlanner) -> None:
    """Within tolerance at the chosen E, out of it 5 % softer; glass runs 100× softer or more."""
    choice = planner.choose(TOLERANCE)
    assert all(choice.errors[q] <= 0.01 for q in ("phi", "s", "T"))
    softer = planner.errors(0.95 * choice.youngs_modulus)
    assert any(softer[q] > 0.01 for q in ("phi", "s", "T"))
    assert 1e6 < choice.youngs_modulus < 1e8 and choice.speedup > 10
    assert choice.wave_speed == pytest.approx(math.sqrt(math.pi / 8 * choice.youngs_modulus / 2500.0))
    assert choice.crossing_time() == pytest.approx(1e-3 / choice.wave_speed)


def test_a_tolerance_the_material_cannot_loosen_keeps_it() -> None:
    """Soft beads already at the edge: the choice is the material's E itself, no gain."""
    soft = Material(sigma=1e-3, rho_p=2500.0, e=0.7, mu=0.5, youngs_modulus=5e4)
    planner = StiffnessPlanner(soft, Effects.all(), None, None, (1.0, 1000.0), (0.01, 10.0))
    choice = planner.choose(dict.fromkeys(("p", "s", "T"), 1e-6))
    assert choice.youngs_modulus == 5e4 and choice.speedup == 1.0


SCENE = """
[scene]
kind = "settlingColumn"
[material]
sigma = 1e-3
rho_p = 2500.0
e = 0.7
mu = 0.5
youngs_modulus = 6.3e10
[model]
stiffness = "plan"
[plan]
phi = [0.0, 0.64]
shear_rate = [0.01, 10.0]
tolerance = 0.01
"""


def test_a_scene_runs_at_the_planned_stiffness(tmp_path: Path) -> None:
    """Loading resolves "plan" to "planned", the material's E kept beside the numerical one."""
    path = tmp_path / "glass.toml"
    path.write_text(SCENE.replace("tolerance = 0.01", "tolerance = 0.01\npressure = [1.0, 1000.0]"))
    scene = load_scene(path)
    assert scene.model.stiffness == "planned" and scene.model.material_youngs_modulus == 6.3e10
    assert 1e6 < scene.material.youngs_modulus < 1e8
    assert scene.reference().youngs_modulus == scene.material.youngs_modulus


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (
            ("tolerance = 0.01", "tolerance = 0.01"),
            r'stiffness = "plan" needs a \[plan\] table with pressure',
        ),
        (
            ('stiffness = "plan"', 'stiffness = "soft"'),
            "model.stiffness = 'soft' is out of range; admissible",
        ),
        (("tolerance = 0.01", "tolerance = 0.01\npressure = [0.0, 1.0]"), r"plan.pressure = \[0.0, 1.0\]"),
    ],
)
def test_bad_stiffness_requests_are_named(tmp_path: Path, edit: tuple[str, str], message: str) -> None:
    """No [plan] pressure, an unknown choice, a pressure range reaching 0: ValueErrors naming them."""
    path = tmp_path / "bad.toml"
    path.write_text(SCENE.replace(*edit))
    with pytest.raises(ValueError, match=message) as raised:
        load_scene(path)
    assert "model.model" not in str(raised.value)  # the section is named once


def test_rigid_spheres_keep_their_material_and_time_step(tmp_path: Path) -> None:
    """Without compliance there is no stiffness to choose and no elastic wave to follow."""
    path = tmp_path / "rigid.toml"
    text = SCENE.replace("tolerance = 0.01", "tolerance = 0.01\npressure = [1.0, 1000.0]")
    text = text.replace('stiffness = "plan"', 'stiffness = "plan"\neffects = "pairDistribution+friction"')
    path.write_text(text + "[numerics]\ndelta_t = 1e-4\nelastic_courant = 1.0\n")
    scene = load_scene(path)
    assert scene.material.youngs_modulus == 6.3e10 and scene.numerics.delta_t == 1e-4


def test_plan_command_reports_the_stiffness_the_scene_runs_at(tmp_path: Path) -> None:
    """`plan` plans the stiffness for the scene's own effects from the grains' E: the E loading uses."""
    path = tmp_path / "glass.toml"
    path.write_text(SCENE.replace("tolerance = 0.01", "tolerance = 0.01\npressure = [1.0, 1000.0]"))
    done = subprocess.run([*COMMAND, "plan", str(path), "--json"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    reported = json.loads(done.stdout)["stiffness"]
    assert reported["material_youngs_modulus"] == 6.3e10
    assert reported["youngs_modulus"] == pytest.approx(load_scene(path).material.youngs_modulus, rel=1e-12)
