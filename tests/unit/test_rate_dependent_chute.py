"""The 1-D chute for closures whose s/p depends on u' too (the calibrated preset's network, issue 30):
rate_dependent_chute_profile, and the chute with conduction under the calibrated preset."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compliant_spheres.model import CompliantSpheres, Material
from compliant_spheres.model.rheology import Closures
from compliant_spheres.scenes.kinds.inclined_chute import conduction_reference as cr
from compliant_spheres.scenes.kinds.inclined_chute.reference import chute_profile

SOFT = Material(sigma=5e-4, rho_p=2500.0, e=0.7, mu=0.5, kn=1000.0)  # tutorials/inclinedChute's grains
THETA = math.atan(0.5)


@pytest.fixture(scope="module")
def calibrated() -> CompliantSpheres:
    """The tutorial's grains with the calibrated preset."""
    return CompliantSpheres(SOFT, "all", Closures.of_preset("calibrated"))


def test_profile_balances_the_layer(calibrated: CompliantSpheres) -> None:
    """s/p = tanθ at every loaded height, p = ρp g cosθ ∫_y^h φ dy (its own φ(y)), below φc, u(0) = 0."""
    profile = chute_profile(calibrated, THETA, 0.01)
    loaded = profile.p > 0
    np.testing.assert_allclose(profile.s[loaded] / profile.p[loaded], 0.5, rtol=1e-9)
    weight = [
        2500.0 * 9.81 * math.cos(THETA) * np.trapezoid(profile.phi[i:], profile.y[i:])
        for i in range(profile.y.size)
    ]
    np.testing.assert_allclose(profile.p, weight, rtol=1e-9, atol=1e-9)
    assert np.all(profile.phi < calibrated.phic) and 0.0 < np.ptp(profile.phi) < 1e-3  # φ varies with depth
    assert profile.u[0] == 0.0 and np.all(np.diff(profile.u) > 0)
    assert profile.phi[0] == pytest.approx(0.55775, abs=1e-4)


def test_angle_out_of_range_is_named(calibrated: CompliantSpheres) -> None:
    """θ beyond the steady range: a ValueError naming flow.theta and its range."""
    message = r"^flow.theta = 59.9+ is out of range; admissible: 23.14 < theta < 32.62 degrees"
    with pytest.raises(ValueError, match=message):
        chute_profile(calibrated, math.radians(60.0), 0.01)


def test_conduction_reference_takes_the_calibrated_preset() -> None:
    """With the sharp onset the shooting ends at φc, so μ_el never enters: the glass-like beads' 10 σ
    layer at 25° has a steady solution, s/p = tanθ; h_stop(25°) = 3.31 σ (the default's 2.51 σ)."""
    model = CompliantSpheres(
        Material(5e-4, 2500.0, 0.9, 0.5, kn=1000.0), "all", Closures.of_preset("calibrated")
    )
    profile = cr.conduction_chute_profile(model, math.radians(25.0), 0.005)
    loaded = profile.p > 1e-6 * profile.p[0]
    np.testing.assert_allclose(profile.s[loaded] / profile.p[loaded], math.tan(math.radians(25.0)), rtol=1e-6)
    stop = cr.h_stop(model, math.radians(25.0), samples=9, max_depth=10.0, rounds=3)
    assert stop / 5e-4 == pytest.approx(3.31, abs=0.01)
