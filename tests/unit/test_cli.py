"""The `compliant-spheres` command: evaluate (flags and CSV), curves, errors, --help."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

COMMAND = [sys.executable, "-m", "compliant_spheres"]
TABLE_ROWS = [
    # MODEL.md check 6, dimensional with ρp = σ = u' = 1 so that kn = κ*
    {"phi": "0.55", "shear_rate": "1", "kn": "10", "rho_p": "1", "sigma": "1", "e": "0.7", "mu": "0.5"},
    {"phi": "0.58", "shear_rate": "1", "kn": "1000", "rho_p": "1", "sigma": "1", "e": "0.7", "mu": "0.5"},
    {"phi": "0.60", "shear_rate": "1", "kn": "1e5", "rho_p": "1", "sigma": "1", "e": "0.7", "mu": "0.5"},
    {
        "phi": "0.55",
        "shear_rate": "1",
        "kn": "1e4",
        "rho_p": "1",
        "sigma": "1",
        "e": "0.7",
        "mu": "0.5",
        "radial": "Torquato",
        "restitution": "ChialvoSundaresan2013",
    },
    {
        "phi": "0.55",
        "shear_rate": "1",
        "kn": "",
        "rho_p": "1",
        "sigma": "1",
        "e": "0.7",
        "mu": "0.5",
        "effects": "pairDistribution+friction+correlation",
    },
    {
        "phi": "0.60",
        "shear_rate": "1",
        "kn": "",
        "rho_p": "1",
        "sigma": "1",
        "e": "0.7",
        "mu": "0.5",
        "effects": "pairDistribution+friction+correlation",
    },
]
EXPECTED = [
    ("0.8965", "0.52728", "collisional"),
    ("10.684", "5.1516", "collisional"),
    ("821.44", "324.29", "jammed"),
    ("3.4834", "1.8864", "collisional"),  # MODEL.md check 6, as printed
    ("5.3191", "3.1285", "collisional"),
    ("nan", "nan", "inadmissible"),
]
COLUMNS = [
    "phi",
    "shear_rate",
    "div_u",
    "kn",
    "rho_p",
    "sigma",
    "e",
    "mu",
    "beta0",
    "phic",
    "effects",
    "radial",
    "restitution",
]


def run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run the command and capture its output."""
    return subprocess.run([*COMMAND, *args], capture_output=True, text=True, cwd=cwd)


def write_states(path: Path, rows: list[dict[str, str]]) -> None:
    """Write an input table with every column of the contract."""
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)


def test_evaluate_table_round_trip(tmp_path: Path) -> None:
    """CSV in, CSV out: input columns kept, outputs in full precision, MODEL.md values."""
    states, results = tmp_path / "states.csv", tmp_path / "results.csv"
    write_states(states, TABLE_ROWS)
    done = run("evaluate", "--input", str(states), "--output", str(results))
    assert done.returncode == 0, done.stderr
    with open(results, newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert list(rows[0].keys()) == [
        *COLUMNS,
        "T",
        "p",
        "s",
        "ratio",
        "L",
        "regime",
        "collision_frequency",
        "pPrime",
        "Gamma",  # appended: the columns before it keep their order
    ]
    for row, (p, s, regime) in zip(rows, EXPECTED, strict=True):
        assert row["regime"] == regime
        if p == "nan":
            assert row["p"] == "nan" and row["T"] == "nan"
        else:
            assert f"{float(row['p']):.4e}" == f"{float(p):.4e}"
            assert f"{float(row['s']):.4e}" == f"{float(s):.4e}"
            assert len(row["T"]) > 12  # full double precision, not rounded
    assert rows[0]["phi"] == "0.55" and rows[0]["kn"] == "10"


def test_evaluate_table_bad_row_writes_nothing(tmp_path: Path) -> None:
    """A bad row is reported with its number; no output file appears."""
    states, results = tmp_path / "states.csv", tmp_path / "results.csv"
    write_states(states, [TABLE_ROWS[0], {**TABLE_ROWS[1], "e": "1.3"}, TABLE_ROWS[2]])
    done = run("evaluate", "--input", str(states), "--output", str(results))
    assert done.returncode != 0
    assert "row 2" in done.stderr and "e = 1.3 is out of range; admissible: 0 < e < 1" in done.stderr
    assert not results.exists() and not list(tmp_path.glob(".results*"))


def test_evaluate_table_bad_state_row(tmp_path: Path) -> None:
    """A state outside the domain names the row and the column."""
    states, results = tmp_path / "states.csv", tmp_path / "results.csv"
    write_states(states, [TABLE_ROWS[0], TABLE_ROWS[1], {**TABLE_ROWS[2], "phi": "1.2"}])
    done = run("evaluate", "--input", str(states), "--output", str(results))
    assert done.returncode != 0 and "row 3: phi = 1.2" in done.stderr
    assert not results.exists()


def test_evaluate_one_state_json() -> None:
    """One state from flags, as JSON, with the dimensionless forms."""
    done = run(
        "evaluate",
        "--phi",
        "0.5",
        "--shear-rate",
        "1",
        "--kn",
        "1e11",
        "--rho-p",
        "1",
        "--sigma",
        "1",
        "--e",
        "0.7",
        "--mu",
        "0.5",
        "--json",
    )
    assert done.returncode == 0, done.stderr
    values = json.loads(done.stdout)
    assert f"{values['p_star']:.4e}" == "1.2181e+00" and f"{values['T_star']:.4e}" == "1.7243e-01"
    assert values["regime"] == "collisional" and values["kappa_star"] == 1e11


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--e", "1.5"], "e = 1.5 is out of range"),
        (["--mu", "-1"], "mu = -1.0 is out of range"),
        (["--effects", "contactNetwork"], "contactNetwork only together with compliance"),
        (["--effects", "friction+magic"], "effects = 'friction+magic'"),
        (["--phic", "0.7"], "phic = 0.7"),
        (["--kn", "-3"], "kn = -3.0"),
    ],
)
def test_evaluate_bad_flag(flags: list[str], message: str) -> None:
    """Each bad argument exits non-zero with its message."""
    base = {
        "--phi": "0.5",
        "--shear-rate": "1",
        "--kn": "1e4",
        "--rho-p": "1",
        "--sigma": "1",
        "--e": "0.7",
        "--mu": "0.5",
    }
    for flag, value in zip(flags[::2], flags[1::2], strict=True):
        base[flag] = value
    done = run("evaluate", *[item for pair in base.items() for item in pair])
    assert done.returncode != 0 and message in done.stderr, done.stderr


def test_curves_writes_figures_and_numbers(tmp_path: Path) -> None:
    """`curves` writes Figs 5–7 and the CSV behind them (MODEL.md table points on it)."""
    done = run("curves", "--kappa", "1e1,1e5", "--out", str(tmp_path / "out"))
    assert done.returncode == 0, done.stderr
    names = {p.name for p in (tmp_path / "out").iterdir()}
    assert {"fig5_pressure.png", "fig6_shear_stress.png", "fig7_stress_ratio.png", "curves.csv"} <= names
    with open(tmp_path / "out" / "curves.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    point = next(r for r in rows if r["kappa_star"] == "10.0" and abs(float(r["phi"]) - 0.55) < 1e-12)
    assert f"{float(point['p_star']):.4e}" == "8.9650e-01"
    assert {r["kappa_star"] for r in rows} == {"10.0", "100000.0", ""}


@pytest.mark.parametrize("command", [[], ["evaluate"], ["curves"]])
def test_help(command: list[str]) -> None:
    """Every command has a --help."""
    done = run(*command, "--help")
    assert done.returncode == 0 and "usage: compliant-spheres" in done.stdout


def test_generate_keeps_results_unless_overwrite(tmp_path: Path, project_root: Path) -> None:
    """`generate` refuses to replace a case holding a run's time folders without --overwrite."""
    scene = str(project_root / "tutorials" / "homogeneousShear" / "scene.toml")
    case = tmp_path / "case"
    assert run("generate", scene, "--case", str(case)).returncode == 0
    (case / "0.005").mkdir()
    (case / "0.005" / "U.particles").write_text("kept")
    refused = run("generate", scene, "--case", str(case))
    assert refused.returncode != 0 and "--overwrite" in refused.stderr
    assert (case / "0.005" / "U.particles").read_text() == "kept"
    assert run("generate", scene, "--case", str(case), "--overwrite").returncode == 0
    assert not (case / "0.005").exists() and (case / "system" / "controlDict").is_file()
