"""CFD hard cases (issue 5): Debian's twoPhaseEulerFoam + compliantSpheres on the scenes of
tests/hard_cases/, each run to its end time with the default controls (Δt = 1e-4 s, the
generated schemes and solvers). For each: finite fields, T ≥ 0, 0 ≤ α ≤ alphaMax, and the log's
counts of jammed, rcp-limited, rigid-limited and ν-capped cells asserted. Hard case (2), the
settling column, is the settledBed tutorial's (tests/tutorials/test_tutorial_settled_bed.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.hard_cases import HardCaseOutcome, reference_counts, run_hard_case
from compliant_spheres.scenes import load_scene

HARD_CASES = Path(__file__).resolve().parents[1] / "hard_cases"  # the scenes of issue 5

HOMOGENEOUS = {
    # scene: the counts every time step must show (cells = 20)
    "glass_jammed_shear": dict(jammed=20, rcpLimited=0, rigidLimited=0, nuCapped=20),
    "restitution_0.99": dict(jammed=0, rcpLimited=0, rigidLimited=0, nuCapped=0),
    "restitution_0.1": dict(jammed=20, rcpLimited=0, rigidLimited=0, nuCapped=0),
    "frictionless_near_rcp": dict(jammed=20, rcpLimited=20, rigidLimited=0, nuCapped=0),
    "rigid_above_phic": dict(jammed=0, rcpLimited=0, rigidLimited=20, nuCapped=0),
}


def run(name: str, tmp_path: Path) -> HardCaseOutcome:
    """Run one scene of tests/hard_cases and assert what every hard case must satisfy."""
    scene = load_scene(HARD_CASES / f"{name}.toml")
    outcome = run_hard_case(scene, tmp_path / name)
    assert outcome.end_time_reached, outcome.problems
    assert not outcome.problems, "\n".join(outcome.problems)
    steps = round(scene.numerics.end_time / scene.numerics.delta_t)
    assert len(outcome.counts) == steps + 1  # construction + every time step
    assert all(step["cells"] == scene.mesh.cells_across * scene.mesh.cells_along for step in outcome.counts)
    assert outcome.largest("maxIterations") < scene.model.max_iterations  # the T solve always converged
    return outcome


@pytest.mark.parametrize("name", list(HOMOGENEOUS))
def test_homogeneous_hard_case(name: str, tmp_path: Path, foam_env: dict) -> None:
    """Cell by cell equal to the reference (1e-4); every step's counts = the reference's counts."""
    outcome = run(name, tmp_path)
    assert outcome.check is not None and outcome.check.passed, outcome.check.table()
    expected = {**HOMOGENEOUS[name], "cells": 20}
    assert reference_counts(outcome.scene) == expected
    for step in outcome.counts:
        assert {key: step[key] for key in expected} == expected, step


def test_glass_like_spheres_are_that_stiff(foam_env: dict) -> None:
    """Hard case (1) is κ* ≈ 1e11 (E = 70 GPa, σ = 1 mm, u' = 10/s), not a softened stand-in."""
    scene = load_scene(HARD_CASES / "glass_jammed_shear.toml")
    assert scene.material.young == 7e10 and scene.flow.shear_rate == pytest.approx(10.0)
    assert 1e11 <= scene.kappa_star <= 3e11


def test_jammed_plug_under_a_sheared_layer(tmp_path: Path, foam_env: dict) -> None:
    """Hard case (3): the bottom of the bed is an unsheared plug with ν = ν_max, the top shears."""
    outcome = run("jammed_plug_sheared_bed", tmp_path)
    scene, fields = outcome.scene, outcome.fields
    assert outcome.final_counts["jammed"] == 20
    capped = fields.nut >= scene.model.nu_max * (1 - 1e-12)
    count = int(np.count_nonzero(capped))
    assert count == outcome.final_counts["nuCapped"]
    assert 3 <= count <= 12, count  # a plug, and a sheared layer above it
    assert np.all(capped[:count]), capped  # the capped cells are the bottom ones, contiguous
    u = fields.U[0]
    wall = scene.flow.wall_velocity
    assert np.all(np.abs(u[:count]) < 1e-4 * wall), u[:count]  # the plug does not move
    assert u[-1] > 0.5 * wall  # the layer under the moving wall does
    assert np.all(fields.T[:count] < 1e-10) and np.all(fields.T[-5:] > 1e-6)
