"""MODEL.md "Checks every implementation must pass", 1 to 6, on the Python reference."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from compliant_spheres.model import (
    Closures,
    dimensionless_model,
    effective_restitution,
    pair_correction,
)

RIGID = "pairDistribution+friction+correlation"
PHI_BELOW = np.linspace(0.0, 0.58, 59)


def test_closure_values_of_model_md() -> None:
    """J(0.7), ε(JenkinsZhang2002) and ε(ChialvoSundaresan2013) as MODEL.md quotes them."""
    assert pair_correction(0.7) == pytest.approx(0.969406, abs=5e-7)
    assert effective_restitution(0.7, 0.5, 0.0) == pytest.approx(0.446085, abs=5e-7)
    assert effective_restitution(0.7, 0.5, 0.0, "ChialvoSundaresan2013") == pytest.approx(0.532652, abs=5e-7)


def test_small_friction_limit_is_eq_33() -> None:
    """ε = e − (π/2)μ + (9/2)μ² + O(μ³) for the full Jenkins–Zhang form."""
    for mu in (1e-3, 3e-3, 1e-2):
        series = 0.7 - math.pi / 2 * mu + 4.5 * mu**2
        assert abs(effective_restitution(0.7, mu, 0.0) - series) < 30 * mu**3


@pytest.mark.parametrize("e", [0.1, 0.5, 0.7, 0.95])
def test_check1_simplest_theory_ratio_is_phi_independent(e: float) -> None:
    """Check 1: all effects off, s/p = (2/(5√π))(15(1−e))^½ and T* = 1/(15(1−e)) for every φ."""
    out = dimensionless_model(None, e, 0.5, effects="none").evaluate(PHI_BELOW[1:], 1.0)
    expected = 2.0 / (5.0 * math.sqrt(math.pi)) * math.sqrt(15.0 * (1.0 - e))
    np.testing.assert_allclose(out.s / out.p, expected, rtol=1e-13)
    np.testing.assert_allclose(out.ratio, expected, rtol=1e-13)
    exact = 1.0 / (15.0 * (1.0 - e))
    np.testing.assert_allclose(out.T_star, exact, rtol=1e-13)
    paper_eq15 = 2.0 / (15.0 * (1.0 - e**2))  # the paper replaces 1+e by 2
    assert paper_eq15 / exact == pytest.approx(2.0 / (1.0 + e), rel=1e-13)


def test_check2_rigid_limit() -> None:
    """Check 2: as κ* → ∞ below φc, p* and s* converge to the rigid values (eqs. 9, 10, 35)."""
    phi = np.linspace(0.3, 0.58, 15)
    rigid = dimensionless_model(None, 0.7, 0.5, effects=RIGID).evaluate(phi, 1.0)
    previous = np.inf
    for kappa in (1e3, 1e5, 1e7, 1e9, 1e11):
        out = dimensionless_model(kappa, 0.7, 0.5).evaluate(phi, 1.0)
        gap = max(np.max(np.abs(out.p / rigid.p - 1)), np.max(np.abs(out.s / rigid.s - 1)))
        assert gap < previous
        ratio_to_previous = gap / previous if np.isfinite(previous) else 0.0
        previous = gap
    # τc ∝ κ*^−½, so the departure from the rigid values shrinks tenfold per factor 100 in κ*.
    assert 0.08 < ratio_to_previous < 0.12
    assert previous < 1e-3
    # Rigid spheres, full effects but compliance, with the simplest relations of eqs. 9–10:
    # p = 2(1+ε)ρp φ G T (eq. 9 with MODEL.md's f), checked pointwise.
    model = dimensionless_model(None, 0.7, 0.5, effects=RIGID)
    g0 = 0.85 / (model.phic - phi)
    np.testing.assert_allclose(rigid.p, 2.0 * (1 + model.epsilon) * phi * (phi * g0) * rigid.T, rtol=1e-13)


def test_check3_ratio_independent_of_stiffness() -> None:
    """Check 3: s/p of the full model does not depend on κ*."""
    phi = np.linspace(0.0, 0.7, 141)
    ratios = [dimensionless_model(k, 0.7, 0.5).evaluate(phi, 1.0).ratio for k in (1e1, 1e4, 1e7, 1e11)]
    for ratio in ratios[1:]:
        np.testing.assert_allclose(ratio, ratios[0], rtol=1e-13)
    out = dimensionless_model(1e2, 0.7, 0.5).evaluate(phi[1:], 1.0)
    np.testing.assert_allclose(out.s / out.p, out.ratio, rtol=1e-12)


@pytest.mark.parametrize("kappa", [1e1, 1e3, 1e5, 1e7, 1e9, 1e11])
def test_check4_continuity_at_phic(kappa: float) -> None:
    """Check 4: T, p, s join continuously at φc; both sides agree to 1e-6 as the gap → 0."""
    model = dimensionless_model(kappa, 0.7, 0.5)
    at = model.evaluate(model.phic, 1.0)
    assert str(at.regime) == "jammed"
    jumps = []
    for gap in (1e-8, 1e-10, 1e-12, 1e-14):
        below = model.evaluate(model.phic - gap, 1.0)
        above = model.evaluate(model.phic + gap, 1.0)
        assert str(below.regime) == "collisional" and str(above.regime) == "jammed"
        jumps.append(
            max(abs(float(getattr(below, n)) / float(getattr(above, n)) - 1) for n in ("T", "p", "s"))
        )
    # The jump vanishes with the gap (linearly: f = 1/τc − O(gap)), and is below 1e-6 at the end.
    assert all(later < earlier or later < 1e-12 for earlier, later in itertools.pairwise(jumps))
    assert jumps[-1] < 1e-6, jumps
    for name in ("T", "p", "s"):
        assert float(getattr(at, name)) == pytest.approx(float(getattr(above, name)), rel=1e-6)


def test_check5_general_solve_matches_root_finder() -> None:
    """Check 5: the T solve with ∇·u ≠ 0 agrees with scipy's brentq on the full balance."""
    from scipy.optimize import brentq

    rng = np.random.default_rng(5)
    model = dimensionless_model(1e5, 0.7, 0.5)
    for _ in range(200):
        phi, shear, div = rng.uniform(0.3, 0.66), 10 ** rng.uniform(-3, 3), rng.uniform(-1e3, 1e3)
        x = math.sqrt(float(model.evaluate(phi, shear, div).T))
        assert_balance_root(model, phi, shear, div, x, brentq)


def assert_balance_root(model, phi: float, shear: float, div: float, x: float, brentq) -> None:
    """x must be the unique positive root of the full balance with L = σ max(1, Fσu'/x)."""
    b = model.balance
    bracket = float(
        1.0
        + 26
        / 15
        * (1 - model.epsilon)
        * max(min(phi, 0.64 - 1e-4) - 0.49, 0)
        / (0.64 - min(phi, 0.64 - 1e-4))
    )
    factor = math.sqrt(model.temperature_coefficient) * bracket**1.5

    def balance(y: float) -> float:
        """Production minus compression work minus dissipation."""
        length = max(1.0, factor * shear / y)
        return b.production * shear**2 - b.pressure * div * y - b.dissipation / length * y**2

    upper = 1.0
    while balance(upper) > 0:
        upper *= 2.0
    root = brentq(balance, 1e-300, upper, xtol=1e-300, rtol=1e-15, maxiter=500)
    assert x == pytest.approx(root, rel=1e-12)


TABLE = [
    # κ*, φ, p*, s*, s/p, T* as printed (MODEL.md check 6), closures
    (1e1, 0.55, "0.8965", "0.52728", "0.58815", "0.26465", Closures()),
    (1e3, 0.58, "10.684", "5.1516", "0.48218", "0.39376", Closures()),
    (1e5, 0.60, "821.44", "324.29", "0.39478", "0.58742", Closures()),
    (1e11, 0.50, "1.2181", "0.88755", "0.72865", "0.17243", Closures()),
    (1e4, 0.55, "3.4834", "1.8864", "0.54154", "0.2779", Closures("Torquato", "ChialvoSundaresan2013")),
]


def agrees_to_printed_figures(value: float, printed: str) -> bool:
    """value rounded to as many significant figures as `printed` shows equals it."""
    digits = len(printed.replace(".", "").lstrip("0"))
    return float(f"{value:.{digits - 1}e}") == float(printed)


@pytest.mark.parametrize(("kappa", "phi", "p", "s", "ratio", "T", "closures"), TABLE)
def test_check6_table(kappa, phi, p, s, ratio, T, closures) -> None:
    """Check 6: the values of MODEL.md's table, to the figures it prints, every entry."""
    out = dimensionless_model(kappa, 0.7, 0.5, closures=closures).evaluate(phi, 1.0)
    for computed, printed in ((out.p_star, p), (out.s_star, s), (out.ratio, ratio), (out.T_star, T)):
        assert agrees_to_printed_figures(float(computed), printed), (float(computed), printed)


def test_check6_rigid_row() -> None:
    """Check 6: rigid spheres at φ = 0.55: p* = 5.3191, s* = 3.1285, T* = 0.26465."""
    out = dimensionless_model(None, 0.7, 0.5, effects=RIGID).evaluate(0.55, 1.0)
    for computed, printed in ((out.p_star, "5.3191"), (out.s_star, "3.1285"), (out.T_star, "0.26465")):
        assert agrees_to_printed_figures(float(computed), printed)
