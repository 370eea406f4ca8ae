"""The C++ core and the Python reference agree to 1e-10 through their CSV tools.

Random admissible states (2688 per closure pair; both regimes, every valid combination of the
five effects, every pair of closures of the two tables, div(u) zero and of both signs, u' down to 0 and
1e-12) go through `compliant-spheres evaluate` and through compliantSpheresEvaluate
(built here with g++ from src/); every output (Γ included) must agree to 1e-10 relative, the
regimes exactly (tests/cross_helpers.py: the one comparison and its tolerance).
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
from cross_helpers import (
    assert_rows_agree,
    cpp_utility,  # noqa: F401  (a fixture)
    evaluate_with_both_tools,
    write_states,
)

from compliant_spheres.model import (
    CORRELATION_MODELS,
    NETWORK_MODELS,
    ONSET_MODELS,
    PHIC_MODELS,
    PRESET_NAMES,
    RADIAL_MODELS,
    RESTITUTION_MODELS,
)

EFFECT_NAMES = ("pairDistribution", "friction", "correlation", "compliance", "contactNetwork")
COLUMNS = ["phi", "shear_rate", "div_u", "kn", "rho_p", "sigma", "e", "mu", "beta0", "phic"]
COLUMNS += ["effects", "radial", "restitution", "correlation", "critical", "preset", "network", "onset"]
ROWS_PER_MATERIAL = 14
MATERIALS_PER_COMBINATION = 8  # x 24 valid effect sets x closure pairs x 14 rows


def effect_spellings() -> list[str]:
    """Every valid effect set (contactNetwork needs compliance), spelled as users would."""
    spellings = []
    for bits in itertools.product((False, True), repeat=5):
        on = [name for name, flag in zip(EFFECT_NAMES, bits, strict=True) if flag]
        if "contactNetwork" in on and "compliance" not in on:
            continue
        spellings.append("all" if len(on) == 5 else "+".join(on) if on else "none")
    return spellings


def random_states(seed: int = 20240611) -> list[list[str]]:
    """Rows of the CSV contract: groups of rows share a material; text in full precision."""
    rng = np.random.default_rng(seed)
    rows: list[list[str]] = []
    # Every pair of the radial and restitution tables, and empty cells (= the preset's) beside the
    # others; every other row of the correlation-length, critical-volume-fraction, network
    # stress-ratio and network-onset tables; every preset, alone and with families overridden
    closures = [(r, s, "", "", "", "", "") for r, s in itertools.product(RADIAL_MODELS, RESTITUTION_MODELS)]
    closures += [
        (RADIAL_MODELS[-1], "", "", "", "", "", ""),
        ("", RESTITUTION_MODELS[-1], "", "", "", "", ""),
    ]
    closures += [("", "", name, "", "", "", "") for name in CORRELATION_MODELS[1:]]
    closures += [("", "", "", name, "", "", "") for name in PHIC_MODELS[1:]]
    closures += [("", "", "", "", "", name, "") for name in NETWORK_MODELS[1:]]
    closures += [("", "", "", "", "", "", name) for name in ONSET_MODELS[1:]]
    closures += [("", "", "", "", name, "", "") for name in PRESET_NAMES[1:]]
    closures += [
        (
            RADIAL_MODELS[0],
            "",
            CORRELATION_MODELS[0],
            "",
            PRESET_NAMES[-1],
            NETWORK_MODELS[0],
            ONSET_MODELS[0],
        )
    ]
    for effects, names in itertools.product(effect_spellings(), closures):
        compliance = effects == "all" or "compliance" in effects
        for _ in range(MATERIALS_PER_COMBINATION):
            sigma = 10 ** rng.uniform(-4, -2)
            rho_p = rng.uniform(1000, 8000)
            e = rng.uniform(0.05, 0.999)
            mu = 0.0 if rng.random() < 0.15 else rng.uniform(0, 2)
            beta0 = -1.0 if rng.random() < 0.05 else rng.uniform(-1, 1)  # -1: the limit eps = e
            phic = rng.uniform(0.5, 0.635) if rng.random() < 0.2 else None
            kappa_star = 10 ** rng.uniform(1, 11)
            reference_rate = 10 ** rng.uniform(-1, 3)
            kn = kappa_star * rho_p * sigma**3 * reference_rate**2 if compliance else None
            for _ in range(ROWS_PER_MATERIAL):
                phi = rng.uniform(0, 0.7)
                draw = rng.random()
                shear_rate = 0.0 if draw < 0.05 else 1e-12 if draw < 0.08 else 10 ** rng.uniform(-3, 4)
                kind = rng.integers(3)  # simple shear, expansion, compression
                div_u = 0.0 if kind == 0 else (1 if kind == 1 else -1) * 10 ** rng.uniform(-6, 3)
                rows.append(
                    [
                        repr(phi),
                        repr(shear_rate),
                        repr(div_u),
                        "" if kn is None else repr(kn),
                        repr(rho_p),
                        repr(sigma),
                        repr(e),
                        repr(mu),
                        repr(beta0),
                        "" if phic is None else repr(phic),
                        effects,
                        *names,
                    ]
                )
    return rows


def test_cpp_and_python_agree_on_random_states(
    project_root: Path,
    cpp_utility: Path,  # noqa: F811
    tmp_path: Path,
) -> None:
    """Every output within 1e-10 relative, the regimes equal, for 2688 random states per closure pair."""
    rows = random_states()
    # A shuffled second half: rows of one material are not always consecutive
    order = np.random.default_rng(7).permutation(len(rows) // 2) + len(rows) // 2
    rows = rows[: len(rows) // 2] + [rows[index] for index in order]
    states = write_states(tmp_path / "states.csv", COLUMNS, rows)

    cpp_rows, python_rows = evaluate_with_both_tools(project_root, cpp_utility, states, tmp_path)
    assert len(cpp_rows) == len(python_rows) == len(rows)
    assert_rows_agree(cpp_rows, python_rows)
    regimes = {"collisional": 0, "jammed": 0, "inadmissible": 0}
    for row in cpp_rows:
        regimes[row["regime"]] += 1
    # Both regimes (and rigid dense points) were exercised
    assert regimes["collisional"] > 1000 and regimes["jammed"] > 500 and regimes["inadmissible"] > 100, (
        regimes
    )
