"""The core at a given T in C++ (Model::evaluateAtTemperature, closures/Conductivity.H) and in Python
(conduction_reference.evaluate_at_temperature, model/conductivity.py) agree to CROSS_TOLERANCE.

These are the terms of the conduction effect's T equation (docs/model-notes.md "Conduction"): the
stresses, the work s_coll u' and p_coll, Γ, κ, L, f and pPrime at a T that is not the local solve's.
tests/cpp/conductionEvaluate.C, built here with g++ from the headers alone (no OpenFOAM), evaluates
random states (both sides of φc, T over twelve decades and 0) for the default and calibrated presets,
rigid and compliant, and both conductivity rows. At the local solve's own T both codes return the
local model's state (the conduction-off limit).
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
from cross_helpers import CROSS_TOLERANCE, relative_difference

from compliant_spheres.model import CompliantSpheres, Material
from compliant_spheres.model.conductivity import CONDUCTIVITY_MODELS
from compliant_spheres.model.rheology import Closures
from compliant_spheres.scenes.kinds.inclined_chute.conduction_reference import evaluate_at_temperature

CXXFLAGS = ["-std=c++11", "-O2", "-Wall", "-Wextra", "-Werror"]
OUTPUTS = ("p", "s", "production", "p_collisional", "Gamma", "kappa", "L", "frequency", "p_phi")


@pytest.fixture(scope="module")
def evaluator(project_root: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """conductionEvaluate built with plain g++ against src/compliantSpheres."""
    target = tmp_path_factory.mktemp("conduction") / "conductionEvaluate"
    source = project_root / "tests" / "cpp" / "conductionEvaluate.C"
    include = f"-I{project_root / 'src' / 'compliantSpheres'}"
    built = subprocess.run(
        ["g++", *CXXFLAGS, include, str(source), "-o", str(target)], capture_output=True, text=True
    )
    assert built.returncode == 0, built.stderr
    return target


def run_cpp(evaluator: Path, head: str, states: np.ndarray) -> subprocess.CompletedProcess[str]:
    """The C++ rows for (φ, u', T) states after the first line head."""
    lines = [head] + [f"{phi!r} {rate!r} {t!r}" for phi, rate, t in states.tolist()]
    return subprocess.run([str(evaluator)], input="\n".join(lines) + "\n", capture_output=True, text=True)


CASES = [  # (material, effects, preset, conductivity)
    (Material(5e-4, 2500.0, 0.9, 0.5, youngs_modulus=6.3e10), "all", "default", CONDUCTIVITY_MODELS[0]),
    (Material(1e-3, 2650.0, 0.7, 0.3, youngs_modulus=1e7), "all", "calibrated", CONDUCTIVITY_MODELS[0]),
    (
        Material(2e-4, 1050.0, 0.8, 0.1, youngs_modulus=3e9),
        "friction+compliance",
        "default",
        CONDUCTIVITY_MODELS[1],
    ),
    (
        Material(5e-4, 2500.0, 0.9, 0.5),
        "pairDistribution+friction+correlation",
        "default",
        CONDUCTIVITY_MODELS[0],
    ),
]


@pytest.mark.parametrize(("material", "effects", "preset", "kappa_row"), CASES)
def test_state_at_given_temperature_cpp_equals_python(
    evaluator: Path, material: Material, effects: str, preset: str, kappa_row: str
) -> None:
    """Every term of the T equation at 300 random (φ, u', T) agrees within CROSS_TOLERANCE."""
    model = CompliantSpheres(material, effects, Closures.of_preset(preset))
    rng = np.random.default_rng(30)
    compliant = model.effects.compliance
    top = model.phic + 0.03 if compliant else model.phic - 1e-3
    phi = rng.uniform(0.0, top, 300)
    phi[:2] = [0.0, min(model.phic, top)]
    rate = 10.0 ** rng.uniform(-3.0, 3.0, phi.size)
    temperature = (rate * material.sigma) ** 2 * 10.0 ** rng.uniform(-6.0, 6.0, phi.size)
    temperature[::17] = 0.0
    states = np.column_stack([phi, rate, temperature])
    head = f"{material.sigma!r} {material.rho_p!r} {material.e!r} {material.mu!r} {material.beta0!r} "
    modulus = material.youngs_modulus or float("nan")
    head += f"{modulus!r} {effects} {preset} {kappa_row}"
    done = run_cpp(evaluator, head, states)
    assert done.returncode == 0, done.stderr + done.stdout
    rows = np.array([[float(v) for v in line.split()] for line in done.stdout.splitlines()])
    assert rows.shape == (phi.size, len(OUTPUTS) + 1)
    python = evaluate_at_temperature(model, phi, temperature, rate, kappa_row)
    worst = 0.0
    for column, name in enumerate(OUTPUTS):
        for cpp_value, py_value in zip(rows[:, column], getattr(python, name), strict=True):
            difference = relative_difference(float(cpp_value), float(py_value))
            assert difference <= CROSS_TOLERANCE, (name, cpp_value, py_value)
            worst = max(worst, difference)
    assert rows[:, -1].astype(int).tolist() == python.jammed.astype(int).tolist()
    assert worst < 1e-12, worst


def test_at_the_local_temperature_the_state_is_the_local_one(evaluator: Path) -> None:
    """At the local solve's T (simple shear and compression) the C++ state is the local model's."""
    material = Material(5e-4, 2500.0, 0.9, 0.5, youngs_modulus=6.3e10)
    model = CompliantSpheres(material, "all")
    phi = np.array([0.3, 0.55, 0.58, 0.6])
    rate = np.array([10.0, 50.0, 3.0, 1.0])
    local = model.evaluate(phi, rate, np.zeros_like(phi))
    head = f"{material.sigma!r} 2500.0 0.9 0.5 0.0 6.3e10 all default GarzoDufty1999Dense"
    done = run_cpp(evaluator, head, np.column_stack([phi, rate, local.T]))
    assert done.returncode == 0, done.stderr
    rows = np.array([[float(v) for v in line.split()] for line in done.stdout.splitlines()])
    for column, name in ((0, "p"), (1, "s"), (4, "Gamma"), (6, "L"), (8, "p_prime")):
        for cpp_value, local_value in zip(rows[:, column], getattr(local, name), strict=True):
            assert relative_difference(float(cpp_value), float(local_value)) <= CROSS_TOLERANCE, name
    # production = Γ at the local T (the balance the local solve holds)
    np.testing.assert_allclose(rows[:, 2], rows[:, 4], rtol=1e-12)


def test_bad_temperature_and_conductivity_are_named(evaluator: Path) -> None:
    """A negative T and an unknown conductivity row: the core's InputError names them and their range."""
    head = "5e-4 2500 0.9 0.5 0 6.3e10 all default GarzoDufty1999Dense"
    done = run_cpp(evaluator, head, np.array([[0.5, 1.0, -1.0]]))
    assert done.returncode == 1 and "T = -1 is out of range; admissible: 0 <= T < inf" in done.stdout
    done = run_cpp(evaluator, head.replace("GarzoDufty1999Dense", "Fourier"), np.array([[0.5, 1.0, 1.0]]))
    assert done.returncode == 1 and "conductivity = 'Fourier' is out of range" in done.stdout, done.stdout
    assert "GarzoDufty1999Dense or elastic" in done.stdout
