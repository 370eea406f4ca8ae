"""The C++ core and the Python reference agree to 1e-10 through their CSV tools.

Random admissible states (2688 per closure pair; both regimes, every valid combination of the
five effects, every pair of closures of the two tables, div(u) zero and of both signs, u' down to 0 and
1e-12) go through `compliant-spheres evaluate` and through compliantSpheresEvaluate
(built here with g++ from src/); every output must agree to 1e-10 relative, the regimes
exactly.
"""

from __future__ import annotations

import csv
import itertools
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.model import RADIAL_MODELS, RESTITUTION_MODELS

EFFECT_NAMES = ("pairDistribution", "friction", "correlation", "compliance", "contactNetwork")
COLUMNS = ["phi", "shear_rate", "div_u", "kn", "rho_p", "sigma", "e", "mu", "beta0", "phic"]
COLUMNS += ["effects", "radial", "restitution"]
COMPARED = ["T", "p", "s", "ratio", "L", "collision_frequency", "pPrime"]
TOLERANCE = 1e-10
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
    # Every pair of the two closure tables, and empty cells (= the default) beside the others
    closures = list(itertools.product(RADIAL_MODELS, RESTITUTION_MODELS))
    closures += [(RADIAL_MODELS[-1], ""), ("", RESTITUTION_MODELS[-1])]
    for effects, (radial, restitution) in itertools.product(effect_spellings(), closures):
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
                        radial,
                        restitution,
                    ]
                )
    return rows


def relative_difference(a: float, b: float) -> float:
    """|a − b| / max(|a|, |b|); 0 when equal (including both NaN or both infinite)."""
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0
    return abs(a - b) / max(abs(a), abs(b))


@pytest.fixture(scope="module")
def cpp_utility(project_root: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """compliantSpheresEvaluate built with plain g++ from the core headers."""
    target = tmp_path_factory.mktemp("cross") / "compliantSpheresEvaluate"
    source = project_root / "src" / "utilities" / "compliantSpheresEvaluate" / "compliantSpheresEvaluate.C"
    include = project_root / "src" / "compliantSpheres"
    built = subprocess.run(
        [
            "g++",
            "-std=c++11",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            f"-I{include}",
            str(source),
            "-o",
            str(target),
        ],
        capture_output=True,
        text=True,
    )
    assert built.returncode == 0, built.stderr
    return target


def python_cli(project_root: Path) -> str:
    """The console script of the venv (or the one on PATH)."""
    venv = project_root / ".venv" / "bin" / "compliant-spheres"
    found = str(venv) if venv.is_file() else shutil.which("compliant-spheres")
    assert found, "compliant-spheres is not installed (run the project's set-up)"
    return found


def read_rows(path: Path) -> list[dict[str, str]]:
    """A CSV as dicts."""
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def evaluate_with_both_tools(
    project_root: Path, cpp_utility: Path, states: Path, out_dir: Path
) -> tuple[list[dict[str, str]], list[dict[str, str]]]:
    """The rows of compliantSpheresEvaluate and of `compliant-spheres evaluate` for one input table."""
    cpp_out, python_out = out_dir / "cpp.csv", out_dir / "python.csv"
    cpp = subprocess.run(
        [str(cpp_utility), "-input", str(states), "-output", str(cpp_out)], capture_output=True, text=True
    )
    assert cpp.returncode == 0, cpp.stderr
    python = subprocess.run(
        [python_cli(project_root), "evaluate", "--input", str(states), "--output", str(python_out)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert python.returncode == 0, python.stderr
    return read_rows(cpp_out), read_rows(python_out)


def test_cpp_and_python_agree_on_random_states(project_root: Path, cpp_utility: Path, tmp_path: Path) -> None:
    """Every output within 1e-10 relative, the regimes equal, for 2688 random states per closure pair."""
    rows = random_states()
    # A shuffled second half: rows of one material are not always consecutive
    order = np.random.default_rng(7).permutation(len(rows) // 2) + len(rows) // 2
    rows = rows[: len(rows) // 2] + [rows[index] for index in order]
    states = tmp_path / "states.csv"
    with open(states, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(COLUMNS)
        writer.writerows(rows)

    cpp_rows, python_rows = evaluate_with_both_tools(project_root, cpp_utility, states, tmp_path)
    assert len(cpp_rows) == len(python_rows) == len(rows)
    regimes = {"collisional": 0, "jammed": 0, "inadmissible": 0}
    failures = []
    for number, (ours, theirs) in enumerate(zip(cpp_rows, python_rows, strict=True), start=1):
        assert [ours[name] for name in COLUMNS] == [theirs[name] for name in COLUMNS]
        regimes[ours["regime"]] += 1
        if ours["regime"] != theirs["regime"]:
            failures.append(f"row {number}: regime {ours['regime']} vs {theirs['regime']}")
            continue
        for name in COMPARED:
            difference = relative_difference(float(ours[name]), float(theirs[name]))
            if not difference <= TOLERANCE:
                failures.append(f"row {number}: {name} {ours[name]} vs {theirs[name]} ({difference:.3g})")
    assert not failures, f"{len(failures)} disagreements, first: " + "; ".join(failures[:10])
    # Both regimes (and rigid dense points) were exercised
    assert regimes["collisional"] > 1000 and regimes["jammed"] > 500 and regimes["inadmissible"] > 100, (
        regimes
    )
