"""The closure tables (MODEL.md "Closures", docs/model-notes.md "Closure tables").

Every row of each table is checked here without naming it: g0 holds on 0 ≤ φ < φc, is positive
and increasing, and its analytic derivative matches a centred finite difference; the C++ tables
hold the same names in the same order (the first is the default in both). Known values of
individual rows are asserted by name below.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.model import (
    RADIAL_DISTRIBUTIONS,
    RADIAL_MODELS,
    RESTITUTION_CLOSURES,
    RESTITUTION_MODELS,
    Closures,
)
from compliant_spheres.model.radial_distribution import radial_distribution

PHIC = 0.587  # φc(μ = 0.5)
PHIS = np.concatenate([np.linspace(0.0, 0.485, 30), np.linspace(0.495, PHIC - 1e-3, 30)])


def cpp_table_names(project_root: Path, header: str) -> list[str]:
    """The names of a C++ closure table: the first string of every row of its array."""
    text = (project_root / "src" / "compliantSpheres" / "closures" / header).read_text()
    table = text[text.index("[] =") :]
    return re.findall(r'\{\s*"([^"]+)"', table)


def test_tables_are_the_same_in_both_languages(project_root: Path) -> None:
    """Same names, same order (so the same defaults) in C++ and Python."""
    assert cpp_table_names(project_root, "RadialDistribution.H") == list(RADIAL_MODELS)
    assert cpp_table_names(project_root, "EffectiveRestitution.H") == list(RESTITUTION_MODELS)
    assert Closures() == Closures(RADIAL_MODELS[0], RESTITUTION_MODELS[0])
    assert all(closure.source for closure in RADIAL_DISTRIBUTIONS.values())
    assert all(closure.source for closure in RESTITUTION_CLOSURES.values())


@pytest.mark.parametrize("name", RADIAL_MODELS)
def test_g0_prime_is_the_derivative_of_g0(name: str) -> None:
    """Analytic g0′ against a centred difference, relative 1e-7, away from Torquato's kink at 0.49."""
    closure = RADIAL_DISTRIBUTIONS[name]
    phi = PHIS[PHIS > 0]
    step = 1e-5 * np.minimum(phi, PHIC - phi)  # truncation error ~ (step/gap)² ≈ 1e-10
    numeric = (closure.g0(phi + step, PHIC) - closure.g0(phi - step, PHIC)) / (2 * step)
    np.testing.assert_allclose(closure.g0_prime(phi, PHIC), numeric, rtol=1e-7)


@pytest.mark.parametrize("name", RADIAL_MODELS)
def test_g0_is_finite_positive_and_increasing_below_phic(name: str) -> None:
    """0 ≤ φ < φc: finite, > 0, increasing; it diverges as φ → φc (MODEL.md: φ < φc only)."""
    closure = RADIAL_DISTRIBUTIONS[name]
    g0 = closure.g0(PHIS, PHIC)
    assert np.all(np.isfinite(g0)) and np.all(g0 > 0)
    assert np.all(np.diff(g0) > 0) and np.all(closure.g0_prime(PHIS, PHIC) > 0)
    assert closure.g0(PHIC - 1e-9, PHIC) > 1e3 * closure.g0(0.3, PHIC)


def test_known_values() -> None:
    """seed = 0.85/(φc − φ); Torquato = 1 at φ = 0 (exact dilute limit) and g_CS(0.49) = 5.6916269…"""
    assert radial_distribution(0.3, PHIC, "seed") == pytest.approx(0.85 / 0.287, rel=1e-15)
    assert radial_distribution(0.0, PHIC, "Torquato") == 1.0
    assert radial_distribution(0.49, PHIC, "Torquato") == pytest.approx(5.6916269, rel=1e-8)


def test_chialvo_sundaresan_2013_g0() -> None:
    """g_CS + 0.58 φ²/(φc − φ)^{3/2}: exactly 1 at φ = 0, g_CS to O(φ²) dilute, a known dense value."""
    assert radial_distribution(0.0, PHIC, "ChialvoSundaresan2013") == 1.0
    dilute = radial_distribution(1e-4, PHIC, "ChialvoSundaresan2013")
    assert dilute == pytest.approx(radial_distribution(1e-4, PHIC, "Torquato"), rel=1e-7)
    # φ = 0.5, φc = 0.6: g_CS = 1.5/(2·0.125) = 6, dense term 0.58·0.25/0.1^{3/2} = 4.5853026…
    assert radial_distribution(0.5, 0.6, "ChialvoSundaresan2013") == pytest.approx(
        6.0 + 0.145 / 0.1**1.5, rel=1e-14
    )
    assert 6.0 + 0.145 / 0.1**1.5 == pytest.approx(10.5853026, rel=1e-8)
    # The dense term diverges as (φc − φ)^{−3/2}: 100 times closer, 1000 times larger
    far, near = (radial_distribution(PHIC - gap, PHIC, "ChialvoSundaresan2013") for gap in (1e-4, 1e-6))
    assert near / far == pytest.approx(1e3, rel=1e-3)


def test_chialvo_sundaresan_2013_dense_limit() -> None:
    """c φc²/(φc − φ)^{3/2}: a known value, CS2013's asymptote at φ → φc, and c φc^{1/2} at φ = 0."""
    # φ = 0.5, φc = 0.6: 0.58·0.36/0.1^{3/2} = 6.6028358…
    assert radial_distribution(0.5, 0.6, "ChialvoSundaresan2013Dense") == pytest.approx(
        0.58 * 0.36 / 0.1**1.5, rel=1e-14
    )
    assert 0.58 * 0.36 / 0.1**1.5 == pytest.approx(6.6028358, rel=1e-8)
    assert radial_distribution(0.0, PHIC, "ChialvoSundaresan2013Dense") == pytest.approx(
        0.58 * PHIC**0.5, rel=1e-14
    )
    # The full row's asymptote: full/dense = (φ/φc)² + g_CS (φc − φ)^{3/2}/(c φc²) → 1 like 1 − 2(φc − φ)/φc
    gaps = np.array([1e-5, 1e-6, 1e-7])
    full, dense = (
        radial_distribution(PHIC - gaps, PHIC, name)
        for name in ("ChialvoSundaresan2013", "ChialvoSundaresan2013Dense")
    )
    np.testing.assert_allclose(full / dense - 1, -2 * gaps / PHIC, rtol=0.1)
