"""Checks of the LAMMPS DEM set-up itself: contact parameters, binary collisions, the time step,
the [dem] section's validation, and a resumed point equal to an uninterrupted one."""

from __future__ import annotations

import json
import math
import re
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.dem.collision import binary_collision
from compliant_spheres.dem.contact import contact
from compliant_spheres.dem.point import PROGRESS_FILE, RESULTS_FILE, describe, prepare, run_point
from compliant_spheres.dem.scene import dem_scene_from_dict

SHORT_DEM = {
    "particles": 200,
    "transient_strain": 0.5,
    "averaging_strain": 2.0,
    "segment_strain": 0.5,
    "sample_strain": 0.02,
    "block_strain": 0.5,
}


def raw_scene(phi: float = 0.56, kappa: float = 1e4, **dem) -> dict:
    """A DEM scene as parsed TOML (σ = 1 mm beads at u' = 10/s)."""
    return {
        "scene": {"name": "dem", "kind": "homogeneousShear"},
        "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kappa_star": kappa},
        "flow": {"phi": phi, "wall_velocity": 0.1, "gap": 0.01},
        "dem": {**SHORT_DEM, **dem},
    }


def test_damping_gives_e_and_contact_time_of_the_linear_oscillator() -> None:
    """γn and t_c from contact.py satisfy e = exp(−γn t_c/2), t_c = π/sqrt(ω0² − γn²/4)."""
    for e in (0.1, 0.5, 0.7, 0.95):
        spring = contact(1e5, e, 0.5)
        omega0 = math.sqrt(1e5 / (math.pi / 12.0))  # m_eff of two spheres of mass π/6
        assert math.exp(-spring.gamma_n * spring.contact_time / 2) == pytest.approx(e, rel=1e-12)
        omega = math.sqrt(omega0**2 - spring.gamma_n**2 / 4)
        assert spring.contact_time == pytest.approx(math.pi / omega, rel=1e-12)
        assert spring.kt == pytest.approx(2 / 7 * 1e5) and spring.gamma_t == pytest.approx(spring.gamma_n / 2)


@pytest.mark.parametrize("e", [0.7, 0.9])
def test_binary_collision_in_lammps_reproduces_e(tmp_path: Path, e: float) -> None:
    """Head-on collisions (onsets spread over a step) rebound with e to 1e-3, last t_c to 1%."""
    measured = binary_collision(tmp_path, 1e4, e, 0.5, 1 / 60)
    assert abs(measured.restitution - e) < 1e-3, measured
    assert measured.contact_time == pytest.approx(measured.expected_contact_time, rel=1e-2)
    # and a wrong damping would show: the check is not blind
    assert abs(binary_collision(tmp_path, 1e4, e - 0.05, 0.5, 1 / 60).restitution - e) > 0.03


def test_generated_input_has_time_step_below_tc_over_50_and_the_spring(tmp_path: Path) -> None:
    """in.shear's timestep < t_c/50 of the linear spring (t_c computed here independently)."""
    for kappa in (1e3, 1e4, 1e5, 1e7):
        dem_scene = dem_scene_from_dict(raw_scene(0.6, kappa))
        folder = tmp_path / f"k{kappa:g}"
        prepare(dem_scene, folder)
        shear = (folder / "in.shear").read_text()
        dt = float(re.search(r"^timestep\s+(\S+)", shear, re.M).group(1))
        omega0 = math.sqrt(kappa / (math.pi / 12.0))
        t_c = math.sqrt(math.pi**2 + math.log(0.7) ** 2) / omega0
        assert 0 < dt < t_c / 50
        pair = re.search(r"^pair_style\s+gran/hooke/history (.*)$", (folder / "in.prep").read_text(), re.M)
        kn, kt, gamma_n, gamma_t, mu, damp = (float(v) for v in pair.group(1).split())
        assert (kn, mu, damp) == (kappa, 0.5, 1.0)
        assert kt == pytest.approx(2 / 7 * kappa) and gamma_t == pytest.approx(gamma_n / 2)
        assert "fix             shear all deform 1 xy erate 1.0 remap v flip yes" in shear


@pytest.mark.parametrize(
    "change, message",
    [
        ({"dem": {"dt_fraction": 0.05}}, "dem.dt_fraction = 0.05"),
        ({"dem": {"particles": 5}}, "dem.particles = 5"),
        ({"dem": {"bogus": 1}}, "unknown key dem.bogus"),
        ({"dem": {"averaging_strain": -1.0}}, "dem.averaging_strain = -1.0"),
        ({"dem": {"block_strain": 1.0}}, "dem.block_strain = 1.0"),
        ({"dem": {"particles": 2.5}}, "dem.particles = 2.5 must be an integer"),
        ({"flow": {"phi": 0.7, "wall_velocity": 0.1, "gap": 0.01}}, "flow.phi = 0.7"),
        ({"flow": {"phi": 0.5, "wall_velocity": 0.0, "gap": 0.01}}, "kappa_star needs flow.wall_velocity"),
        ({"material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5}}, "material.kn"),
    ],
)
def test_bad_dem_scenes_are_rejected_naming_the_key(tmp_path: Path, change: dict, message: str) -> None:
    """Every bad value is a ValueError naming the key, before anything is written."""
    raw = raw_scene()
    for section, table in change.items():
        raw[section] = table if section != "dem" else {**raw["dem"], **table}
    with pytest.raises(ValueError, match=re.escape(message)):
        dem_scene = dem_scene_from_dict(raw)
        prepare(dem_scene, tmp_path / "point")
    assert not (tmp_path / "point" / "in.prep").exists()


def _scene_file(folder: Path, raw: dict) -> Path:
    """Write a raw scene as TOML."""
    lines = []
    for section, table in raw.items():
        lines += [f"[{section}]", *(f"{k} = {v!r}".replace("'", '"') for k, v in table.items()), ""]
    path = folder / "scene.toml"
    path.write_text("\n".join(lines))
    return path


def test_interrupted_point_resumes_to_the_same_samples(tmp_path: Path, project_root: Path) -> None:
    """SIGTERM (as Ctrl-C) after a segment keeps it; the rerun finishes, equal to an uninterrupted run."""
    raw = raw_scene(0.58, 1e4, averaging_strain=3.0)
    whole = run_point(dem_scene_from_dict(raw), tmp_path / "whole", progress=False)
    scene = _scene_file(tmp_path, raw)
    folder = tmp_path / "interrupted"
    command = [
        str(project_root / ".venv" / "bin" / "compliant-spheres"),
        "dem",
        str(scene),
        "--out",
        str(folder),
    ]
    child = subprocess.Popen([*command, "--no-progress"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        progress = folder / PROGRESS_FILE
        if progress.is_file() and len(json.loads(progress.read_text())["segment_seconds"]) >= 1:
            break
        time.sleep(0.01)
    child.send_signal(signal.SIGTERM)  # SIGINT may be ignored in a background job
    _, err = child.communicate(timeout=60)
    assert child.returncode == 130, err
    done = len(json.loads((folder / PROGRESS_FILE).read_text())["segment_seconds"])
    assert 1 <= done < describe(dem_scene_from_dict(raw))[2].segments, "interrupted too late to test resuming"
    assert not (folder / RESULTS_FILE).exists()
    resumed = subprocess.run([*command, "--no-progress"], capture_output=True, text=True, timeout=120)
    assert resumed.returncode == 0, resumed.stderr
    again = json.loads((folder / RESULTS_FILE).read_text())
    assert again["means"] == whole["means"]  # serial LAMMPS is deterministic; a segment reran whole
    np.testing.assert_array_equal(
        np.loadtxt(tmp_path / "whole" / "samples.csv", delimiter=",", skiprows=1),
        np.loadtxt(folder / "samples.csv", delimiter=",", skiprows=1),
    )
    with pytest.raises(ValueError, match="other settings"):
        run_point(dem_scene_from_dict(raw_scene(0.58, 1e4, averaging_strain=3.0, seed=99)), folder)
