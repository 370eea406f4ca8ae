"""Issue 33: the bound behind "T* cannot follow the DEM's stiffness above φc" (docs/dem.md, part 4)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.model.rheology import Closures, dimensionless_model

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
import temperature_stiffness_bound as bound


@pytest.mark.parametrize("phi", [0.5, 0.58, 0.6, 0.62])
def test_simple_shear_temperature_does_not_depend_on_stiffness(phi: float) -> None:
    """MODEL.md's closures: T* = A B in simple shear, the same at κ* = 1e3 and 1e6 to round-off."""
    temperatures = [
        bound.model_temperature("default", 0.7, 0.5, kappa, phi) for kappa in (1e3, 1e4, 1e5, 1e6)
    ]
    assert np.ptp(temperatures) < 1e-12 * temperatures[0]


def test_best_factor_error_is_the_minimax_of_a_scaled_ratio() -> None:
    """(ρ_max − ρ_min)/(ρ_max + ρ_min) against a brute-force search over the scaling factor."""
    ratios = [0.5, 0.8, 1.0]
    factors = np.linspace(0.5, 2.5, 200001)
    brute = np.min(np.max(np.abs(np.outer(factors, ratios) - 1), axis=1))
    assert bound.best_error(ratios) == pytest.approx(1 / 3)
    assert brute == pytest.approx(bound.best_error(ratios), abs=1e-5)


def test_the_dem_above_phic_is_out_of_reach_of_a_stiffness_independent_temperature() -> None:
    """At e = 0.7, μ = 0.5, φ = 0.60 the DEM's T* rises 4× from κ* = 1e3 to 1e6 (0.37 → 1.48,
    docs/dem-calibration/points.csv): no κ*-independent T closure comes within 20 % at all four;
    at φ = 0.50 (below φc) one can (the bound is below 20 %)."""
    rows = {(r["e"], r["mu"], r["phi"]): r for r in bound.study("calibratedOnset", None)}
    jammed, collisional = rows[(0.7, 0.5, 0.6)], rows[(0.7, 0.5, 0.5)]
    assert jammed["kappas"] == [1e3, 1e4, 1e5, 1e6]
    assert jammed["dem_rise"] == pytest.approx(4.04, abs=0.01)
    assert jammed["bound"] > 0.5 > bound.TARGET
    assert collisional["bound"] < bound.TARGET


def test_below_phic_the_stress_ratio_fixes_the_temperature() -> None:
    """(s/p) √T* = c_η below φc in every preset (the second bound's premise), 0.3026 at (0.7, 0.5)."""
    for preset in bound.PRESETS:
        model = dimensionless_model(1e5, 0.7, 0.5, closures=Closures.of_preset(preset))
        out = model.evaluate(np.array([0.3, 0.5, 0.57]), 1.0)
        c_eta = np.asarray(out.s) / np.asarray(out.p) * np.sqrt(np.asarray(out.T))
        assert c_eta == pytest.approx(0.3026, abs=5e-5)
