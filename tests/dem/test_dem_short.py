"""One short DEM point, end to end through `compliant-spheres dem-compare`, and its resolution:
p*, s*, T* do not change beyond their error bars when dt is halved or N doubled, while the same
criterion does see a 2 % change of φ (so the comparison can fail)."""

from __future__ import annotations

import csv
import json
import math
import subprocess
from pathlib import Path

import pytest

from compliant_spheres.dem.grid import grid_points
from compliant_spheres.dem.point import run_point

# φ = 0.56, κ* = 1e4: collisional, close enough to φc for the contact network to matter.
SHORT = {"particles": 250, "transient_strain": 2.0, "averaging_strain": 8.0, "block_strain": 1.0}
COMPARED = ("p_star", "s_star", "T_star")
SIGMAS = 3.0  # |a − b| < 3 sqrt(σa² + σb²): 99.7 % if both are right


def _point(out: Path, phi: float = 0.56, **dem) -> dict:
    """Run one short point (e = 0.7, μ = 0.5, κ* = 1e4) into out."""
    (point,) = grid_points(out, 0.7, 0.5, [1e4], [phi], {**SHORT, **dem})
    return run_point(point.scene, point.folder, progress=False)


def _agree(a: dict, b: dict) -> dict[str, float]:
    """|a − b| in units of the combined error bar, per quantity."""
    out = {}
    for name in COMPARED:
        x, y = a["means"][name], b["means"][name]
        out[name] = abs(x["value"] - y["value"]) / math.hypot(x["error"], y["error"])
    return out


@pytest.fixture(scope="module")
def base(tmp_path_factory: pytest.TempPathFactory, project_root: Path) -> tuple[Path, dict]:
    """The base point, run by the command line as a user would."""
    out = tmp_path_factory.mktemp("dem") / "base"
    command = [
        str(project_root / ".venv" / "bin" / "compliant-spheres"),
        "dem-compare",
        "--kappa",
        "1e4",
        "--phi",
        "0.56",
        "--particles",
        "250",
        "--transient-strain",
        "2",
        "--averaging-strain",
        "8",
        "--block-strain",
        "1",
        "--out",
        str(out),
        "--no-progress",
    ]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    (point,) = grid_points(out, 0.7, 0.5, [1e4], [0.56], SHORT)
    return out, json.loads((point.folder / "results.json").read_text())


def test_short_point_is_steady_and_physical(base: tuple[Path, dict]) -> None:
    """Averages finite with error bars of a few %, no drift, overlaps small at κ* = 1e4, Z in (0, 12)."""
    _, results = base
    for name in COMPARED:
        mean = results["means"][name]
        assert mean["value"] > 0 and 0 < mean["error"] < 0.1 * mean["value"], (name, mean)
    assert all(abs(d) < 4 for d in results["drift_in_error_bars"].values()), results["drift_in_error_bars"]
    assert 0 < results["max_overlap"] < 0.1
    assert 0 < results["means"]["coordination"]["value"] < 12
    assert 0.2 < results["means"]["ratio"]["value"] < 0.8  # friction-dominated s/p of dense flow


def test_comparison_table_and_figures(base: tuple[Path, dict]) -> None:
    """dem-compare's table holds model/DEM ratios equal to model over DEM, and both costs."""
    out, results = base
    with open(out / "comparison.csv") as handle:
        (row,) = list(csv.DictReader(handle))
    assert float(row["p_star_dem"]) == pytest.approx(results["means"]["p_star"]["value"])
    ratio = float(row["p_star_model"]) / float(row["p_star_dem"])
    assert float(row["p_star_model_over_dem"]) == pytest.approx(ratio)
    assert float(row["dem_wall_s"]) > 0 and 0 < float(row["model_us_per_state"]) < 1e3
    for name in ("fig5_pressure_dem.png", "fig6_shear_stress_dem.png", "fig7_stress_ratio_dem.png"):
        assert (out / name).stat().st_size > 10_000
    assert "| 1e+04 | 0.56 |" in (out / "comparison.md").read_text()


def test_halved_time_step_and_doubled_n_agree_but_phi_does_not(
    base: tuple[Path, dict], tmp_path: Path
) -> None:
    """dt/2 and 2N within 3 error bars of the base point; φ + 0.02 outside them."""
    _, results = base
    halved = _point(tmp_path / "halved", dt_fraction=1 / 120)
    doubled = _point(tmp_path / "doubled", particles=500)
    denser = _point(tmp_path / "denser", phi=0.58)
    for other in (halved, doubled):
        print({name: (other["means"][name]["value"], other["means"][name]["error"]) for name in COMPARED})
        assert max(_agree(results, other).values()) < SIGMAS, _agree(results, other)
    assert min(_agree(results, denser).values()) > SIGMAS, _agree(results, denser)
