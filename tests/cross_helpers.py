"""The one comparison of the C++ core with the Python reference, and its one tolerance.

Both implementations are driven through their CSV tools (the contract of
compliant_spheres.table, which an outside reference also uses): compliantSpheresEvaluate built
here with g++ from src/, and `compliant-spheres evaluate`. Every cross test (random states, the
stress matrix, the fault-and-abuse cases, Γ's balance) compares their rows with
`compare_rows`, so there is one rule: regimes equal, every number within CROSS_TOLERANCE.
"""

from __future__ import annotations

import csv
import math
import shutil
import subprocess
from pathlib import Path

import pytest

from compliant_spheres.table import OUTPUT_COLUMNS

# Relative agreement of every output of the two codes at the same inputs. Both evaluate the same
# formulas in double precision, not always in the same order, and the T solve stops at 1e-14 on
# T^½ (docs/model-notes.md "The T solve"). Measured 2026-12-16 (g++ -O2, numpy): worst 7e-15 over
# the 21,504 random states of test_cross_cpp_python.py and 4e-15 over the 166,960 stress-matrix
# states. 1e-10 leaves room for other compilers and flags (fused multiply-add, -O3) and for the
# amplification of round-off by 1/(φc − φ) near φc, and still catches any change of a formula.
CROSS_TOLERANCE = 1e-10

# The one looser comparison, and why: tests/openfoam/test_openfoam_library.py compares the fields OpenFOAM
# wrote with the Python reference at the *nominal* state of the case (φ, u' = wall speed/gap), not
# at the same inputs: the solver's u' is fvc::grad of a solved velocity field, which is linear only
# to the solver's tolerance (that test asserts U to this tolerance too). The core's arithmetic is
# held to CROSS_TOLERANCE above; this one bounds the flow solution's departure from the nominal state.
FIELD_TOLERANCE = 1e-6

# The numeric outputs of the contract (every output column but the regime's name)
COMPARED: tuple[str, ...] = tuple(name for name in OUTPUT_COLUMNS if name != "regime")


def relative_difference(a: float, b: float) -> float:
    """|a − b| / max(|a|, |b|); 0 when equal (including both NaN or both infinite)."""
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0
    return abs(a - b) / max(abs(a), abs(b))


def build_evaluator(project_root: Path, target: Path) -> Path:
    """compliantSpheresEvaluate built with plain g++ from the core headers (no OpenFOAM)."""
    source = project_root / "src" / "utilities" / "compliantSpheresEvaluate" / "compliantSpheresEvaluate.C"
    include = project_root / "src" / "compliantSpheres"
    flags = ["-std=c++11", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{include}"]
    built = subprocess.run(["g++", *flags, str(source), "-o", str(target)], capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    return target


@pytest.fixture(scope="module")
def cpp_utility(project_root: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """compliantSpheresEvaluate, built once per test module."""
    return build_evaluator(project_root, tmp_path_factory.mktemp("cross") / "compliantSpheresEvaluate")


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


def write_states(path: Path, header: list[str], rows: list[list[str]]) -> Path:
    """An input table of the contract."""
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)
    return path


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


def compare_rows(cpp_rows: list[dict[str, str]], python_rows: list[dict[str, str]]) -> list[str]:
    """The disagreements of two output tables (empty when they agree): the input columns and the
    regime must be equal, every number within CROSS_TOLERANCE (relative)."""
    assert len(cpp_rows) == len(python_rows)
    failures = []
    for number, (ours, theirs) in enumerate(zip(cpp_rows, python_rows, strict=True), start=1):
        inputs = [name for name in ours if name not in OUTPUT_COLUMNS]
        if [ours[name] for name in inputs] != [theirs.get(name) for name in inputs]:
            failures.append(f"row {number}: the input columns differ")
        if ours["regime"] != theirs["regime"]:
            failures.append(f"row {number}: regime {ours['regime']} vs {theirs['regime']}")
            continue
        for name in COMPARED:
            difference = relative_difference(float(ours[name]), float(theirs[name]))
            if not difference <= CROSS_TOLERANCE:
                failures.append(f"row {number}: {name} {ours[name]} vs {theirs[name]} ({difference:.3g})")
    return failures


def assert_rows_agree(cpp_rows: list[dict[str, str]], python_rows: list[dict[str, str]]) -> None:
    """compare_rows, as an assertion that quotes the first ten disagreements."""
    failures = compare_rows(cpp_rows, python_rows)
    assert not failures, f"{len(failures)} disagreements, first: " + "; ".join(failures[:10])
