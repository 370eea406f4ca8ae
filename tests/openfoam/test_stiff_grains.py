"""Issue 14: real grains in packed regions. A glass column (E = 63 GPa) settles to rest at its own
stiffness and the flow's time step (the model re-evaluated in every outer corrector), and at the
planner's numerical stiffness and the elastic time step, and with the calibrated closures (issue
17), with the real Debian solver."""

from __future__ import annotations

import tomllib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import HardCaseOutcome, run_hard_case
from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.model.stiffness import elastic_wave_speed
from compliant_spheres.openfoam.read import read_fields, time_folders
from compliant_spheres.openfoam.run import RunError
from compliant_spheres.scenes import load_scene, scene_from_dict
from compliant_spheres.scenes.kinds.fluidised_bed.history import BedHistory, bed_history
from compliant_spheres.scenes.schema import Scene

HARD_CASES = Path(__file__).resolve().parents[1] / "hard_cases"
TUTORIALS = Path(__file__).resolve().parents[2] / "tutorials"


def assert_at_rest_on_its_static_bed(
    scene: Scene, outcome: HardCaseOutcome, case: Path, volume_error: float, phi_error: float
) -> None:
    """At rest (bed speeds < 1 cm/s), the particle volume kept, 0 ≤ α ≤ alphaMax, finite, and the bed
    within `phi_error` of the static elastic bed of the stiffness used (the kind's check passes)."""
    assert outcome.end_time_reached and not outcome.problems, "\n".join(outcome.problems)
    fields = outcome.fields
    assert fields.alpha.min() >= 0 and fields.alpha.max() <= 0.65
    bed = (
        fields.alpha >= 0.5 * scene.reference().phic
    )  # the bed, as its top is defined (settling_column.check)
    assert np.abs(fields.U[:, bed]).max() < 0.01  # at rest (above it, the last stragglers still fall)
    cell = scene.flow.height / scene.mesh.cells_across
    volume = fields.alpha.sum() * cell
    assert volume / (scene.flow.phi0 * scene.flow.height) - 1 == pytest.approx(0.0, abs=volume_error)
    report = check_case(case)
    assert report.passed, report.table()
    assert report.max_phi_error < phi_error


@pytest.mark.parametrize("ranks", [1, pytest.param(2, marks=pytest.mark.long)])  # 2 ranks: long
def test_glass_column_settles_at_its_own_stiffness(tmp_path: Path, foam_env: dict, ranks: int) -> None:
    """E = 63 GPa at Δt = 1e-4 s, 315 elastic crossing times, with the model re-evaluated in each of
    4 outer correctors: at rest on glass's static bed, mass kept to 1e-8; on one MPI rank and on two
    (slabs across the column)."""
    scene = load_scene(HARD_CASES / "glass_settling_column.toml")
    scene = replace(scene, parallel=replace(scene.parallel, ranks=ranks))
    assert scene.material.youngs_modulus == 6.3e10 and scene.numerics.outer_correctors == 4
    cell = scene.flow.height / scene.mesh.cells_across
    assert scene.numerics.delta_t > 300 * cell / elastic_wave_speed(6.3e10, scene.material.rho_p)
    outcome = run_hard_case(scene, tmp_path / "glass")
    assert "turbOnFinalIterOnly true" not in (tmp_path / "glass" / "log.twoPhaseEulerFoam").read_text()
    # Volume: measured +1.6e-9 on one rank and +2.5e-9 on two (3e-9 .. 4e-9 at 3 and 6 outer
    # correctors; docs/hard-cases.md section 5a), with the gas's enthalpy form and α's correction
    # solved by PCG; with either alone it was 5e-7 .. 5e-6 (the issue asks 1e-6). φ: within 1.3e-5
    # of glass's bed on one rank, 6e-5 on two (its φ ≈ φc to 1e-8), where the planned stiffness
    # below is off by 5e-4
    assert_at_rest_on_its_static_bed(scene, outcome, tmp_path / "glass", volume_error=1e-8, phi_error=1e-4)


def calibrated_glass_column(tmp_path: Path, onset: str = "") -> Scene:
    """The glass column with `closures = "calibrated"` (and the network onset named, if given)."""
    text = (HARD_CASES / "glass_settling_column.toml").read_text()
    extra = 'closures = "calibrated"\n' + (f'onset = "{onset}"\n' if onset else "")
    text = text.replace('effects = "all"\n', 'effects = "all"\n' + extra)
    path = tmp_path / "calibrated.toml"
    path.write_text(text)
    return load_scene(path)


def test_glass_column_settles_with_the_calibrated_closures(tmp_path: Path, foam_env: dict) -> None:
    """The same column at glass's E with `closures = "calibrated"` (issue 17: the contact network's own
    μ_el makes ν's yield part ∝ 1/u', +∞ at u' = 0 under compression, where the kinetic η's stays
    finite; ν_max caps it): stable at Δt = 1e-4 s, at rest on its static bed (φc(0.5) = 0.5807 of
    the preset), mass kept to 1e-8."""
    scene = calibrated_glass_column(tmp_path)
    assert scene.model.closures == "calibrated" and scene.reference().network_ratio is not None
    outcome = run_hard_case(scene, tmp_path / "glass")
    assert "networkStressRatio exponential" in (tmp_path / "glass" / "log.twoPhaseEulerFoam").read_text()
    # Measured (the constants of 4ae3319): volume +9.2e-10, φ within 3.2e-6 of its static bed,
    # bottom φ = 0.58069, 24 s
    assert_at_rest_on_its_static_bed(scene, outcome, tmp_path / "glass", volume_error=1e-8, phi_error=1e-4)
    assert outcome.fields.alpha.max() == pytest.approx(scene.reference().phic, abs=1e-4)


def test_glass_column_settles_with_the_smoothstep_network_onset(tmp_path: Path, foam_env: dict) -> None:
    """The calibrated column with `onset = "smoothstep"`: the contact network carries the bed from
    φc − w on, where its stiffness (π/8)E·3t² is a small fraction of E's; stable at Δt = 1e-4 s, at
    rest on its static bed at the foot of the onset's ramp, mass kept to 1e-8."""
    scene = calibrated_glass_column(tmp_path, "smoothstep")
    reference = scene.reference()
    assert reference.closures.onset == "smoothstep"
    outcome = run_hard_case(scene, tmp_path / "glass")
    assert "networkOnset smoothstep" in (tmp_path / "glass" / "log.twoPhaseEulerFoam").read_text()
    # Measured (w = 0.01, the constants of 4ae3319): volume −7.5e-9, bottom φ 0.57089 (φc − w =
    # 0.57069), max |φ − φ_ref| 7.8e-5 at the end, 24 s. The bed spans ~1e-4 of φ over its height at
    # the ramp's foot, where it creeps onto its profile under ν_max rather than springing to it
    # (set 10's constants: max |φ − φ_ref| 8.0e-3, 5.1e-5, 6.9e-5 at t = 0.1, 0.2, 0.3 s; with the
    # sharp onset 1.3e-6)
    assert_at_rest_on_its_static_bed(scene, outcome, tmp_path / "glass", volume_error=1e-8, phi_error=2e-4)
    densest = outcome.fields.alpha.max()  # the bottom: at the ramp's foot, below φc
    assert reference.network_onset_phi < densest < reference.network_onset_phi + 5e-4


@pytest.mark.long  # (the default suite's 25 min: ./Alltest -m long)
def test_glass_column_settles_at_the_planned_stiffness(tmp_path: Path, foam_env: dict) -> None:
    """The other route: the planner's softer E (1 % in φ, s/p, T at the bed's p and u') and one
    elastic crossing time per step, with the model in each of 4 outer correctors as at glass's E
    (with the stock PIMPLE this bed over-compacts by 1.3e-2 once the air's energy is right:
    docs/hard-cases.md section 5a); the time step is 100 times the glass's and the bed is the
    static elastic bed of the stiffness used."""
    text = (HARD_CASES / "glass_settling_column.toml").read_text()
    text = text.replace('effects = "all"\n', 'effects = "all"\nstiffness = "plan"\n')
    text = text.replace("outer_correctors = 4\n", "outer_correctors = 4\nelastic_courant = 1.0\n")
    path = tmp_path / "planned.toml"
    path.write_text(text)
    scene = load_scene(path)
    assert scene.model.material_youngs_modulus == 6.3e10 and scene.material.youngs_modulus < 1e-3 * 6.3e10
    assert scene.numerics.outer_correctors == 4
    cell = scene.flow.height / scene.mesh.cells_across
    glass_step = cell / elastic_wave_speed(6.3e10, scene.material.rho_p)
    wave = elastic_wave_speed(scene.material.young, scene.material.rho_p)
    assert scene.numerics.delta_t == pytest.approx(cell / wave, rel=0.01)  # elastic_courant = 1
    assert scene.numerics.delta_t > 100 * glass_step
    outcome = run_hard_case(scene, tmp_path / "glass")
    # Mass: measured 4e-10 (the enthalpy gas, α by PCG; 1.1e-6 with the stock PIMPLE before).
    # φ: measured 5.3e-4 (1.07e-3 with the stock PIMPLE and the internal-energy gas, whose impact
    # over-compacted the bed's lower half in plateaus the yield stress froze); the kind's
    # tolerance is 2e-3
    assert_at_rest_on_its_static_bed(scene, outcome, tmp_path / "glass", volume_error=1e-8, phi_error=1e-3)


def test_glass_at_its_own_stiffness_stops_with_the_cause(tmp_path: Path, foam_env: dict) -> None:
    """At E = 63 GPa and Δt = 1e-4 s (300 crossing times) the bed blows up when it jams: the library
    stops the run at the end of that step naming the cell, the field and the elastic time step,
    and no time folder holds the bad values."""
    text = (HARD_CASES / "glass_settling_column.toml").read_text()
    text = text.replace("outer_correctors = 4\n", "")  # the stock PIMPLE
    # The settledBed tutorial's 50 mm column and nu_max (with the default nu_max, or in 30 mm, it does
    # not blow up but never comes to rest either: cells jam and unjam, 4 to 18 of 50, to the end)
    text = text.replace("height = 0.03", "height = 0.05").replace("cells_across = 30", "cells_across = 50")
    text = text.replace('effects = "all"\n', 'effects = "all"\nnu_max = 1e-2\n')
    path = tmp_path / "glass.toml"
    path.write_text(text)
    scene = load_scene(path)
    assert scene.material.youngs_modulus == 6.3e10 and scene.numerics.delta_t == 1e-4
    case = tmp_path / "case"
    with pytest.raises(RunError):
        run_scene(scene, case)
    log = (case / "log.twoPhaseEulerFoam").read_text()
    assert "compliantSpheres: at t = " in log and "outside the admissible range 0 <= alpha < 1" in log
    assert "Likely cause: the time step 0.0001 s is" in log and "elastic wave" in log
    assert 'stiffness = "plan"' in log and "Nothing of this step was written" in log
    assert "turbOnFinalIterOnly false" in log and "outer_correctors" in log  # the other way out
    # and it said so at the start, before the first step: the warning for stiff grains under the stock PIMPLE
    start = log[: log.index("Starting time loop")]
    assert "--> FOAM Warning" in start and "PIMPLE turbOnFinalIterOnly true" in start
    assert time_folders(case) == []  # no time written after 0: it stopped before the first write (0.1 s)


def test_glass_plug_under_a_sheared_liquid(tmp_path: Path, foam_env: dict) -> None:
    """A jammed plug under a sheared layer at glass's own E (630 elastic crossing times a step):
    a 10 mm bed under a liquid the top wall drags, its top free so that its pressure is its weight
    and not the fill of a closed cell. Stable; the bottom cells an unsheared plug (ν = ν_max,
    speeds < 1e-4 of the wall's) under a sheared top; the particle volume kept to round-off; the
    sheared layer about as deep as where the static bed's yield stress η p_el reaches the liquid's
    shear stress μ du/dy."""
    from compliant_spheres.scenes.kinds.couette import cell_centres_y
    from compliant_spheres.scenes.kinds.sheared_bed.case import static_bed, yield_depth

    scene = load_scene(HARD_CASES / "glass_bed_under_sheared_liquid.toml")
    assert scene.material.youngs_modulus == 6.3e10 and scene.fluid.phase == "liquid"
    cell = scene.flow.gap / scene.mesh.cells_across
    assert scene.numerics.delta_t > 600 * cell / elastic_wave_speed(6.3e10, scene.material.rho_p)
    outcome = run_hard_case(scene, tmp_path / "plug")
    assert outcome.end_time_reached and not outcome.problems, "\n".join(outcome.problems)
    assert outcome.check is not None and outcome.check.passed, outcome.check.table()
    fields, wall = outcome.fields, scene.flow.wall_velocity
    y = cell_centres_y(scene)
    bed = y < scene.flow.bed_top
    u = fields.U[0]
    # The bottom half is a plug that does not move (measured: ν = ν_max in cells 2–11, ν > 0.6 ν_max
    # in cells 0–1, speeds ≤ 2.9e-5 of the wall's); the bed's top does (0.13 of the wall's speed)
    capped = fields.nut >= scene.model.nu_max * (1 - 1e-12)
    assert np.count_nonzero(capped[:12]) >= 8 and np.all(fields.nut[:10] > 0.1 * scene.model.nu_max)
    assert np.abs(u[bed][:10]).max() < 1e-4 * wall, u[:10]
    assert u[bed][-1] > 0.05 * wall
    # Volume: measured 2e-12 (the α correction solved by PCG; the smoother left 2.7e-7)
    volume = fields.alpha.sum() / static_bed(scene).sum() - 1
    assert abs(volume) < 1e-9, volume
    # The liquid's shear stress, from its velocity between the bed and the wall (the cells above the
    # bed's particles), and the depth of the sheared layer: the deepest cell faster than 1e-3 of
    # the wall, against the depth where the static bed's yield stress reaches that stress
    liquid = fields.alpha < 1e-6
    slope = np.polyfit(y[liquid], u[liquid], 1)[0]
    stress = scene.fluid.viscosity * slope
    sheared = y[bed & (np.abs(u) > 1e-3 * wall)]
    depth = scene.flow.bed_top - (sheared.min() - 0.5 * cell)
    predicted = yield_depth(scene, stress)
    assert 5.0 < stress < 10.0, stress  # μ U/(gap − bed_depth) = 10 Pa if the bed's top were at rest
    assert abs(depth - predicted) <= 3 * cell, (depth, predicted)


CELL_CONTRAST = pytest.param("cell", marks=pytest.mark.long)  # the defect the face form removes


@pytest.mark.parametrize("momentum", ["face", CELL_CONTRAST])
def test_a_plug_at_the_planned_stiffness_carries_its_weight_in_the_face_form(
    tmp_path: Path, foam_env: dict, momentum: str
) -> None:
    """The plug under a sheared liquid at the planner's E (6.5 MPa): in twoPhaseEulerFoam's face form
    of the momentum balance (`[numerics] momentum = "face"`) the floor carries the bed's buoyant
    weight within 5 % (measured 1.033 at 0.1 s, 1.018 at 0.3 s). Its cell form, the default, holds
    2.2 times the weight: the jammed top's pressure coefficient interpolate(rAU × pPrime) and gravity's
    interpolate(α rAU) differ there (docs/hard-cases.md section 8). Both keep the plug still."""
    from compliant_spheres.scenes.kinds.sheared_bed.check import check_plug

    raw = tomllib.loads((HARD_CASES / "glass_bed_under_sheared_liquid.toml").read_text())
    raw["model"] = {**raw.get("model", {}), "stiffness": "plan"}
    raw["plan"] = {"phi": [0.0, 0.64], "shear_rate": [0.01, 100.0], "pressure": [1.0, 150.0]}
    raw["plan"]["tolerance"] = 0.01
    raw["numerics"] = {**raw["numerics"], "end_time": 0.1, "write_interval": 0.1, "momentum": momentum}
    scene = scene_from_dict(raw)
    assert 5e6 < scene.material.youngs_modulus < 1e7
    case = tmp_path / momentum
    run_scene(scene, case)
    report = check_plug(case, scene, read_fields(case, "0.1"))
    assert report.passed, report.table()
    if momentum == "face":
        assert report.floor_load == pytest.approx(1.0, abs=0.05), report.table()
    else:
        assert report.floor_load > 1.5, report.table()  # measured 2.20: the defect the face form removes


def fluidised_bed(
    tmp_path: Path, inlet: float, particle_model: str, planned: bool, end_time: float
) -> BedHistory:
    """Debian's fluidisedBed, shortened (10 × 60 cells, Δt 2e-4 s), glass beads with all five
    effects, at glass's E or the planner's (`[plan]` p 1 Pa … 20 kPa, 1 %), or the stock model."""
    raw = tomllib.loads((TUTORIALS / "fluidisedBed" / "scene.toml").read_text())
    raw["model"] = {"effects": "all", **({"stiffness": "plan"} if planned else {})}
    raw["plan"] = {"phi": [0.0, 0.64], "shear_rate": [0.01, 100.0], "pressure": [1.0, 2e4], "tolerance": 0.01}
    raw["flow"] = {"inlet_velocity": inlet, "particle_model": particle_model}
    raw["mesh"] = {"cells_across": 10, "cells_along": 60}
    raw["numerics"] = {"delta_t": 2e-4, "end_time": end_time, "write_interval": 0.1}
    scene = scene_from_dict(raw)
    case = tmp_path / f"{particle_model}_{inlet}"
    run_scene(scene, case)
    history = bed_history(case)
    assert history.finite.all() and history.alpha_max.max() <= history.alpha_max_allowed
    return history


def bed_speeds(case: Path) -> np.ndarray:
    """|U.particles| at the last written time in the bed's cells (α > 0.3)."""
    fields = read_fields(case)
    return np.linalg.norm(fields.U, axis=0)[fields.alpha > 0.3]


@pytest.mark.long  # (the default suite's 25 min: ./Alltest -m long)
def test_fluidised_bed_of_glass_with_all_effects(tmp_path: Path, foam_env: dict) -> None:
    """Debian's fluidisedBed with all five effects against the stock kineticTheory, fluidised
    (0.25 m/s, at glass's own E: no cell jams) and below fluidisation (0.02 m/s, at the planned
    stiffness: its packed bed at rest; at glass's own E its cells at φc keep moving at cm/s,
    docs/hard-cases.md section 5a). Measured: centroid 0.314 m against the stock 0.308 m at
    0.25 m/s after 0.2 s; 0.2308 m against 0.2375 m at 0.02 m/s after 0.5 s, our bed's median
    speed 7e-6 m/s (the stock one still compacting at 6 mm/s)."""
    fluidised = fluidised_bed(tmp_path, 0.25, "compliantSpheres", planned=False, end_time=0.2)
    stock = fluidised_bed(tmp_path, 0.25, "kineticTheory", planned=False, end_time=0.2)
    assert fluidised.centroid[-1] > 1.15 * fluidised.centroid[0]  # expanded, as the stock model's
    assert fluidised.centroid[-1] == pytest.approx(stock.centroid[-1], rel=0.1)
    packed = fluidised_bed(tmp_path, 0.02, "compliantSpheres", planned=True, end_time=0.5)
    stock_packed = fluidised_bed(tmp_path, 0.02, "kineticTheory", planned=False, end_time=0.5)
    assert packed.centroid[-1] < packed.centroid[0] and stock_packed.centroid[-1] < stock_packed.centroid[0]
    assert packed.centroid[-1] == pytest.approx(stock_packed.centroid[-1], rel=0.05)
    assert np.median(bed_speeds(tmp_path / "compliantSpheres_0.02")) < 0.01  # at rest
