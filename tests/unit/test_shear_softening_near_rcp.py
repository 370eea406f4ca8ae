"""Why homogeneous shear bands near random close packing (issue 14): the model's shear stress falls
with φ at fixed u' above φ* = (2·0.64 + φc)/3.

In simple shear L/σ = B ∝ (0.64 − φ)^−1 and σu'/T^½ = (A B)^−½ (MODEL.md "Correlation length"), so
the yield ratio η ∝ (0.64 − φ)^½ and, where the elastic part η (π/8) E (φ − φc) dominates s,
∂ ln s/∂φ = 1/(φ − φc) − 1/(2 (0.64 − φ)) < 0 for φ > φ*. A denser layer then carries less shear
stress at the same rate: the uniform state softens, and the CFD forms bands (α 0.625–0.645 after
0.1 s at φ = 0.635, κ* = 1e5 and 1e7; none at 0.62: docs/hard-cases.md section 5).
"""

from __future__ import annotations

import numpy as np
import pytest

from compliant_spheres.model import Closures, dimensionless_model

RCP = 0.64


@pytest.mark.parametrize("kappa_star", [1e5, 1e7, 1e11])
def test_shear_stress_falls_with_phi_above_the_softening_point(kappa_star: float) -> None:
    """∂s/∂φ at fixed u' changes sign at φ* = (2·0.64 + φc)/3, within 2e-3 (the collisional part
    of s, small at large κ*, shifts it)."""
    model = dimensionless_model(kappa_star, e=0.7, mu=0.5)
    softening = (2 * RCP + model.phic) / 3
    phi = np.linspace(model.phic + 0.005, RCP - 0.002, 2000)
    slope = np.gradient(np.asarray(model.evaluate(phi, 1.0, 0.0).s), phi)
    change = phi[np.nonzero(np.diff(np.sign(slope)))[0]]
    assert change.size == 1 and change[0] == pytest.approx(softening, abs=2e-3)
    assert slope[phi < softening - 0.003].min() > 0 > slope[phi > softening + 0.003].max()


def test_pressure_keeps_rising() -> None:
    """p still grows with φ there: it is the shear stress alone that softens."""
    model = dimensionless_model(1e5, e=0.7, mu=0.5)
    phi = np.linspace(model.phic + 0.005, RCP - 0.002, 500)
    assert np.all(np.diff(np.asarray(model.evaluate(phi, 1.0, 0.0).p)) > 0)


@pytest.mark.parametrize("kappa_star", [1e5, 1e7, 1e11])
def test_calibrated_shear_stress_keeps_rising(kappa_star: float) -> None:
    """With the `calibrated` preset (correlation length saturated at φc) s rises with φ at fixed u'
    from φc to 0.64: no softening, and the CFD holds homogeneous shear there without bands
    (tests/openfoam/test_shear_near_rcp.py)."""
    model = dimensionless_model(kappa_star, e=0.7, mu=0.5, closures=Closures.of_preset("calibrated"))
    phi = np.linspace(model.phic + 0.005, RCP - 0.002, 2000)
    assert np.all(np.diff(np.asarray(model.evaluate(phi, 1.0, 0.0).s)) > 0)
