"""The pointwise stress matrix (issue 5): hard states through the Python reference and the C++ core.

The grid (compliant_spheres.stress_matrix): 24 effect sets × every closure pair of the two tables
× 5 e × 4 μ × 11 κ* (compliant sets) on φ × u' × ∇·u, both sides of φc, 0.49, 0.64 − rcpGap and 0.64.
Python pass (every state): no NaN/Inf outside `inadmissible`, T ≥ 0, p ≥ 0, p non-decreasing in φ
at fixed u', ∇·u and material — except the documented step of Torquato's g0 at φ = 0.49 (its
constant 5.69162 is 1.2e-6 below the dilute branch there: p falls by ≤ 1.2e-6 relative, measured
and bounded here, not hidden). Cross pass (every 250th state, through both CSV tools): C++ = Python
to 1e-10, regimes equal (so the inadmissible rigid states agree), and the ν-capped and rcp-limited
states derived from the C++ outputs equal the Python reference's counts.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
from cross_helpers import (  # the one C++-vs-Python comparison: the g++ build, the CLI, the tolerance
    compare_rows,
    cpp_utility,  # noqa: F401  (a fixture)
    evaluate_with_both_tools,
    write_states,
)
from test_cross_cpp_python import COLUMNS

from compliant_spheres import stress_matrix as matrix
from compliant_spheres.model import (
    CORRELATION_MODELS,
    NETWORK_MODELS,
    ONSET_MODELS,
    PHIC_MODELS,
    PRESET_NAMES,
    RADIAL_MODELS,
    RESTITUTION_MODELS,
    Closures,
    CompliantSpheres,
    Effects,
    Limiters,
    Material,
)

CROSS_STRIDE = 250


@pytest.fixture(scope="module")
def python_summary() -> matrix.MatrixSummary:
    """The Python pass over every state of the matrix."""
    summary = matrix.run_python_matrix()
    print(
        f"\nstress matrix: {summary.states} states of {summary.models} models tried; counts {summary.counts}"
    )
    return summary


def test_matrix_covers_the_issue(python_summary: matrix.MatrixSummary) -> None:
    """Every axis the issue names is on the grid, and every regime and limiter is reached."""
    pairs = {names[:2] for names in matrix.CLOSURES}
    assert pairs >= set(itertools.product(RADIAL_MODELS, RESTITUTION_MODELS))  # every pair
    for column, table in zip(
        matrix.CLOSURE_COLUMNS[2:],
        (CORRELATION_MODELS, PHIC_MODELS, PRESET_NAMES, NETWORK_MODELS, ONSET_MODELS),
        strict=True,
    ):
        named = {names[matrix.CLOSURE_COLUMNS.index(column)] for names in matrix.CLOSURES}
        assert named >= set(table[1:]), column  # every other row of the other families
    assert python_summary.models == (16 * 11 + 8) * len(matrix.CLOSURES) * 5 * 4
    assert python_summary.states == python_summary.models * matrix.states_per_model() > 2e7
    assert min(matrix.PHIS) == 0 and max(matrix.PHIS) == 0.7
    for point in (0.581, 0.587, 0.613, 0.634, 0.49, 0.64 - matrix.RCP_GAP, 0.64):
        assert np.any(matrix.PHIS < point) and np.any(matrix.PHIS > point) and point in matrix.PHIS
    assert {0.0, 1e-12, 1e4} <= set(matrix.SHEAR_RATES)
    assert min(matrix.DIVERGENCES) < 0 < max(matrix.DIVERGENCES)
    counts = python_summary.counts
    assert counts["collisional"] and counts["jammed"] and counts["inadmissible"]
    assert counts["rcp_limited"] and counts["nu_capped"] and python_summary.rigid_limited


def test_no_nan_and_no_negative_outside_inadmissible(python_summary: matrix.MatrixSummary) -> None:
    """No NaN/Inf in T, p, s, s/p, L, f, pPrime, ν; T ≥ 0 and p ≥ 0 everywhere admissible."""
    assert not python_summary.nonfinite, python_summary.nonfinite[:5]
    assert not python_summary.negative, python_summary.negative[:5]


def test_pressure_non_decreasing_in_phi(python_summary: matrix.MatrixSummary) -> None:
    """p(φ) never falls, Torquato's branch switch at 0.49 included (g0 is continuous there)."""
    assert not python_summary.decreasing, python_summary.decreasing[:5]
    assert python_summary.torquato_steps == 0, python_summary.largest_torquato_step
    # Round-off of the T solve: decreases of a few ulp are counted apart, and stay that small
    assert python_summary.largest_roundoff_drop < 1e-14


def test_torquato_g0_is_continuous_at_049() -> None:
    """MODEL.md's corrected constant: p just below and at 0.49 agree to round-off (no step)."""
    material = Material(sigma=1.0, rho_p=1.0, e=0.7, mu=0.5)
    rigid = CompliantSpheres(material, "none", Closures("Torquato"))
    out = rigid.evaluate(np.array([0.49 - 1e-12, 0.49]), 1.0)
    assert out.p[1] >= out.p[0] and (out.p[1] - out.p[0]) / out.p[0] < 1e-10


def _python_limiters(rows: list[dict[str, str]]) -> tuple[int, int]:
    """ν-capped (ν_max = matrix.NU_MAX) and rcp-limited counts of the Python reference on the rows."""
    capped = rcp = 0
    groups: dict[tuple, list[int]] = {}
    for index, row in enumerate(rows):
        key = (row["kn"], row["e"], row["mu"], row["effects"], *(row[c] for c in matrix.CLOSURE_COLUMNS))
        groups.setdefault(key, []).append(index)
    for (kn, e, mu, effects, *names), members in groups.items():
        material = Material(1.0, 1.0, float(e), float(mu), kn=float(kn) if kn else None)
        limiters = Limiters(rcp_gap=matrix.RCP_GAP, nu_max=matrix.NU_MAX)
        model = CompliantSpheres(material, Effects.parse(effects), matrix.closures_of(tuple(names)), limiters)
        state = np.array([[float(rows[i][n]) for n in ("phi", "shear_rate", "div_u")] for i in members])
        out = model.evaluate(state[:, 0], state[:, 1], state[:, 2])
        sheared = (state[:, 0] > 0) & (state[:, 1] > 0)  # where ν = s/(ρp φ u') is defined
        capped += int(np.count_nonzero(out.nu_capped & sheared))
        rcp += int(np.count_nonzero(out.rcp_limited))
    return capped, rcp


def test_cpp_equals_python_on_the_matrix(project_root: Path, cpp_utility: Path, tmp_path: Path) -> None:  # noqa: F811
    """Every 250th matrix state through both CSV tools: outputs to 1e-10, regimes and limiters equal."""
    rows = matrix.csv_rows(CROSS_STRIDE)
    states = write_states(tmp_path / "states.csv", COLUMNS, rows)
    cpp_rows, python_rows = evaluate_with_both_tools(project_root, cpp_utility, states, tmp_path)
    assert len(cpp_rows) == len(python_rows) == len(rows) > 1e5
    print(f"\nstress matrix, C++ = Python: {len(rows)} states")

    failures = compare_rows(cpp_rows, python_rows)
    regimes, derived_capped, derived_rcp = {}, 0, 0
    for ours in cpp_rows:
        regimes[ours["regime"]] = regimes.get(ours["regime"], 0) + 1
        phi, shear = float(ours["phi"]), float(ours["shear_rate"])
        # The C++ side's limiters, derived from its outputs and the contract's inputs:
        # ν = s/(ρp φ u') (ρp = 1) above the cap; φ above 0.64 − rcpGap with correlation on
        if ours["regime"] != "inadmissible":
            derived_capped += phi > 0 and shear > 0 and float(ours["s"]) > matrix.NU_MAX * phi * shear
            correlation = ours["effects"] == "all" or "correlation" in ours["effects"]
            derived_rcp += correlation and phi > 0.64 - matrix.RCP_GAP
    assert not failures, f"{len(failures)} disagreements, first: " + "; ".join(failures[:10])
    assert set(regimes) == {"collisional", "jammed", "inadmissible"}, regimes
    capped, rcp = _python_limiters(python_rows)
    assert (derived_capped, derived_rcp) == (capped, rcp)
    assert capped > 1000 and rcp > 1000, (capped, rcp)
