"""Every inadmissible input gives a ValueError naming the argument, its value and its range."""

from __future__ import annotations

import numpy as np
import pytest

from compliant_spheres.model import (
    RADIAL_MODELS,
    Closures,
    CompliantSpheres,
    Effects,
    Limiters,
    Material,
    SolveControls,
    dimensionless_model,
    effective_restitution,
)
from compliant_spheres.model.effective_restitution import check_effective_restitution

GOOD = {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kn": 1e4}


@pytest.mark.parametrize(
    ("name", "value", "range_text"),
    [
        ("sigma", 0.0, "> 0"),
        ("sigma", -1.0, "> 0"),
        ("rho_p", 0.0, "> 0"),
        ("e", 0.0, "0 < e < 1"),
        ("e", 1.0, "0 < e < 1"),
        ("e", float("nan"), "0 < e < 1"),
        ("mu", -0.1, ">= 0"),
        ("beta0", 1.5, "-1 <= beta0 <= 1"),
        ("kn", 0.0, "> 0"),
        ("phic", 0.7, "0.49 < phic < 0.64"),
        ("phic", 0.49, "0.49 < phic < 0.64"),
    ],
)
def test_material_ranges(name: str, value: float, range_text: str) -> None:
    """Material parameters outside MODEL.md's table."""
    with pytest.raises(ValueError) as caught:
        Material(**{**GOOD, name: value})
    message = str(caught.value)
    assert message.startswith(f"{name} = ") and range_text in message


def test_kn_and_youngs_modulus_not_both() -> None:
    """Give kn or E, not both."""
    with pytest.raises(ValueError, match="kn"):
        Material(**GOOD, youngs_modulus=1e9)


def test_kn_needed_with_compliance() -> None:
    """Compliance on without a stiffness."""
    material = Material(**{**GOOD, "kn": None})
    with pytest.raises(ValueError, match=r"kn = None .*compliance"):
        CompliantSpheres(material, "all")
    CompliantSpheres(material, "pairDistribution+friction+correlation")  # rigid: fine


def test_contact_network_needs_compliance() -> None:
    """contactNetwork without compliance is rejected."""
    with pytest.raises(ValueError, match=r"effects = 'contactNetwork' .*compliance"):
        Effects.parse("contactNetwork")


@pytest.mark.parametrize("spelling", ["frictoin", "all+none", "friction+bogus"])
def test_unknown_effect(spelling: str) -> None:
    """Unknown effect names list the known ones."""
    with pytest.raises(ValueError, match=r"effects = .*pairDistribution, friction"):
        Effects.parse(spelling)


def test_unknown_closures() -> None:
    """Unknown closure names."""
    names = " or ".join(RADIAL_MODELS)  # the valid names, from the closure table
    assert names.startswith("seed or Torquato")
    with pytest.raises(ValueError, match=rf"radial = 'PercusYevick' .*{names}$"):
        Closures(radial="PercusYevick")
    with pytest.raises(ValueError, match=r"restitution = 'Walton' .*JenkinsZhang2002"):
        Closures(restitution="Walton")


def test_effective_restitution_guard() -> None:
    """ε ∉ (−1, 1) names ε and the inputs that produced it."""
    with pytest.raises(ValueError, match=r"epsilon = -1\.2 .*-1 < epsilon < 1.*e = 0\.05, mu = 0\.3"):
        check_effective_restitution(-1.2, 0.05, 0.3, -0.99)


def test_effective_restitution_stays_in_range_over_the_domain() -> None:
    """Both closures keep ε inside (−1, 1) for every admissible e, μ, β0 (so the guard never fires)."""
    for e in np.linspace(0.001, 0.999, 40):
        for mu in [*np.linspace(0.0, 3.0, 31), 10.0, 1e3, 1e6]:
            for beta0 in (-1.0, -1 + 1e-12, -0.5, 0.0, 0.5, 1.0):
                for closure in ("JenkinsZhang2002", "ChialvoSundaresan2013"):
                    epsilon = effective_restitution(e, mu, beta0, closure)
                    assert -0.5 < epsilon < 1.0
    assert effective_restitution(0.7, 0.5, -1.0) == 0.7  # the β0 → −1 limit
    assert effective_restitution(0.7, 0.5, -1 + 1e-15) == pytest.approx(0.7, abs=1e-12)


@pytest.mark.parametrize(
    ("arguments", "name"),
    [
        ((-0.1, 1.0, 0.0), "phi"),
        ((1.0, 1.0, 0.0), "phi"),
        ((0.5, -1.0, 0.0), "shear_rate"),
        ((0.5, float("inf"), 0.0), "shear_rate"),
        ((0.5, 1.0, float("nan")), "div_u"),
    ],
)
def test_state_ranges(arguments: tuple[float, float, float], name: str) -> None:
    """States outside φ ∈ [0, 1), u' ≥ 0, finite ∇·u."""
    with pytest.raises(ValueError, match=f"^{name} = "):
        dimensionless_model(1e4, 0.7, 0.5).evaluate(*arguments)


@pytest.mark.parametrize(
    ("factory", "name"),
    [
        (lambda: Limiters(rcp_gap=0.0), "rcp_gap"),
        (lambda: Limiters(phic_gap=0.2), "phic_gap"),
        (lambda: Limiters(nu_max=0.0), "nu_max"),
        (lambda: SolveControls(tolerance=0.1), "tolerance"),
        (lambda: SolveControls(max_iterations=0), "max_iterations"),
    ],
)
def test_numerical_controls(factory, name: str) -> None:
    """Limiters and solve controls outside their documented ranges."""
    with pytest.raises(ValueError, match=f"^{name} = "):
        factory()


def test_rigid_above_phic_is_inadmissible_or_strict_error() -> None:
    """Rigid spheres at φ ≥ φc: NaN and `inadmissible`, a ValueError when strict, limited in CFD mode."""
    rigid = "pairDistribution+friction+correlation"
    out = dimensionless_model(None, 0.7, 0.5, effects=rigid).evaluate([0.5, 0.6], 1.0)
    assert list(out.regime) == ["collisional", "inadmissible"]
    assert out.counts()["inadmissible"] == 1
    with pytest.raises(ValueError, match=r"^phi = 0\.6 .*phi < phic = 0\.587"):
        dimensionless_model(None, 0.7, 0.5, effects=rigid, limiters=Limiters(strict=True)).evaluate(
            [0.5, 0.6], 1.0
        )
    cfd = dimensionless_model(None, 0.7, 0.5, effects=rigid, limiters=Limiters(limit_rigid=True))
    limited = cfd.evaluate([0.5, 0.5865, 0.6, 0.7], 1.0)
    assert list(limited.rigid_limited) == [False, True, True, True]
    assert list(limited.regime) == ["collisional"] * 4
    # g0 is frozen at φc − phic_gap in eq. 9, p = 2(1+ε) ρp φ² g0 T (rigid: f = ω).
    g0 = 0.85 / cfd.limiters.phic_gap
    expected = 2 * (1 + cfd.epsilon) * limited.phi[1:] ** 2 * g0 * limited.T[1:]
    np.testing.assert_allclose(limited.p[1:], expected, rtol=1e-13)
