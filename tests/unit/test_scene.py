"""Scene files: validation, defaults, and the copy a case carries (round trip)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.scenes import load_scene, scene_from_dict, scene_kind
from compliant_spheres.scenes.scene_file import scene_to_toml


def test_tutorial_scene_round_trips(project_root: Path) -> None:
    """scene → TOML → scene gives the same scene (every section, kn from kappa_star)."""
    scene = load_scene(project_root / "tutorials" / "homogeneousShear" / "scene.toml")
    again = scene_from_dict(tomllib.loads(scene_to_toml(scene)))
    assert again == scene
    assert scene.kappa_star == pytest.approx(1e5, rel=1e-12)
    assert scene.flow.phi == 0.60 and scene.flow.shear_rate == pytest.approx(10.0)


def test_unknown_kind_and_section() -> None:
    """Unknown kinds and sections are named with the known ones."""
    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kn": 1.0}
    with pytest.raises(ValueError, match=r"scene.kind = 'vortex' .*homogeneousShear"):
        scene_from_dict({"scene": {"kind": "vortex"}, "material": material})
    with pytest.raises(ValueError, match=r"unknown section \[meshes\]"):
        scene_from_dict({"material": material, "meshes": {}})
    with pytest.raises(ValueError, match=r"flow.phi = 1.2 is out of range"):
        scene_from_dict({"material": material, "flow": {"phi": 1.2}})
    with pytest.raises(ValueError, match=r"material.kn = None .*compliance"):
        scene_from_dict({"material": {"sigma": 1e-3, "rho_p": 2.0, "e": 0.7, "mu": 0.5}})


def test_outer_correctors_reach_fv_solution() -> None:
    """[numerics] outer_correctors = N writes N outer correctors, each correcting the particle model
    (turbOnFinalIterOnly false); absent, the stock PIMPLE; out of range, a ValueError naming it."""
    from compliant_spheres.scenes.case_files import fv_solution

    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "youngs_modulus": 6.3e10}
    scene = scene_from_dict({"material": material, "numerics": {"outer_correctors": 6}})
    assert fv_solution(scene.numerics)["PIMPLE"]["nOuterCorrectors"] == 6
    assert fv_solution(scene.numerics)["PIMPLE"]["turbOnFinalIterOnly"] == "false"
    assert scene_from_dict(tomllib.loads(scene_to_toml(scene))) == scene
    stock = fv_solution(scene_from_dict({"material": material}).numerics)["PIMPLE"]
    assert stock["nOuterCorrectors"] == 3 and "turbOnFinalIterOnly" not in stock
    for bad in (0, 51, 2.5, True, "6"):
        with pytest.raises(ValueError, match=r"numerics.outer_correctors = .*integer"):
            scene_from_dict({"material": material, "numerics": {"outer_correctors": bad}})


def test_momentum_form_reaches_fv_solution() -> None:
    """[numerics] momentum = "face" writes PIMPLE faceMomentum yes (twoPhaseEulerFoam's pUf); "cell"
    or unset writes nothing (its pU, as before), and the scene's copy round-trips; other values are
    refused by name with the admissible ones."""
    from compliant_spheres.scenes.case_files import fv_solution

    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "youngs_modulus": 6.3e10}
    face = scene_from_dict({"material": material, "numerics": {"momentum": "face"}})
    assert fv_solution(face.numerics)["PIMPLE"]["faceMomentum"] == "yes"
    assert scene_from_dict(tomllib.loads(scene_to_toml(face))) == face
    for numerics in ({"momentum": "cell"}, {}):
        pimple = fv_solution(scene_from_dict({"material": material, "numerics": numerics}).numerics)["PIMPLE"]
        assert "faceMomentum" not in pimple
    assert "momentum" not in scene_to_toml(scene_from_dict({"material": material}))  # sweeps' hashes kept
    for bad in ("faces", ""):
        with pytest.raises(ValueError, match=r'numerics.momentum = .* admissible: unset, "cell", "face"'):
            scene_from_dict({"material": material, "numerics": {"momentum": bad}})


def test_adaptive_time_step_reaches_control_dict() -> None:
    """[numerics] max_courant writes OpenFOAM's adjustTimeStep with maxCo and maxDeltaT, the written
    times exact (adjustableRunTime); absent, a fixed step as before; bad values are named."""
    from compliant_spheres.scenes.case_files import control_dict

    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "youngs_modulus": 6.3e10}
    fixed = control_dict(scene_from_dict({"material": material}))
    assert (fixed["adjustTimeStep"], fixed["writeControl"]) == ("no", "runTime") and "maxCo" not in fixed
    numerics = {"delta_t": 1e-4, "max_courant": 0.5, "max_delta_t": 5e-4}
    scene = scene_from_dict({"material": material, "numerics": numerics})
    adaptive = control_dict(scene)
    assert adaptive["adjustTimeStep"] == "yes" and adaptive["writeControl"] == "adjustableRunTime"
    assert (adaptive["maxCo"], adaptive["maxDeltaT"], adaptive["deltaT"]) == (0.5, 5e-4, 1e-4)
    assert scene_from_dict(tomllib.loads(scene_to_toml(scene))) == scene
    default_cap = scene_from_dict({"material": material, "numerics": {"delta_t": 2e-4, "max_courant": 1}})
    assert control_dict(default_cap)["maxDeltaT"] == 2e-4  # by default the step only shrinks
    bad = (
        ({"max_courant": 0.0}, r"numerics.max_courant = 0.0 is out of range; admissible: 0 < max_courant"),
        ({"max_courant": 11.0}, r"numerics.max_courant = 11.0 is out of range"),
        ({"max_delta_t": 1e-3}, r"numerics.max_delta_t = 0.001 needs numerics.max_courant"),
        ({"max_courant": 1.0, "max_delta_t": 1e-5}, r"numerics.max_delta_t = 1e-05 .*>= delta_t"),
        ({"max_courant": 1.0, "max_delta_t": -1.0}, r"numerics.max_delta_t = -1.0 is out of range"),
        ({"max_courant": 1.0, "max_alpha_courant": 0.5}, r"numerics.max_alpha_courant = 0.5 .*no maxAlphaCo"),
    )
    for values, message in bad:
        with pytest.raises(ValueError, match=message):
            scene_from_dict({"material": material, "numerics": {"delta_t": 1e-4, **values}})


def test_a_fixed_step_must_land_on_the_written_times() -> None:
    """A fixed step that does not fit a whole number of times into write_interval or end_time is
    refused by name (OpenFOAM would write at 0.3999 s and never reach 0.4 s); an adaptive step lands."""
    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "youngs_modulus": 6.3e10}
    numerics = {"delta_t": 3e-4, "end_time": 0.4, "write_interval": 0.02}
    with pytest.raises(
        ValueError, match=r"numerics.delta_t = 0.0003 .*write_interval = 0.02 is 66.6667 steps"
    ):
        scene_from_dict({"material": material, "numerics": numerics})
    with pytest.raises(ValueError, match=r"end_time = 0.0004 is 1.33333 steps"):
        scene_from_dict({"material": material, "numerics": {"delta_t": 3e-4, "end_time": 4e-4}})
    assert scene_from_dict(
        {"material": material, "numerics": {**numerics, "max_courant": 0.5}}
    ).numerics.adaptive
    assert scene_from_dict({"material": material, "numerics": {**numerics, "delta_t": 4e-4}})
    rounded = scene_from_dict({"material": material, "numerics": {**numerics, "elastic_courant": 1.0}})
    steps = 0.02 / rounded.numerics.delta_t  # the elastic step, rounded to whole steps per write
    assert steps == pytest.approx(round(steps), rel=1e-9)


def test_elastic_courant_caps_the_adaptive_step() -> None:
    """With max_courant, elastic_courant = C caps the adaptive step (maxDeltaT and the first step) at C
    elastic crossing times of a cell, instead of fixing the step."""
    from compliant_spheres.model.stiffness import elastic_wave_speed

    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "youngs_modulus": 1e7}
    numerics = {"delta_t": 1e-4, "max_courant": 0.5, "elastic_courant": 0.5, "end_time": 0.1}
    raw = {"scene": {"kind": "settlingColumn"}, "material": material, "numerics": numerics}
    scene = scene_from_dict({**raw, "mesh": {"cells_across": 30, "cells_along": 1}})
    crossing = scene.flow.height / 30 / elastic_wave_speed(1e7, 2500.0)
    assert scene.numerics.max_delta_t == pytest.approx(0.5 * crossing, rel=1e-12)
    assert scene.numerics.delta_t == scene.numerics.max_delta_t and scene.numerics.adaptive


def test_gas_energy_is_a_choice() -> None:
    """[fluid] energy: the enthalpy form by default (the internal-energy form's phase-2 pressure
    work has the wrong sign in v1912), Debian's internal-energy form on request, else a ValueError."""
    from compliant_spheres.scenes.case_files import fluid_properties

    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "youngs_modulus": 6.3e10}
    default = scene_from_dict({"material": material})
    assert default.fluid.energy is None
    assert fluid_properties(default)["thermoType"]["energy"] == "sensibleEnthalpy"
    scene = scene_from_dict({"material": material, "fluid": {"energy": "sensibleInternalEnergy"}})
    assert fluid_properties(scene)["thermoType"]["energy"] == "sensibleInternalEnergy"
    assert scene_from_dict(tomllib.loads(scene_to_toml(scene))) == scene
    with pytest.raises(ValueError, match=r"fluid.energy = 'enthalpy' is out of range; admissible: "):
        scene_from_dict({"material": material, "fluid": {"energy": "enthalpy"}})


def test_homogeneous_shear_keeps_the_internal_energy_gas(tmp_path: Path) -> None:
    """homogeneousShear, where α never changes, writes Debian's internal-energy gas unless the scene
    names a form (it keeps the cells closer to the reference); the other kinds the enthalpy form."""
    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kn": 1.0}
    for energy, written in ((None, "sensibleInternalEnergy"), ("sensibleEnthalpy", "sensibleEnthalpy")):
        fluid = {} if energy is None else {"energy": energy}
        scene = scene_from_dict({"scene": {"kind": "homogeneousShear"}, "material": material, "fluid": fluid})
        case = tmp_path / str(energy)
        scene_kind(scene.kind).write_case(scene, case)
        assert f"energy {written};" in (case / "constant" / "thermophysicalProperties.air").read_text()
    column = scene_from_dict({"scene": {"kind": "settlingColumn"}, "material": material})
    scene_kind(column.kind).write_case(column, tmp_path / "column")
    text = (tmp_path / "column" / "constant" / "thermophysicalProperties.air").read_text()
    assert "energy sensibleEnthalpy;" in text


def test_a_liquid_is_a_choice(tmp_path: Path) -> None:
    """[fluid] density (with mu) makes the fluid a liquid: OpenFOAM's perfectFluid holding that
    density at the cases' 1e5 Pa and 300 K, its phase named liquid in every file; shearedBed's
    bed_depth puts it above a bed whose top is free; bad values are ValueErrors naming the key."""
    from compliant_spheres.scenes.case_files import LIQUID_GAS_CONSTANT, fluid_properties
    from compliant_spheres.scenes.kinds.sheared_bed.case import static_bed, write_case
    from compliant_spheres.scenes.kinds.static_bed import fluid_density

    material = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "youngs_modulus": 6.3e10}
    raw = {
        "scene": {"kind": "shearedBed"},
        "material": material,
        "fluid": {"density": 1260.0, "mu": 1.0},
        "flow": {"gap": 0.015, "bed_depth": 0.01},
        "mesh": {"cells_across": 30, "cells_along": 1},
    }
    scene = scene_from_dict(raw)
    assert scene.fluid.phase == "liquid" and fluid_density(scene) == 1260.0
    assert scene_from_dict(tomllib.loads(scene_to_toml(scene))) == scene
    liquid = fluid_properties(scene)
    assert liquid["thermoType"]["equationOfState"] == "perfectFluid"
    state = liquid["mixture"]["equationOfState"]
    assert state["R"] == LIQUID_GAS_CONSTANT
    assert state["rho0"] + 1e5 / (state["R"] * 300.0) == pytest.approx(1260.0, rel=1e-14)  # ρ0 + p/(R T)
    phi = static_bed(scene)
    assert np.all(phi[:20] > scene.reference().phic) and np.all(phi[20:] == 0.0)  # the bed, the liquid
    write_case(scene, tmp_path)
    assert (tmp_path / "0" / "alpha.liquid").is_file() and not (tmp_path / "0" / "alpha.air").exists()
    assert "(particles in liquid)" in (tmp_path / "constant" / "phaseProperties").read_text()
    air = scene_from_dict({"material": material})
    assert air.fluid.phase == "air" and fluid_properties(air)["thermoType"]["equationOfState"] == "perfectGas"
    with pytest.raises(ValueError, match=r"fluid.density .*needs fluid.mu"):
        scene_from_dict({**raw, "fluid": {"density": 1260.0}})
    with pytest.raises(ValueError, match=r"fluid.density = -1.0 is out of range; admissible: > 0"):
        scene_from_dict({**raw, "fluid": {"density": -1.0, "mu": 1.0}})
    with pytest.raises(
        ValueError, match=r"flow.bed_depth = 0.02 is out of range; admissible: 0 < bed_depth < gap"
    ):
        scene_from_dict({**raw, "flow": {"gap": 0.015, "bed_depth": 0.02}})
