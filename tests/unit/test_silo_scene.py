"""The siloDischarge kind without the solver: its [flow] ranges, its mesh and fill, Beverloo's fit,
the steady window and the orifice sweep's scenes (issue 32)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.kinds.silo_discharge.case import (
    GAS_PRESSURE,
    atmosphere_pressures,
    block_mesh_dict,
    initial_alpha,
    initial_pressure,
    silo_mesh,
)
from compliant_spheres.scenes.kinds.silo_discharge.laws import (
    PUBLISHED,
    beverloo_coefficient,
    beverloo_rate,
    fit_beverloo,
)
from compliant_spheres.scenes.kinds.silo_discharge.measure import (
    Discharge,
    fill_cells,
    floor_viscous_stress,
    running_mean,
    steady_window,
)
from compliant_spheres.scenes.kinds.silo_discharge.orifice_sweep import orifice_scene, similar_scene
from compliant_spheres.scenes.kinds.static_bed import fluid_density, integrate_down

pytestmark = pytest.mark.unit

SCENE = {
    "scene": {"name": "silo", "kind": "siloDischarge"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.9, "mu": 0.4, "youngs_modulus": 5e6},
    "model": {"effects": "all"},
    "flow": {"orifice": 0.02, "width": 0.08, "fill_height": 0.08, "fill_time": 0.02},
    "mesh": {"cells_across": 4},
    "numerics": {"delta_t": 2e-4, "end_time": 0.2, "write_interval": 0.02},
}


def scene_with(section: str, **values: object) -> object:
    """The scene with some keys of one section changed."""
    raw = {key: dict(value) for key, value in SCENE.items()}
    raw[section].update(values)
    return scene_from_dict(raw)


@pytest.mark.parametrize(
    ("section", "key", "value"),
    [
        ("flow", "orifice", 0.0),
        ("flow", "width", 0.025),
        ("flow", "walls", "sticky"),
        ("flow", "floor", "JohnsonJackson"),
        ("flow", "phi0", 0.7),
        ("flow", "headroom", -0.1),
        ("flow", "specularity", 0.0),
        ("flow", "fill_time", 0.3),
        ("flow", "fill_time", 0.0201),
        ("flow", "fill_time", 0.03),
        ("parallel", "ranks", 2),
    ],
)
def test_bad_values_are_errors_naming_the_key(section: str, key: str, value: object) -> None:
    """Each out-of-range value is a ValueError that names its key."""
    raw = {k: dict(v) for k, v in SCENE.items()}
    raw.setdefault(section, {})[key] = value
    with pytest.raises(ValueError, match=rf"{key}"):
        scene_from_dict(raw)


def test_the_mesh_puts_whole_cells_across_the_orifice_and_the_walls() -> None:
    """4 cells of 5 mm across the 20 mm orifice, 6 on each side (80 mm), 16 rows above (the fill up
    to the open top; 18 with headroom 0.1), 12 below."""
    mesh = silo_mesh(scene_from_dict(SCENE))
    assert (mesh.cell, mesh.orifice, mesh.side, mesh.silo_rows, mesh.collector_rows) == (0.005, 4, 6, 16, 12)
    assert mesh.cells == mesh.nx * 28 == len(mesh.centres()[0])
    assert silo_mesh(scene_with("flow", headroom=0.1)).silo_rows == 18
    patches = block_mesh_dict(mesh)["boundary"][0::2]
    assert {"orificeFill", "orificeJet", "top", "outlet", "frontAndBack"} <= set(patches)


def test_the_fill_is_the_reference_static_bed_and_its_weight() -> None:
    """The initial α integrates to the static bed's volume, and its φ grows downwards from ~φc."""
    scene = scene_from_dict(SCENE)
    mesh = silo_mesh(scene)
    alpha = initial_alpha(scene, mesh)
    _, y = mesh.centres()
    depth = np.linspace(0.0, 0.08, 4001)
    phi, p = integrate_down(scene, 0.08, depth)
    volume = float(np.sum(0.5 * (phi[1:] + phi[:-1]) * np.diff(depth))) * mesh.width
    assert float(alpha.sum()) * mesh.cell**2 == pytest.approx(volume, rel=2e-3)
    assert (alpha[y < 0] == 0).all()
    column = alpha[(y > 0) & (np.abs(mesh.centres()[0] - mesh.cell / 2) < 1e-9)]
    assert np.all(np.diff(column[column > 0.5]) <= 0)  # denser at the bottom: the weight compacts it
    weight = (scene.material.rho_p - fluid_density(scene)) * scene.flow.g * volume / mesh.width
    assert p[0] == pytest.approx(weight, rel=2e-3)


@pytest.mark.parametrize("exponent", [None, 1.5])
def test_beverloo_fit_recovers_its_constants(exponent: float | None) -> None:
    """W = C ρb √g (D − kσ)^n built with C = 1.3, k = 1.4, n = 1.5 is fitted back to 1e-6."""
    sigma, rho_b, g = 1e-3, 1475.0, 9.81
    d = np.array([6, 10, 14, 20, 28, 40]) * sigma
    w = 1.3 * rho_b * math.sqrt(g) * (d - 1.4 * sigma) ** 1.5
    fit = fit_beverloo(d, w, sigma, rho_b, g, exponent)
    assert (fit.C, fit.k, fit.exponent) == pytest.approx((1.3, 1.4, 1.5), rel=1e-6)
    assert fit.residual < 1e-9


def test_beverloo_fit_refuses_too_few_points() -> None:
    """Two orifices cannot fit three constants."""
    with pytest.raises(ValueError, match="fit_beverloo"):
        fit_beverloo(np.array([0.01, 0.02]), np.array([5.0, 14.0]), 1e-3, 1475.0, 9.81)


def test_the_steady_window_is_the_plateau_after_the_start() -> None:
    """W ramping up over 0.1 s then steady within ±1 %: the window starts near 0.1 s, W its plateau."""
    scene = scene_from_dict(SCENE)
    t = np.linspace(1e-4, 0.4, 4000)
    rng = np.random.default_rng(1)
    w = 20.0 * np.minimum(t / 0.1, 1.0) * (1 + 0.01 * rng.standard_normal(t.size))
    volumes = np.linspace(1.0, 0.5, 11)
    discharge = Discharge(t, w, np.linspace(0, 0.4, 11), volumes, 1.0 - volumes, 1.0)
    window = steady_window(discharge, scene)
    assert window is not None
    assert 0.1 < window.start < 0.2 and window.end == pytest.approx(0.4)
    assert window.rate == pytest.approx(20.0, rel=0.01)
    assert np.allclose(running_mean(t, np.full_like(t, 3.0), 0.05), 3.0)


def test_the_sweep_keeps_the_cells_and_rounds_the_orifice() -> None:
    """A 31 mm orifice on 5 mm cells is 30 mm (6 cells); the silo and fill stay; too wide is refused."""
    base = scene_from_dict(SCENE)
    point = orifice_scene(base, 0.031)
    assert point.flow.orifice == pytest.approx(0.03) and point.mesh.cells_across == 6
    assert silo_mesh(point).cell == pytest.approx(0.005)
    assert (point.flow.width, point.flow.fill_height) == (0.08, 0.08)
    with pytest.raises(ValueError, match="--width"):
        orifice_scene(base, 0.08)


def test_the_initial_fluid_pressure_is_hydrostatic_down_to_the_outlet() -> None:
    """0/p: the atmosphere's pressure half a cell above the top row's centres, and the outlet's
    pressure (atmosphere_pressures) half a cell below the collector's bottom row: one column."""
    scene = scene_with("flow", headroom=0.0)
    mesh = silo_mesh(scene)
    _, y = mesh.centres()
    p = initial_pressure(scene, mesh)
    weight = fluid_density(scene) * scene.flow.g
    top, bottom = y == y.max(), y == y.min()
    assert p[top] == pytest.approx(GAS_PRESSURE + weight * 0.5 * mesh.cell, rel=1e-14)
    outlet = atmosphere_pressures(scene, mesh)["outlet"]
    assert p[bottom] + weight * 0.5 * mesh.cell == pytest.approx(outlet, rel=1e-14)


def test_the_floors_viscous_normal_stress_of_a_creeping_row() -> None:
    """A bottom row creeping down uniformly at v: ρp φ ν (2 − 2/3) v/(Δ/2), negative (compressive
    on the floor: the measure subtracts it, so the floor's load grows)."""
    scene = scene_with("flow", headroom=0.0)
    mesh = silo_mesh(scene)
    _, y = mesh.centres()
    bottom = fill_cells(mesh) & (y < mesh.cell)
    cells = y.size
    velocity = np.zeros((3, cells))
    velocity[1] = -1e-7
    alpha, nut = np.full(cells, 0.59), np.full(cells, 1e3)
    stress = floor_viscous_stress(alpha, velocity, nut, mesh, bottom, 2500.0)
    expected = 2500.0 * 0.59 * 1e3 * (4.0 / 3.0) * (-1e-7) / (0.5 * mesh.cell)
    assert stress == pytest.approx(np.full(bottom.sum(), expected), rel=1e-12)


def test_a_similar_sweep_point_is_the_base_silo_scaled_with_the_orifice() -> None:
    """silo-sweep --similar: the same cells across D and the same mesh, the silo, fill and collector
    in D, the time step in proportion to D, and the discharge's duration in (D/g)^½ rounded up to
    whole write intervals."""
    base = scene_from_dict(SCENE)
    point = similar_scene(base, 0.04)
    assert point.mesh.cells_across == base.mesh.cells_across
    assert silo_mesh(point).cells == silo_mesh(base).cells
    assert point.flow.silo_width == pytest.approx(2.0 * base.flow.silo_width)
    assert point.flow.fill == pytest.approx(2.0 * base.flow.fill)
    assert point.flow.collector == pytest.approx(2.0 * base.flow.collector)
    discharge = (base.numerics.end_time - base.flow.fill_time) * math.sqrt(2.0)  # 0.255 s
    assert point.numerics.end_time == pytest.approx(base.flow.fill_time + 0.26)
    assert point.numerics.end_time - base.flow.fill_time >= discharge
    assert point.numerics.delta_t == pytest.approx(2.0 * base.numerics.delta_t)
    with pytest.raises(ValueError, match="--width"):
        similar_scene(base, 0.0)


def test_beverloos_coefficient_of_the_published_k0_rate_is_its_c() -> None:
    """C = W/(ρb √g D^1.5) of the W that Staron et al. 2012's row (k = 0) predicts is that row's C."""
    scene = scene_from_dict(SCENE)
    row = "Staron 2012, mu(I) continuum"
    assert PUBLISHED[row].k == 0.0
    coefficient = beverloo_coefficient(beverloo_rate(scene, row), scene)
    assert coefficient == pytest.approx(PUBLISHED[row].C, rel=1e-12)
