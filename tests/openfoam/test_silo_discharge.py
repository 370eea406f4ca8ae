"""A shortened silo discharge (issue 32) with the real solver: a 2-D silo of 1 mm glass beads at a
planned-order stiffness (E = 5 MPa), an orifice of 4 cells, 4 D wide and 4 D high.

What any correct run must show (the kind's check, scenes/kinds/silo_discharge/check.py): the fill on
the closed orifice carries its weight (its floor's pressure within 5 % of its buoyant weight), the
orifice opens by stitching (the run goes on through it), the particles' volume leaving the fill
equals what the orifice's faces let through, W reaches a steady window, and the jet stays finite as
φ → 0 below the orifice.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from tutorial_scripts import compare_script

from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.openfoam.read import read_fields, time_folders
from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.kinds.silo_discharge.case import silo_mesh
from compliant_spheres.scenes.kinds.silo_discharge.check import BALANCE_TOLERANCE, check_silo
from compliant_spheres.scenes.kinds.silo_discharge.run import opened

SCENE = {
    "scene": {"name": "short_silo", "kind": "siloDischarge"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.9, "mu": 0.4, "youngs_modulus": 5e6},
    "model": {"effects": "all"},
    "flow": {"orifice": 0.02, "width": 0.08, "fill_height": 0.08, "collector_depth": 0.04, "fill_time": 0.02},
    "mesh": {"cells_across": 4},
    "numerics": {"delta_t": 2e-4, "outer_correctors": 3, "end_time": 0.28, "write_interval": 0.02},
}


@pytest.fixture(scope="module")
def silo(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, object]:
    """The short silo, run once for the module's tests."""
    scene = scene_from_dict(SCENE)
    case = tmp_path_factory.mktemp("silo") / "case"
    run_scene(scene, case)
    return case, scene


def test_the_fill_carries_its_weight_before_opening(silo: tuple[Path, object]) -> None:
    """The floor's mean load at fill_time within 5 % of the fill's buoyant weight per width (the
    check); in fact within 0.1 % (0.9993), where counting the half cell below the floor cells'
    centres besides their creep read 1 + Δx/(2H) = 1.031 (docs/hard-cases.md section 8)."""
    case, scene = silo
    report = check_silo(case, scene, None, 0.05)
    assert abs(report.fill.base_ratio - 1.0) < 0.05, report.table()
    assert abs(report.fill.base_ratio - 1.0) < 1e-3, report.table()


def test_the_orifice_opened_and_the_run_reached_its_end(silo: tuple[Path, object]) -> None:
    """stitchMesh opened the orifice at fill_time, and the discharge ran to end_time."""
    case, scene = silo
    assert opened(case, scene)  # the orifice's baffles are internal faces now
    assert (case / "0.02" / "phi.particles.closed").is_file()  # the closed mesh's fluxes, set aside
    assert float(time_folders(case)[-1]) == pytest.approx(scene.numerics.end_time)


def test_volume_through_the_orifice_equals_the_volume_the_fill_lost(silo: tuple[Path, object]) -> None:
    """Face fluxes of the function object against the α of the written cells, at every written time."""
    case, scene = silo
    report = check_silo(case, scene, None, 0.05)
    drained = report.discharge.drained_volumes[-1] / report.discharge.initial_volume
    assert drained > 0.05  # a real discharge, not an empty balance
    assert report.balance_error < BALANCE_TOLERANCE


def test_a_steady_discharge_window_exists(silo: tuple[Path, object]) -> None:
    """W stays within ±5 % over at least 2 (D/g)^½, and is of Beverloo's order (0.3–10 × its C=1.22)."""
    case, scene = silo
    report = check_silo(case, scene, None, 0.05)
    assert report.steady, report.table()
    assert 0.3 < report.window.rate / report.beverloo() < 10.0


def test_the_jet_stays_finite_as_phi_falls_to_zero(silo: tuple[Path, object]) -> None:
    """Below the orifice α falls towards 0 in the falling jet; α and U stay finite and in range."""
    case, scene = silo
    report = check_silo(case, scene, None, 0.05)
    assert report.jet.finite and report.jet.alpha_min >= 0.0 and report.jet.alpha_max <= 0.65
    fields = read_fields(case, time_folders(case)[-1])
    _, y = silo_mesh(scene).centres()
    jet = fields.alpha[y < 0.0]
    assert jet.max() > 0.05  # grains fell through the collector ...
    assert ((jet > 0.0) & (jet < 1e-3)).any()  # ... with its edges dilute to φ → 0
    assert np.isfinite(fields.U[:, y < 0.0]).all()


def test_the_tutorials_compare_script_reads_and_draws_the_case(
    silo: tuple[Path, object], tmp_path: Path
) -> None:
    """tutorials/siloDischarge/compare.py on this case: its verdict is the check's, and it draws."""
    case, scene = silo
    compare = compare_script("siloDischarge")
    figure = tmp_path / "silo.png"
    status = compare.main([str(case), "--plot", str(figure)])
    assert status == (0 if check_silo(case, scene, None, 0.05).passed else 1)
    assert figure.stat().st_size > 10_000
    assert compare.main([str(tmp_path / "absent")]) == 2


GLASS_FILL = {
    "scene": {"name": "glass_fill", "kind": "siloDischarge"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.9, "mu": 0.4, "youngs_modulus": 6.3e10},
    "model": {"effects": "all"},
    "flow": {
        "orifice": 0.008,
        "width": 0.04,
        "fill_height": 0.04,
        "collector_depth": 0.02,
        "fill_time": 0.02,
    },
    "mesh": {"cells_across": 2},
    "numerics": {"delta_t": 1e-4, "outer_correctors": 3, "end_time": 0.0202, "write_interval": 0.01},
}


def test_a_glass_fill_carries_its_weight_at_glass_stiffness(tmp_path: Path) -> None:
    """Glass's own E (63 GPa) at Δt = 1e-4 s (80 elastic crossings of a 4 mm cell): the fill up to the
    open top (the default headroom 0), in hydrostatic air, carries its weight on the floor within 5 %
    (p and the viscous creep's normal stress; docs/hard-cases.md section 8). With headroom 0.1 (an
    empty row above the jammed top) the same fill reads 5 to 900 times its weight."""
    scene = scene_from_dict(GLASS_FILL)
    case = tmp_path / "case"
    run_scene(scene, case)
    fill = check_silo(case, scene, None, 0.05).fill
    assert abs(fill.base_ratio - 1.0) < 0.05, fill
    assert 0.0 <= fill.viscous_share < 0.2
