"""A set of DEM points: one homogeneous-shear scene per (κ*, φ), each in its own folder."""

from __future__ import annotations

import json
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..openfoam.folders import MARKER, claim, marked_as
from ..scenes.scene_file import toml_value
from .point import POINT_FILE, describe, read_results, run_point
from .scene import DemScene, dem_scene_from_dict

DEFAULT_PHIS: tuple[float, ...] = (0.50, 0.54, 0.56, 0.58, 0.60, 0.62)
DEFAULT_KAPPAS: tuple[float, ...] = (1e4, 1e5)
# σ = 1 mm glass-like beads sheared at u' = 10/s: any (σ, ρp, u') gives the same p*, s*, T*.
BASE_SCENE: dict[str, Any] = {
    "scene": {"kind": "homogeneousShear"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0},
    "flow": {"wall_velocity": 0.1, "gap": 0.01},
}


@dataclass(frozen=True)
class GridPoint:
    """One point of the set: where it lives and its scene."""

    name: str
    folder: Path
    scene: DemScene


# What a set's folder holds besides its points (write_comparison, dem_figures)
SET_OUTPUTS = ("comparison.csv", "comparison.md")
SET_FIGURES = ("fig*_dem.png", "figs5-7_*.png")


def claim_set_folder(out: Path) -> Path:
    """Make `out` the DEM set's folder: new, empty or marked as a DEM set (claim), or a set written
    before sets were marked (only point folders, comparison tables and DEM figures), marked now.
    Anything else is refused by name: nothing of the user's is overwritten."""
    out = Path(out)
    if out.is_dir() and marked_as(out) is None and any(out.iterdir()) and _only_set_outputs(out):
        (out / MARKER).write_text("dem set\n")
    return claim(out, "dem set", keep=True)


def _only_set_outputs(out: Path) -> bool:
    """Whether every entry of `out` is a DEM point's folder or one of the set's own outputs."""
    for entry in out.iterdir():
        if entry.is_dir() and not entry.is_symlink() and (entry / POINT_FILE).is_file():
            continue
        if entry.is_file() and (entry.name in SET_OUTPUTS or any(entry.match(g) for g in SET_FIGURES)):
            continue
        return False
    return True


def point_name(kappa: float, phi: float) -> str:
    """Folder name of a point, e.g. kappa1e+04_phi0.560."""
    return f"kappa{kappa:.0e}_phi{phi:.3f}"


def _to_toml(raw: dict[str, dict[str, Any]]) -> str:
    """TOML text of a two-level table of scalars."""
    lines = []
    for section, table in raw.items():
        lines += [f"[{section}]", *(f"{key} = {toml_value(value)}" for key, value in table.items()), ""]
    return "\n".join(lines)


def grid_points(
    out: Path,
    e: float,
    mu: float,
    kappas: Sequence[float],
    phis: Sequence[float],
    dem: dict[str, Any],
    base: Path | None = None,
) -> list[GridPoint]:
    """The scenes of the κ* × φ grid (from `base`'s material and flow if given), validated."""
    template = tomllib.loads(Path(base).read_text()) if base is not None else BASE_SCENE
    points = []
    for kappa in kappas:
        for phi in phis:
            name = point_name(kappa, phi)
            raw = {section: dict(table) for section, table in template.items() if section != "dem"}
            raw["scene"] = {**raw.get("scene", {}), "name": name}
            material = {k: v for k, v in raw.get("material", {}).items() if k not in ("kn", "youngs_modulus")}
            raw["material"] = {**material, "e": e, "mu": mu, "kappa_star": kappa}
            raw["flow"] = {**raw.get("flow", {}), "phi": phi}
            raw["dem"] = {**template.get("dem", {}), **dem}
            text = _to_toml(raw)
            points.append(GridPoint(name, Path(out) / name, dem_scene_from_dict(raw, name, text)))
    return points


def run_grid(
    points: Sequence[GridPoint], run: bool, rerun: bool, progress: bool
) -> list[tuple[GridPoint, dict]]:
    """Run (or resume) each point in turn, or only read the finished ones; (point, results) pairs."""
    finished = []
    for point in points:
        if run:
            results = run_point(point.scene, point.folder, rerun, progress)
        elif _same_point(point):
            results = read_results(point.folder)
        else:
            results = None
        if results is not None:
            finished.append((point, results))
    return finished


def _same_point(point: GridPoint) -> bool:
    """Whether the folder holds this very point (its point.json equals the scene's description)."""
    path = point.folder / POINT_FILE
    return path.is_file() and json.loads(path.read_text()) == describe(point.scene)[0]
