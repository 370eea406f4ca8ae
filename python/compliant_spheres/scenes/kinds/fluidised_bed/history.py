"""What a fluidised-bed run did over time: bed expansion and pressure drop at every written time.

The bed is Debian's single uniform block (case.py), so the cells are rows of nx cells
stacked from the inlet (y = 0) up; row means are width averages. For each time:

- centroid: the particles' centre of mass height Σ α y V / Σ α V (0.25 m for the initial bed);
- surface: the top of the highest row whose width-averaged α reaches `threshold` (bed height);
- pressure drop: mean p of the bottom row minus mean p of the top row;

and the physics it is judged by: a fluidised bed's pressure drop carries the particles' weight,
Δp = ρp |g| Σ α V / A (A the inlet area), plus the gas column's own weight ρg |g| H, which is
~0.2 % of it here; the walls carry the rest.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from ....openfoam.read import NUMBER, read_internal_field
from .case import block_geometry


@dataclass(frozen=True)
class BedHistory:
    """The bed's state at each written time (arrays over times, SI units)."""

    times: np.ndarray
    centroid: np.ndarray  # m
    surface: np.ndarray  # m
    pressure_drop: np.ndarray  # Pa
    alpha_min: np.ndarray
    alpha_max: np.ndarray
    finite: np.ndarray  # bool: every cell's alpha, p and U.particles finite
    weight_per_area: float  # ρp |g| Σ α V / A at t = 0, Pa
    alpha_max_allowed: float  # the phase's alphaMax (phaseProperties)

    def rows(self) -> list[dict[str, float]]:
        """One dict per time (for CSV)."""
        return [
            {
                "time": float(t),
                "centroid": float(c),
                "surface": float(s),
                "pressure_drop": float(d),
                "pressure_drop_over_weight": float(d / self.weight_per_area),
                "alpha_min": float(lo),
                "alpha_max": float(hi),
                "finite": bool(f),
            }
            for t, c, s, d, lo, hi, f in zip(
                self.times,
                self.centroid,
                self.surface,
                self.pressure_drop,
                self.alpha_min,
                self.alpha_max,
                self.finite,
                strict=True,
            )
        ]


def written_times(case: Path) -> list[str]:
    """Every time folder of a case, 0 included, in time order."""
    names = [d.name for d in Path(case).iterdir() if d.is_dir() and NUMBER.match(d.name)]
    return sorted(names, key=float)


def _read(case: Path, time: str, name: str, count: int) -> np.ndarray:
    """A scalar field's cell values (a uniform field expanded)."""
    return read_internal_field(Path(case) / time / name, count)


def _particle_density(case: Path) -> float:
    """ρp of constant/thermophysicalProperties.particles (rhoConst)."""
    thermo = ParsedParameterFile(str(Path(case) / "constant" / "thermophysicalProperties.particles"))
    return float(thermo["mixture"]["equationOfState"]["rho"])


def _gravity(case: Path) -> float:
    """|g| of constant/g."""
    g = ParsedParameterFile(str(Path(case) / "constant" / "g"))["value"]
    return float(np.linalg.norm([float(v) for v in str(g).strip("()").split()]))


def _alpha_max(case: Path) -> float:
    """The particles' alphaMax in constant/phaseProperties (MULES keeps α in [0, alphaMax])."""
    phases = ParsedParameterFile(str(Path(case) / "constant" / "phaseProperties"))
    return float(phases["particles"].get("alphaMax", 1.0))


def bed_history(case: Path, threshold: float = 0.1) -> BedHistory:
    """Read every written time of a fluidised-bed case and reduce it to the bed's state."""
    case = Path(case)
    low, high, (nx, ny, nz) = block_geometry(case)
    count = nx * ny * nz
    heights = low[1] + (np.arange(ny) + 0.5) / ny * (high[1] - low[1])
    row_top = low[1] + (np.arange(ny) + 1.0) / ny * (high[1] - low[1])
    times = written_times(case)
    columns: dict[str, list] = {k: [] for k in ("centroid", "surface", "drop", "lo", "hi", "finite")}
    cell_volume = np.prod(high - low) / count
    area = (high[0] - low[0]) * (high[2] - low[2])
    weight = None
    rho_p, g = _particle_density(case), _gravity(case)
    for time in times:
        alpha = _read(case, time, "alpha.particles", count)
        rows = alpha.reshape(nz, ny, nx).mean(axis=(0, 2))
        if weight is None:
            weight = rho_p * g * alpha.sum() * cell_volume / area
        pressure = _read(case, time, "p", count)
        velocity = read_internal_field(case / time / "U.particles", count)
        finite = bool(
            np.all(np.isfinite(alpha)) and np.all(np.isfinite(pressure)) and np.all(np.isfinite(velocity))
        )
        rows_p = pressure.reshape(nz, ny, nx).mean(axis=(0, 2))
        columns["drop"].append(rows_p[0] - rows_p[-1])
        dense = np.nonzero(rows >= threshold)[0]
        columns["centroid"].append(float((rows * heights).sum() / rows.sum()))
        columns["surface"].append(float(row_top[dense[-1]]) if dense.size else 0.0)
        columns["lo"].append(float(alpha.min()))
        columns["hi"].append(float(alpha.max()))
        columns["finite"].append(finite)
    return BedHistory(
        times=np.array([float(t) for t in times]),
        centroid=np.array(columns["centroid"]),
        surface=np.array(columns["surface"]),
        pressure_drop=np.array(columns["drop"], dtype=float),
        alpha_min=np.array(columns["lo"]),
        alpha_max=np.array(columns["hi"]),
        finite=np.array(columns["finite"]),
        weight_per_area=float(weight),
        alpha_max_allowed=_alpha_max(case),
    )
