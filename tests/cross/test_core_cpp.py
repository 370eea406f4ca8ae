"""The pure C++ core (src/compliantSpheres) and its CSV utility, built with the real g++.

The core's own checks (MODEL.md "Checks every implementation must pass" 1–6, input errors,
robustness) live in tests/cpp/testCompliantSpheres.C; this file compiles it and the utility
compliantSpheresEvaluate into pytest's tmp_path, runs them and asserts on what they print
and write.
"""

from __future__ import annotations

import csv
import math
import re
import subprocess
from pathlib import Path

import pytest
from cross_helpers import write_states as write_csv

CXXFLAGS = ["-std=c++11", "-O2", "-Wall", "-Wextra", "-Werror", "-Wold-style-cast"]
INPUT_HEADER = ["phi", "shear_rate", "kn", "rho_p", "sigma", "e", "mu", "effects", "radial", "restitution"]
OUTPUT_COLUMNS = ["T", "p", "s", "ratio", "L", "regime", "collision_frequency", "pPrime", "Gamma"]
RIGID = "pairDistribution+friction+correlation"

# MODEL.md check 6 (e = 0.7, mu = 0.5, beta0 = 0; rho_p = sigma = u' = 1, so kn = kappa*):
# input row, then p*, s*, s/p, T*, regime.
TABLE = [
    (
        ["0.55", "1", "10", "1", "1", "0.7", "0.5", "", "", ""],
        0.8965,
        0.52728,
        0.58815,
        0.26465,
        "collisional",
    ),
    (
        ["0.58", "1", "1e3", "1", "1", "0.7", "0.5", "all", "", ""],
        10.684,
        5.1516,
        0.48218,
        0.39376,
        "collisional",
    ),
    (["0.60", "1", "1e5", "1", "1", "0.7", "0.5", "", "", ""], 821.44, 324.29, 0.39478, 0.58742, "jammed"),
    (
        ["0.50", "1", "1e11", "1", "1", "0.7", "0.5", "", "", ""],
        1.2181,
        0.88755,
        0.72865,
        0.17243,
        "collisional",
    ),
    (
        ["0.55", "1", "1e4", "1", "1", "0.7", "0.5", "all", "Torquato", "ChialvoSundaresan2013"],
        3.4834,
        1.8864,
        0.54154,
        0.2779,
        "collisional",
    ),
    # The rigid row (compliance off): T* as in the first row, s/p = 3.1285/5.3191
    (
        ["0.55", "1", "", "1", "1", "0.7", "0.5", RIGID, "", ""],
        5.3191,
        3.1285,
        0.58815,
        0.26465,
        "collisional",
    ),
]


def agrees_to(value: float, quoted: float, figures: int = 5) -> bool:
    """Within one unit of the quoted value's last significant figure.

    One unit rather than half: MODEL.md's Torquato row quotes p* = 3.4834 where the model
    gives 3.483348 (a double rounding of 3.48335).
    """
    unit = 10.0 ** (math.floor(math.log10(abs(quoted))) - (figures - 1))
    return abs(value - quoted) <= unit * (1 + 1e-9)


def compile_program(project_root: Path, source: str, target: Path) -> Path:
    """g++ one C++ file against the core headers; fail the test with the compiler's words."""
    command = ["g++", *CXXFLAGS, f"-I{project_root / 'src' / 'compliantSpheres'}", str(project_root / source)]
    built = subprocess.run([*command, "-o", str(target)], capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    return target


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One folder for the binaries of this module."""
    return tmp_path_factory.mktemp("core_cpp")


@pytest.fixture(scope="module")
def utility(project_root: Path, build_dir: Path) -> Path:
    """compliantSpheresEvaluate built with plain g++ (no OpenFOAM)."""
    source = "src/utilities/compliantSpheresEvaluate/compliantSpheresEvaluate.C"
    return compile_program(project_root, source, build_dir / "compliantSpheresEvaluate")


def run(utility: Path, *arguments: str | Path) -> subprocess.CompletedProcess[str]:
    """Run the utility; never raise on a non-zero exit."""
    return subprocess.run([str(utility), *map(str, arguments)], capture_output=True, text=True, timeout=60)


def test_core_checks_pass(project_root: Path, build_dir: Path) -> None:
    """testCompliantSpheres: MODEL.md checks 1–6, closure values, errors, robustness."""
    program = compile_program(
        project_root, "tests/cpp/testCompliantSpheres.C", build_dir / "testCompliantSpheres"
    )
    result = subprocess.run([str(program)], capture_output=True, text=True, timeout=300)
    summary = re.search(r"^(\d+) passed, (\d+) failed$", result.stdout, re.MULTILINE)
    assert summary, result.stdout + result.stderr
    passed, failed = int(summary.group(1)), int(summary.group(2))
    assert failed == 0 and result.returncode == 0, result.stdout
    assert passed >= 200, result.stdout
    assert "FAILED" not in result.stdout
    # The T solve with div(u) != 0 met the independent bisection (check 5)
    worst = re.search(r"check 5: (\d+) states, worst relative difference ([^,]+),", result.stdout)
    assert worst and int(worst.group(1)) > 1000 and float(worst.group(2)) <= 1e-12, result.stdout


def test_utility_round_trip_reproduces_model_table(utility: Path, tmp_path: Path) -> None:
    """The MODEL.md table through the CSV: input columns kept as given, values to 5 s.f."""
    states = write_csv(tmp_path / "states.csv", INPUT_HEADER, [row for row, *_ in TABLE])
    output = tmp_path / "results.csv"
    result = run(utility, "-input", states, "-output", output)
    assert result.returncode == 0, result.stderr
    lines = output.read_text().splitlines()
    assert lines[0] == ",".join(INPUT_HEADER + OUTPUT_COLUMNS)
    with open(output, newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == len(TABLE)
    for row, (inputs, p, s, ratio, T, regime) in zip(rows, TABLE, strict=True):
        assert [row[name] for name in INPUT_HEADER] == inputs  # text as given, e.g. "1e3", "0.60"
        values = {name: float(row[name]) for name in ("T", "p", "s", "ratio", "L", "pPrime")}
        assert agrees_to(values["p"], p), (inputs, values["p"], p)
        assert agrees_to(values["s"], s), (inputs, values["s"], s)
        assert agrees_to(values["ratio"], ratio), (inputs, values["ratio"], ratio)
        assert agrees_to(values["s"] / values["p"], ratio)
        assert agrees_to(values["T"], T), (inputs, values["T"], T)
        assert row["regime"] == regime
        # Full precision: %.17g reads back as the double it printed
        assert all(len(row[name].replace("-", "").replace(".", "")) >= 15 for name in ("T", "p", "s"))


def test_utility_marks_rigid_dense_points_inadmissible(utility: Path, tmp_path: Path) -> None:
    """Rigid spheres at phi >= phic: regime inadmissible, every output `nan`; optional columns absent."""
    header = ["phi", "shear_rate", "rho_p", "sigma", "e", "mu", "effects", "div_u"]
    rows = [
        ["0.60", "1", "1", "1", "0.7", "0.5", RIGID, ""],
        ["0.30", "2", "1", "1", "0.7", "0.5", RIGID, "-3"],
    ]
    output = tmp_path / "results.csv"
    result = run(utility, "-input", write_csv(tmp_path / "states.csv", header, rows), "-output", output)
    assert result.returncode == 0, result.stderr
    with open(output, newline="") as handle:
        dense, dilute = list(csv.DictReader(handle))
    assert dense["regime"] == "inadmissible"
    assert all(dense[name] == "nan" for name in OUTPUT_COLUMNS if name != "regime")
    assert dilute["regime"] == "collisional"
    assert all(math.isfinite(float(dilute[name])) for name in OUTPUT_COLUMNS if name != "regime")


@pytest.mark.parametrize(
    ("bad_row", "message"),
    [
        (
            ["1.5", "1", "1e5", "1", "1", "0.7", "0.5", "", "", ""],
            "phi = 1.5 is out of range; admissible: 0 <= phi < 1",
        ),
        (["0.5", "-2", "1e5", "1", "1", "0.7", "0.5", "", "", ""], "shearRate = -2 is out of range"),
        (
            ["0.5", "1", "1e5", "1", "1", "1.2", "0.5", "", "", ""],
            "e = 1.2 is out of range; admissible: 0 < e < 1",
        ),
        (["0.5", "1", "", "1", "1", "0.7", "0.5", "all", "", ""], "kn = nan is out of range"),
        (["0.5", "1", "1e5", "1", "1", "0.7", "0.5", "friction+wet", "", ""], "effects = 'friction+wet'"),
        (["0.5", "1", "1e5", "1", "1", "0.7", "0.5", "", "Carnahan", ""], "radialDistribution = 'Carnahan'"),
        (["0.5", "1", "1e5", "1", "x", "0.7", "0.5", "", "", ""], "sigma = 'x' is not a number"),
        (["0.5", "1", "1e5", "1", "1", "0.7", "", "", "", ""], "missing value for mu"),
    ],
)
def test_utility_bad_row(utility: Path, tmp_path: Path, bad_row: list[str], message: str) -> None:
    """A bad third row: its number and the reason on stderr, exit 1, no output file written."""
    good = [row for row, *_ in TABLE[:2]]
    states = write_csv(tmp_path / "states.csv", INPUT_HEADER, [*good, bad_row])
    output = tmp_path / "results.csv"
    result = run(utility, "-input", states, "-output", output)
    assert result.returncode == 2
    assert "row 3" in result.stderr and message in result.stderr, result.stderr
    assert not output.exists()
    assert list(tmp_path.iterdir()) == [states]  # no temporary file left behind either


def test_utility_keeps_existing_output_on_failure(utility: Path, tmp_path: Path) -> None:
    """What a previous run wrote is not lost when this run fails."""
    output = tmp_path / "results.csv"
    output.write_text("previous results\n")
    states = write_csv(
        tmp_path / "states.csv", INPUT_HEADER, [["0.5", "1", "1e5", "-1", "1", "0.7", "0.5", "", "", ""]]
    )
    result = run(utility, "-input", states, "-output", output)
    assert result.returncode == 2 and "row 1" in result.stderr and "rhoP = -1" in result.stderr
    assert output.read_text() == "previous results\n"


def test_utility_rejects_bad_header_and_arguments(utility: Path, tmp_path: Path) -> None:
    """Unknown or missing columns and a missing argument are named; exit 1."""
    unknown = write_csv(tmp_path / "unknown.csv", ["phi", "sheer_rate"], [["0.5", "1"]])
    result = run(utility, "-input", unknown, "-output", tmp_path / "out.csv")
    assert result.returncode == 2 and "unknown column(s) 'sheer_rate'" in result.stderr
    missing = write_csv(tmp_path / "missing.csv", ["phi", "shear_rate"], [["0.5", "1"]])
    result = run(utility, "-input", missing, "-output", tmp_path / "out.csv")
    assert result.returncode == 2 and "missing column(s) rho_p, sigma, e, mu" in result.stderr
    result = run(utility, "-input", missing)
    assert result.returncode == 2 and "-input and -output are both required" in result.stderr
    assert not (tmp_path / "out.csv").exists()


def test_utility_help(utility: Path) -> None:
    """-help prints the usage and the CSV columns, exit 0."""
    result = run(utility, "-help")
    assert result.returncode == 0
    assert "Usage: compliantSpheresEvaluate -input states.csv -output results.csv" in result.stdout
    for column in ("phi", "shear_rate", "div_u", "kn", "beta0", "phic", "effects", "radial", "restitution"):
        assert column in result.stdout
    assert ",".join(OUTPUT_COLUMNS) in result.stdout


def test_utility_wmake_files(project_root: Path) -> None:
    """Make/files builds the utility into FOAM_USER_APPBIN; Make/options finds the core headers."""
    make = project_root / "src" / "utilities" / "compliantSpheresEvaluate" / "Make"
    files = (make / "files").read_text().split()
    assert (
        files[0] == "compliantSpheresEvaluate.C" and "$(FOAM_USER_APPBIN)/compliantSpheresEvaluate" in files
    )
    include = re.search(r"EXE_INC\s*=\s*-I(\S+)", (make / "options").read_text())
    assert include and (make.parent / include.group(1) / "compliantSpheres.H").is_file()
