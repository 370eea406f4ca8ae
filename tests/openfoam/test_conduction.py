"""The conduction effect in the OpenFOAM model (issue 30): T from its balance, solved in correct().

- Homogeneous shear (∇T = 0, adiabatic walls): with conduction on, the fields are the local model's to
  round-off, collisional and jammed (the balance's steady state is the local solve's).
- The chute on a bumpy base: started from the 1-D chute with conduction (conduction_reference.py), the
  CFD stays on it (bumpyBaseTemperature at the base, no flux at the free surface).
- A layer below h_stop comes to rest (the local model keeps it flowing); a 2-rank chute equals the
  serial one as closely as the local model's does; the glass column at glass's E comes to rest.
- Bad input: conduction alone, `conductivity` without conduction or unknown, a base restitution out of
  range, Theta's file missing: FOAM FATAL (IO) ERRORs naming the keyword and its range.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from foam_helpers import Run, run
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import run_hard_case
from compliant_spheres.harness.pipeline import prepare_case, run_scene
from compliant_spheres.model.radial_distribution import radial_distribution
from compliant_spheres.openfoam.read import read_fields, time_folders
from compliant_spheres.scenes import load_scene, scene_from_dict
from compliant_spheres.scenes.kinds.inclined_chute.check import compare_case
from compliant_spheres.scenes.schema import Parallel

HARD_CASES = Path(__file__).resolve().parents[1] / "hard_cases"
SHEAR = {
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5},
    "flow": {"wall_velocity": 0.1, "gap": 0.01},
    "numerics": {"delta_t": 1e-4, "end_time": 0.005},
}
SHEAR_STATES = {
    "collisional": ({"kappa_star": 1e5}, 0.52),
    "jammed": ({"kappa_star": 1e9}, 0.61),
}
# Glass-like beads (e, μ of Silbert et al. 2001's chute, docs/model-notes.md "Conduction") on soft
# contacts (kn = 1000 N/m as tutorials/inclinedChute), a 10 σ layer at 25°
CHUTE = {
    "scene": {"name": "chute", "kind": "inclinedChute"},
    "material": {"sigma": 5e-4, "rho_p": 2500.0, "e": 0.9, "mu": 0.5, "kn": 1000.0},
    "model": {"effects": "all+conduction", "full_pressure_gradient": "on"},
    "flow": {"theta": 25.0, "depth": 0.005, "height": 0.00625},
    "mesh": {"cells_across": 40, "cells_along": 1},
    "numerics": {"delta_t": 5e-5, "end_time": 0.05, "write_interval": 0.025},
}


def shear_scene(state: str, effects: str) -> object:
    """A homogeneous-shear scene in one regime, with the given effects."""
    material, phi = SHEAR_STATES[state]
    raw = {section: dict(values) for section, values in SHEAR.items()}
    raw["material"].update(material)
    raw["flow"]["phi"] = phi
    raw["model"] = {"effects": effects, "nu_max": 1e6}
    raw["scene"] = {"name": f"{state}-{effects.replace('+', '-')}"}
    return scene_from_dict(raw)


@pytest.mark.parametrize("state", list(SHEAR_STATES))
def test_homogeneous_shear_with_conduction_is_the_local_state(
    state: str, tmp_path: Path, foam_env: dict
) -> None:
    """∇T = 0: α, T, p and ν with conduction equal the local model's run to 1e-10 relative."""
    local = run_scene(shear_scene(state, "all"), tmp_path / "local")
    conducting = run_scene(shear_scene(state, "all+conduction"), tmp_path / "conduction")
    assert local.check.passed and conducting.check.passed, conducting.check.table()
    log = (tmp_path / "conduction" / "log.twoPhaseEulerFoam").read_text()
    assert "compliantSpheres: conduction on, conductivity GarzoDufty1999Dense" in log
    assert re.search(r"conduction-set cells 0 of 80 with grains", log), (
        "a homogeneous cell departed from the local T"
    )
    a, b = read_fields(tmp_path / "local"), read_fields(tmp_path / "conduction")
    for name in ("alpha", "T", "p", "nut"):
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), rtol=1e-10, atol=0, err_msg=name)
    kappa = (tmp_path / "conduction" / b.time / "kappa.particles").read_text()
    assert "internalField   uniform" in kappa or "internalField   nonuniform" in kappa


def test_chute_with_conduction_stays_on_the_1d_solution(tmp_path: Path, foam_env: dict) -> None:
    """40 cells, 0.05 s from the 1-D chute with conduction: φ and u within 0.5 %, T within 7 % of T(0) and
    p within 6.5 % of p(0), at the base cells (first order in the cell size: 80 cells halve them;
    docs/model-notes.md "Conduction")."""
    scene = scene_from_dict(CHUTE)
    outcome = run_scene(scene, tmp_path / "chute", tolerance=0.02)
    comparison = compare_case(tmp_path / "chute", scene, read_fields(tmp_path / "chute"), 0.02)
    d = comparison.deviations
    assert d["phi"] < 0.005 and d["u"] < 0.005 and d["T"] < 0.07 and d["p"] < 0.065, comparison.table()
    assert outcome.run is not None
    theta = (tmp_path / "chute" / "0" / "Theta.particles").read_text()
    assert "bumpyBaseTemperature" in theta and "restitution" in theta


def bad_case(tmp_path: Path, name: str) -> Path:
    """A written homogeneous-shear case with conduction (meshed), to edit."""
    case = prepare_case(shear_scene("collisional", "all+conduction"), tmp_path / name)
    return case


def solve(case: Path, env: dict) -> Run:
    """blockMesh and twoPhaseEulerFoam in the case (the solver's run)."""
    assert run(["blockMesh"], case, env).returncode == 0
    return run(["twoPhaseEulerFoam"], case, env)


EFFECTS = re.compile(r"effects\s*\([^)]*\);")


def set_effects(case: Path, entries: str) -> None:
    """Replace compliantSpheresCoeffs' effects entry by the given entries."""
    path = case / "constant" / "turbulenceProperties.particles"
    text = path.read_text()
    assert EFFECTS.search(text), path
    path.write_text(EFFECTS.sub(entries, text, count=1))


BAD_CONDUCTION = {
    "conduction-alone": (
        "effects (conduction);",
        "effects = (conduction) is out of range; admissible: conduction together with the local effects",
    ),
    "conductivity-without-conduction": (
        "effects (all); conductivity elastic;",
        "conductivity is given but conduction is off; admissible: conductivity only with conduction",
    ),
    "conductivity-unknown": (
        "effects (all conduction); conductivity Fourier;",
        "conductivity = 'Fourier' is out of range; admissible: GarzoDufty1999Dense or elastic",
    ),
}


@pytest.mark.parametrize("name", list(BAD_CONDUCTION))
def test_bad_conduction_input_is_named(name: str, tmp_path: Path, foam_env: dict) -> None:
    """A FOAM FATAL IO ERROR naming the keyword and its admissible range; no time step written."""
    entries, message = BAD_CONDUCTION[name]
    case = bad_case(tmp_path, name)
    set_effects(case, entries)
    done = solve(case, foam_env)
    assert done.returncode != 0
    assert "FOAM FATAL IO ERROR" in done.output and message in done.output, done.output[-2000:]
    assert not (case / "0.0001").exists()


def test_bad_base_restitution_and_missing_theta_are_named(tmp_path: Path, foam_env: dict) -> None:
    """bumpyBaseTemperature's restitution outside (0, 1]; no 0/Theta.particles with conduction on."""
    case = bad_case(tmp_path, "restitution")
    path = case / "0" / "Theta.particles"
    wall = "type zeroGradient;"
    assert wall in path.read_text()
    path.write_text(path.read_text().replace(wall, "type bumpyBaseTemperature; restitution 1.5;", 1))
    done = solve(case, foam_env)
    assert done.returncode != 0 and "FOAM FATAL IO ERROR" in done.output
    assert "restitution = 1.5 is out of range; admissible: 0 < restitution <= 1" in done.output
    case = bad_case(tmp_path, "missing")
    (case / "0" / "Theta.particles").unlink()
    done = solve(case, foam_env)
    assert done.returncode != 0 and "Theta.particles" in done.output


# 24°: h_stop of these beads is 4.18 σ by the 1-D chute with conduction (conduction_reference.h_stop,
# 2026-12-24); the local model flows at any depth above its stopping angle, 22.6°
BELOW_H_STOP = {
    **CHUTE,
    "flow": {"theta": 24.0, "depth": 0.00125, "height": 0.0015},  # 2.5 σ
    "mesh": {"cells_across": 12, "cells_along": 1},
    "numerics": {"delta_t": 1e-4, "end_time": 0.2, "write_interval": 0.1},
}


def test_layer_below_h_stop_comes_to_rest(tmp_path: Path, foam_env: dict) -> None:
    """A 2.5 σ layer at 24° (h_stop 4.18 σ), started from the local model's flow: with conduction it stops
    (u below 1e-3 (g h)^½ and T below 1e-6 g h after 0.2 s; it stops between 0.1 and 0.15 s); the local
    model keeps it flowing on its steady solution (0.05 s)."""
    stopping = scene_from_dict(BELOW_H_STOP)
    run_scene(stopping, tmp_path / "conduction", tolerance=1e-3)
    rest = compare_case(tmp_path / "conduction", stopping, read_fields(tmp_path / "conduction"))
    assert rest.reference.u[-1] == 0.0  # the 1-D chute with conduction: no steady flow, a layer at rest
    # (its p is issue 32's: a static bed's p at this E is not its weight yet, so φ and p are not judged)
    assert rest.deviations["u"] < 1e-3 and rest.deviations["T"] < 1e-6, rest.table()
    local = scene_from_dict(
        {
            **BELOW_H_STOP,
            "model": {**CHUTE["model"], "effects": "all"},
            "numerics": {"delta_t": 5e-5, "end_time": 0.05, "write_interval": 0.025},
        }
    )
    run_scene(local, tmp_path / "local", tolerance=0.02)
    flowing = compare_case(tmp_path / "local", local, read_fields(tmp_path / "local"))
    speed = flowing.reference.u[-1]  # the local model's steady surface velocity, where conduction's started
    assert speed > 0.01 * (9.81 * 0.00125) ** 0.5 and flowing.deviations["u"] < 0.05, flowing.table()
    stopped = float(np.max(rest.fields.U[0][rest.fields.alpha > 0.1]))
    assert stopped < 0.01 * speed, (stopped, speed)


def test_two_rank_chute_with_conduction_equals_serial(tmp_path: Path, foam_env: dict) -> None:
    """The chute decomposed across the layer (2 ranks): T's flux crosses the processor boundary. After 10
    steps α in the layer within 1e-9 of the serial run, T and p within 2e-8 of their largest value, U
    within 1e-9 of the surface speed. The ranks' linear solvers round differently: the local model's
    chute differs by as much (2026-12-24: α 1.9e-10, T 1.9e-8, p 1.1e-9; with conduction 1.6e-10,
    5.1e-9, 2.2e-9), more than homogeneous shear's 1e-10, where every cell is alike."""
    serial = scene_from_dict(
        {**CHUTE, "numerics": {"delta_t": 5e-5, "end_time": 5e-4, "write_interval": 2.5e-4}}
    )
    parallel = replace(serial, parallel=Parallel(ranks=2))
    run_scene(serial, tmp_path / "serial")
    run_scene(parallel, tmp_path / "parallel")
    assert (tmp_path / "parallel" / "processor1").is_dir()
    # every written time is reconstructed, not only the latest
    assert time_folders(tmp_path / "parallel") == time_folders(tmp_path / "serial") == ["0.00025", "0.0005"]
    a, b = read_fields(tmp_path / "serial"), read_fields(tmp_path / "parallel")
    assert a.time == b.time
    layer = a.alpha > 0.1
    np.testing.assert_allclose(b.alpha[layer], a.alpha[layer], rtol=1e-9, atol=0)
    for name in ("T", "p"):
        x, y = getattr(a, name), getattr(b, name)
        assert float(np.max(np.abs(y - x)) / np.max(np.abs(x))) < 2e-8, name
    np.testing.assert_allclose(b.U, a.U, rtol=0, atol=1e-9 * float(np.max(np.abs(a.U[0]))))


def test_glass_column_with_conduction_comes_to_rest(tmp_path: Path, foam_env: dict) -> None:
    """The glass column (hard case, E = 63 GPa, adaptive step as in test_adaptive_time_step.py) with
    conduction, the floor a bumpy base of the grains' ε: at rest on glass's static bed (the kind's check:
    φ within 1e-4), the particle volume kept to 1e-7, the bed's particles still."""
    scene = load_scene(HARD_CASES / "glass_settling_column.toml")
    numerics = replace(scene.numerics, outer_correctors=3, max_courant=0.5, max_delta_t=1e-3, end_time=0.3)
    scene = replace(
        scene,
        name="glass_column_conduction",
        numerics=replace(numerics, write_interval=0.05),
        model=replace(scene.model, effects="all+conduction"),
    )
    outcome = run_hard_case(scene, tmp_path / "glass")
    assert outcome.end_time_reached and not outcome.problems, "\n".join(outcome.problems)
    report = check_case(tmp_path / "glass")
    assert report.passed, report.table()
    assert report.max_phi_error < 1e-4 and abs(report.volume_error) < 1e-7
    bed = outcome.fields.alpha >= 0.5 * scene.reference().phic
    assert np.abs(outcome.fields.U[:, bed]).max() < 0.01
    log = (tmp_path / "glass" / "log.twoPhaseEulerFoam").read_text()
    assert (
        "effects all+conduction" in log
        and "bumpyBaseTemperature" in (tmp_path / "glass" / "0" / "Theta.particles").read_text()
    )


def test_jammed_plug_under_a_sheared_layer_with_conduction(tmp_path: Path, foam_env: dict) -> None:
    """Hard case (3) with conduction: stable to the end; T diffuses from the sheared layer into the plug
    (its bottom cell's T ≥ 1e6 × the local model's, which is round-off there), so the network's stress
    c_η σ u' p_el/T^½ is no longer rate-independent and the plug creeps, the faster the nearer the layer
    (u rising monotonically with height); the kind's check then finds no still plug (a FAIL by name)."""
    base = load_scene(HARD_CASES / "jammed_plug_sheared_bed.toml")
    local = run_hard_case(base, tmp_path / "local")
    scene = replace(base, name="plug_conduction", model=replace(base.model, effects="all+conduction"))
    outcome = run_hard_case(scene, tmp_path / "conduction")
    # the one problem the runner reports is the check's: no still plug (nothing non-finite, no crash)
    assert outcome.end_time_reached and len(outcome.problems) == 1, "\n".join(outcome.problems)
    assert (
        outcome.problems[0].startswith("differs from the reference") and "plug cells" in outcome.problems[0]
    )
    assert local.check.passed and local.check.plug_cells >= 3
    fields = outcome.fields
    assert np.all(np.isfinite(fields.T)) and fields.T[0] >= 1e6 * max(local.fields.T[0], 1e-300)
    assert fields.T[0] > 1e-9
    u = fields.U[0]
    assert np.all(np.diff(u) > 0) and u[0] < 1e-3 * scene.flow.wall_velocity
    assert not outcome.check.passed and outcome.check.plug_cells == 0


def test_johnson_jackson_theta_runs_as_the_flat_frictional_wall(tmp_path: Path, foam_env: dict) -> None:
    """Debian's JohnsonJacksonParticleTheta (the flat frictional wall) runs with the model's conduction:
    it reads our kappa, gs0 and alphaMax. Its face value is its mixed condition's at our fields,
    f refValue + (1 − f) T_P, refValue = (2/3) k |u_w|²/(1 − e_w²), f = c/(c + δ),
    c = π α g0 (1 − e_w²) (3 T_P)^½/(4 κ alphaMax) (Johnson & Jackson 1987), to round-off."""
    specularity, restitution, alpha_max = 0.05, 0.9, 0.65
    raw = {
        "scene": {"name": "flat", "kind": "homogeneousShear"},
        "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5},
        "model": {"effects": "pairDistribution+friction+correlation+conduction"},  # rigid, collisional
        "flow": {"phi": 0.5, "wall_velocity": 0.1, "gap": 0.01},
        "mesh": {"cells_across": 20, "cells_along": 1},
        "numerics": {"delta_t": 1e-4, "end_time": 5e-4},
    }
    scene = scene_from_dict(raw)
    case = prepare_case(scene, tmp_path / "case")
    velocity = ParsedParameterFile(str(case / "0" / "U.particles"))
    velocity["boundaryField"]["bottom"] = {
        "type": "JohnsonJacksonParticleSlip",
        "specularityCoefficient": specularity,
        "value": "uniform (0 0 0)",
    }
    velocity.writeFile()
    theta = ParsedParameterFile(str(case / "0" / "Theta.particles"))
    theta["boundaryField"]["bottom"] = {
        "type": "JohnsonJacksonParticleTheta",
        "restitutionCoefficient": restitution,
        "specularityCoefficient": specularity,
        "value": theta["internalField"],
    }
    theta.writeFile()
    turbulence = ParsedParameterFile(str(case / "constant" / "turbulenceProperties.particles"))
    turbulence["RAS"]["kineticTheoryCoeffs"] = {"alphaMax": alpha_max}
    turbulence.writeFile()
    done = solve(case, foam_env)
    assert done.returncode == 0, done.output[-3000:]
    fields = read_fields(case)
    folder = case / fields.time
    wall = ParsedParameterFile(str(folder / "Theta.particles"))["boundaryField"]["bottom"]
    assert wall["type"] == "JohnsonJacksonParticleTheta"
    face = float(str(wall["value"]).replace("uniform", "").strip())
    u_wall = ParsedParameterFile(str(folder / "U.particles"))["boundaryField"]["bottom"]["value"]
    slip = float(str(u_wall).replace("uniform", "").strip().strip("()").split()[0])
    kappa_wall = ParsedParameterFile(str(folder / "kappa.particles"))["boundaryField"]["bottom"]["value"]
    kappa = float(str(kappa_wall).replace("uniform", "").strip())
    model = scene.reference()
    phi = float(fields.alpha[0])
    g0 = float(radial_distribution(phi, model.phic, model.closures.radial, model.radial_constants))
    t_cell = fields.T[0]
    c = (
        math.pi
        * fields.alpha[0]
        * g0
        * (1 - restitution**2)
        * math.sqrt(3 * t_cell)
        / (4 * kappa * alpha_max)
    )
    delta = 2 * scene.mesh.cells_across / scene.flow.gap
    fraction = c / (c + delta)
    reference = (2 / 3) * specularity * slip**2 / (1 - restitution**2)
    assert face == pytest.approx(fraction * reference + (1 - fraction) * t_cell, rel=1e-6)
    assert kappa > 0 and 0 < fraction < 1
