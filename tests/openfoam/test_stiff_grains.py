"""Issue 14: real grains in packed regions. A glass column (E = 63 GPa) settles to rest at its own
stiffness and the flow's time step (the model re-evaluated in every outer corrector), and at the
planner's numerical stiffness and the elastic time step, with the real Debian solver."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.hard_cases import HardCaseOutcome, run_hard_case
from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.model.stiffness import elastic_wave_speed
from compliant_spheres.openfoam.read import time_folders
from compliant_spheres.openfoam.run import RunError
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.schema import Scene

HARD_CASES = Path(__file__).resolve().parents[1] / "hard_cases"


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


@pytest.mark.parametrize("ranks", [1, 2])
def test_glass_column_settles_at_its_own_stiffness(tmp_path: Path, foam_env: dict, ranks: int) -> None:
    """E = 63 GPa at Δt = 1e-4 s, 315 elastic crossing times, with the model re-evaluated in each of
    4 outer correctors: at rest on glass's static bed, mass kept to 1e-6; on one MPI rank and on two
    (slabs across the column)."""
    scene = load_scene(HARD_CASES / "glass_settling_column.toml")
    scene = replace(scene, parallel=replace(scene.parallel, ranks=ranks))
    assert scene.material.youngs_modulus == 6.3e10 and scene.numerics.outer_correctors == 4
    cell = scene.flow.height / scene.mesh.cells_across
    assert scene.numerics.delta_t > 300 * cell / elastic_wave_speed(6.3e10, scene.material.rho_p)
    outcome = run_hard_case(scene, tmp_path / "glass")
    assert "turbOnFinalIterOnly true" not in (tmp_path / "glass" / "log.twoPhaseEulerFoam").read_text()
    # Volume: measured 5.5e-7 on one rank and 5.4e-7 on two at 4 outer correctors, with α's implicit
    # correction solved by PCG to round-off (6e-6 at 3, 2.4e-7 at 6, 2.7e-7 at 8; docs/hard-cases.md
    # section 5a): what twoPhaseEulerFoam's α equation loses to the compressible air's dgdt terms,
    # which only a converged outer loop makes consistent; the issue asks 1e-6. φ: within 5.2e-5 of
    # glass's bed (its φ ≈ φc to 1e-8; 1.1e-5 on two ranks), where the planned stiffness below is
    # off by 1e-3
    assert_at_rest_on_its_static_bed(scene, outcome, tmp_path / "glass", volume_error=1e-6, phi_error=1e-4)


def test_glass_column_settles_at_the_planned_stiffness(tmp_path: Path, foam_env: dict) -> None:
    """The other route: the planner's softer E (1 % in φ, s/p, T at the bed's p and u') and one
    elastic crossing time per step, with the stock PIMPLE; the time step is 100 times the glass's
    and the bed is the static elastic bed of the stiffness used."""
    text = (HARD_CASES / "glass_settling_column.toml").read_text()
    text = text.replace('effects = "all"\n', 'effects = "all"\nstiffness = "plan"\n')
    text = text.replace("outer_correctors = 4\n", "elastic_courant = 1.0\n")
    path = tmp_path / "planned.toml"
    path.write_text(text)
    scene = load_scene(path)
    assert scene.model.material_youngs_modulus == 6.3e10 and scene.material.youngs_modulus < 1e-3 * 6.3e10
    assert scene.numerics.outer_correctors is None
    cell = scene.flow.height / scene.mesh.cells_across
    glass_step = cell / elastic_wave_speed(6.3e10, scene.material.rho_p)
    wave = elastic_wave_speed(scene.material.young, scene.material.rho_p)
    assert scene.numerics.delta_t == pytest.approx(cell / wave, rel=0.01)  # elastic_courant = 1
    assert scene.numerics.delta_t > 100 * glass_step
    outcome = run_hard_case(scene, tmp_path / "glass")
    # Mass: measured 1.1e-6 here, 6e-7 in the 50 mm column, 3e-7 at half the step (dgdt, above).
    # φ: measured 1.07e-3 with the secant particle-pressure flux (1.3e-4 with the stock tangent flux,
    # whose pPrime jump at the jamming front cushions the arriving grains before they touch: the
    # impact now over-compacts the bed's lower half by 1e-3 in plateaus the yield stress freezes);
    # the kind's tolerance is 2e-3
    assert_at_rest_on_its_static_bed(scene, outcome, tmp_path / "glass", volume_error=2e-6, phi_error=1.5e-3)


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
    capped = fields.nut >= scene.model.nu_max * (1 - 1e-12)
    assert np.count_nonzero(capped[:5]) >= 4, fields.nut[:8]  # the bottom is a plug ...
    assert np.abs(u[bed][:10]).max() < 1e-4 * wall, u[:10]  # ... that does not move
    assert u[bed][-1] > 0.05 * wall  # the bed's top does
    # Volume: measured 1e-11 (the α correction solved by PCG; the smoother left 2.7e-7)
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
