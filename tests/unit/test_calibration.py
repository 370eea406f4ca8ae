"""`compliant-spheres calibrate` (dem/calibration.py): the fit recovers known constants, and the
stored DEM points (docs/dem-calibration/points.csv) give the stored fit, residuals and validation."""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.dem import calibration as cal
from compliant_spheres.model import PRESETS, ClosureConstants

STORED = Path(__file__).resolve().parents[2] / "docs" / "dem-calibration"


def synthetic_points(constants: ClosureConstants) -> list[cal.DemPoint]:
    """'DEM' points that are the calibrated preset's model with these constants (no noise)."""
    grid = [(e, mu, kappa) for e in (0.7, 0.9) for mu in (0.1, 0.3, 0.5) for kappa in (1e3, 1e4, 1e5)]
    blank = dict.fromkeys(
        ("p_star_error", "s_star_error", "ratio_error", "T_star", "T_star_error", "coordination"), 0.0
    )
    points = []
    for e, mu, kappa in grid:
        for phi in (0.5, 0.54, 0.58, 0.62):
            point = cal.DemPoint(
                e,
                mu,
                kappa,
                phi,
                1.0,
                s_star=1.0,
                ratio=1.0,
                particles=0,
                strain_averaged=0.0,
                wall_seconds=0.0,
                **blank,
            )
            p, s, ratio = cal.model_values([point], "calibrated", constants)[0]
            points.append(dataclasses.replace(point, p_star=p, s_star=s, ratio=ratio))
    return points


def test_fit_recovers_known_constants() -> None:
    """From FREE_CONSTANTS' starting values, the preset's free constants come back to 1e-6 relative."""
    truth = dataclasses.replace(  # the preset's fixed constants, other free ones
        PRESETS["calibrated"].constants,
        radial_dense=0.8,
        correlation_exponent=1.0,
        correlation_coefficient=1.1,
        correlation_onset=0.38,
        phic_rough=0.56,
        phic_friction=0.3,
        network_ratio_smooth=0.2,
        network_ratio_rough=0.45,
        contact_duration_divisor=4.0,
    )
    fit = cal.fit_constants(synthetic_points(truth), "calibrated")
    for name in PRESETS["calibrated"].free:
        assert getattr(fit.constants, name) == pytest.approx(getattr(truth, name), rel=1e-6), name
    assert fit.rms < 1e-8


def test_held_out_points_are_never_fitted() -> None:
    """Whole (e, μ) pairs and φ values are held out; the rest is fitted."""
    points = synthetic_points(PRESETS["calibrated"].constants)
    held = [p for p in points if cal.is_held_out(p, cal.parse_pairs("0.7:0.3,0.9:0.5"), [0.58])]
    assert len(held) == 2 * 12 + 4 * 3  # two pairs, and phi = 0.58 of the four others
    assert all((p.e, p.mu) in ((0.7, 0.3), (0.9, 0.5)) or p.phi == 0.58 for p in held)
    with pytest.raises(
        ValueError, match=r"--hold-out = '0.7-0.3' is out of range; admissible: comma-separated"
    ):
        cal.parse_pairs("0.7-0.3")


def test_a_state_run_twice_counts_once_by_its_larger_run() -> None:
    """largest_runs keeps one point per (e, μ, κ*, φ), the one with the most spheres; others stay."""
    points = synthetic_points(PRESETS["calibrated"].constants)
    small = points[0]
    large = dataclasses.replace(small, particles=4 * small.particles, p_star=2 * small.p_star)
    kept = cal.largest_runs([large, *points])
    assert len(kept) == len(points) and large in kept and small not in kept
    assert kept == sorted(kept, key=lambda p: (p.e, p.mu, p.kappa_star, p.phi))
    assert cal.largest_runs(points) == sorted(points, key=lambda p: (p.e, p.mu, p.kappa_star, p.phi))


def test_the_fit_weighs_residuals_beyond_the_targets_edge_quartically() -> None:
    """Σ r²(1 + (r/ln 1.5)²): r itself for small r, √2 r at the edge ln 1.5, √5 r at twice it."""
    edge = math.log(1.5)
    r = np.array([1e-6, edge, -2.0 * edge])
    expected = [1e-6, math.sqrt(2.0) * edge, -2.0 * math.sqrt(5.0) * edge]
    assert cal.objective_residuals(r) == pytest.approx(expected)


def test_targets_are_judged_as_the_issue_states() -> None:
    """p*, s* within 1.5× and s/p within 10 %: the edges are in, beyond them out."""
    ratios = np.array([[1.5, 1 / 1.5, 1.099], [1.51, 1.0, 1.0], [1.0, 1.0, 0.89]])
    assert list(cal.meets_targets(ratios)) == [True, False, False]


def calibrate(*arguments: str) -> subprocess.CompletedProcess[str]:
    """`compliant-spheres calibrate ...` in this interpreter."""
    command = [sys.executable, "-c", "from compliant_spheres.cli import main; raise SystemExit(main())"]
    return subprocess.run([*command, "calibrate", *arguments], capture_output=True, text=True, timeout=300)


def test_stored_points_reproduce_the_stored_fit(tmp_path: Path) -> None:
    """docs/dem-calibration: the command line of fit.json refits points.csv to its constants and ratios."""
    stored = json.loads((STORED / "fit.json").read_text())
    pairs = ",".join(f"{e}:{mu}" for e, mu in stored["hold_out"])
    done = calibrate(str(STORED / "points.csv"), "--hold-out", pairs, "--json", str(tmp_path / "fit.json"))
    assert done.returncode == 0, done.stderr
    fresh = json.loads((tmp_path / "fit.json").read_text())
    for name, value in stored["constants"].items():
        assert fresh["constants"][name] == pytest.approx(value, rel=1e-6), name
        assert getattr(PRESETS["calibrated"].constants, name) == pytest.approx(value, rel=1e-6), name
    assert fresh["rms"] == pytest.approx(stored["rms"], rel=1e-6)
    for table in ("fitted", "held"):
        for new, old in zip(fresh[table], stored[table], strict=True):
            for key in ("p_ratio", "s_ratio", "ratio_ratio"):
                assert new[key] == pytest.approx(old[key], rel=1e-6), (new, old)
    assert "held out (validation): model/DEM" in done.stdout and "targets met at" in done.stdout


def test_bad_input_is_exit_2_naming_it(tmp_path: Path) -> None:
    """A missing folder, a bad --hold-out, an unknown constant or preset: exit 2 and the name."""
    cases = {
        ("calibrate-missing",): "points = ",
        (str(STORED / "points.csv"), "--hold-out", "0.7/0.3"): "--hold-out = '0.7/0.3' is out of range",
        (str(STORED / "points.csv"), "--free", "radius"): "--free 'radius' is out of range",
        (str(STORED / "points.csv"), "--preset", "best"): "preset = 'best' is out of range",
    }
    for arguments, message in cases.items():
        done = calibrate(*(str(tmp_path / a) if a == "calibrate-missing" else a for a in arguments))
        assert done.returncode == 2 and message in done.stderr, (arguments, done.stderr)
    assert calibrate("--help").returncode == 0


def test_cross_validation_leaves_each_pair_out() -> None:
    """Model-made points, one pair's p* doubled: left out, that pair is scored against the clean fit."""
    points = synthetic_points(PRESETS["calibrated"].constants)
    doubled = [
        dataclasses.replace(p, p_star=2 * p.p_star) if (p.e, p.mu) == (0.9, 0.5) else p for p in points
    ]
    scores = cal.cross_validate(doubled, "calibrated", ("radial_dense", "network_ratio_rough"))
    assert [(s.e, s.mu) for s in scores] == [(e, mu) for e in (0.7, 0.9) for mu in (0.1, 0.3, 0.5)]
    assert all(s.in_range == 12 for s in scores)
    assert scores[-1].met == 0  # fitted on the five clean pairs: p* is half the 'DEM' everywhere
    assert np.allclose(scores[-1].residuals.reshape(-1, 3)[:, 0], -np.log(2), atol=1e-6)
