"""DEM points against the reference model: ratios model/DEM, costs, and Figs 5–7 with the points.

The model is the full one (all effects, MODEL.md) in dimensionless form at each point's κ*,
e and μ (model.dimensionless_model), the quantity of the curves of Figs 5–7.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..model import dimensionless_model
from ..table import format_value, write_table_atomically

COMPARED: tuple[str, ...] = ("p_star", "s_star", "ratio", "T_star")
COLUMNS: tuple[str, ...] = (
    "kappa_star",
    "phi",
    "regime",
    *(f"{q}_{part}" for q in COMPARED for part in ("dem", "dem_error", "model", "model_over_dem")),
    "coordination_dem",
    "coordination_dem_error",
    "max_overlap",
    "dem_wall_s",
    "dem_steps",
    "model_us_per_state",
)


def model_values(results: dict) -> dict[str, float | str]:
    """p*, s*, s/p, T* and the regime of the full model at a DEM point's (κ*, e, μ, φ)."""
    model = dimensionless_model(results["kappa_star"], results["e"], results["mu"])
    out = model.evaluate(np.array([results["phi"]]), 1.0)
    return {
        "p_star": float(out.p_star[0]),
        "s_star": float(out.s_star[0]),
        "ratio": float(out.ratio[0]),
        "T_star": float(out.T_star[0]),
        "regime": str(out.regime[0]),
    }


def model_microseconds(
    kappa_star: float, e: float, mu: float, states: int = 100_000, repeats: int = 3
) -> float:
    """Wall time per state of the reference (vectorised over `states` φ in 0.50..0.62), best of repeats."""
    model = dimensionless_model(kappa_star, e, mu)
    phi = np.linspace(0.50, 0.62, states)
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        model.evaluate(phi, 1.0)
        best = min(best, time.perf_counter() - start)
    return best / states * 1e6


def comparison_rows(finished: Sequence[dict]) -> list[dict[str, str]]:
    """One row per DEM point: DEM ± error, model, model/DEM, costs."""
    timing: dict[tuple, float] = {}
    rows = []
    for results in sorted(finished, key=lambda r: (r["kappa_star"], r["phi"])):
        key = (results["kappa_star"], results["e"], results["mu"])
        if key not in timing:
            timing[key] = model_microseconds(*key)
        model = model_values(results)
        row = {"kappa_star": results["kappa_star"], "phi": results["phi"], "regime": model["regime"]}
        for quantity in COMPARED:
            dem = results["means"][quantity]
            row[f"{quantity}_dem"] = dem["value"]
            row[f"{quantity}_dem_error"] = dem["error"]
            row[f"{quantity}_model"] = model[quantity]
            row[f"{quantity}_model_over_dem"] = model[quantity] / dem["value"]
        row["coordination_dem"] = results["means"]["coordination"]["value"]
        row["coordination_dem_error"] = results["means"]["coordination"]["error"]
        row["max_overlap"] = results["max_overlap"]
        row["dem_wall_s"] = results["wall_seconds"]
        row["dem_steps"] = results["steps"]
        row["model_us_per_state"] = timing[key]
        rows.append({name: format_value(value) for name, value in row.items()})
    return rows


def _pm(row: dict[str, str], quantity: str) -> str:
    """'value ± error' of a DEM quantity (4 and 2 significant figures)."""
    return f"{float(row[quantity + '_dem']):.4g} ± {float(row[quantity + '_dem_error']):.2g}"


def markdown_table(rows: Sequence[dict[str, str]]) -> str:
    """The table of docs/dem.md: DEM values, model/DEM ratios, costs."""
    lines = [
        "| κ* | φ | regime | p* DEM | s* DEM | s/p DEM | T* DEM | Z | model/DEM p* | s* | s/p | T* "
        "| DEM wall (s) | model (µs/state) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        ratios = " | ".join(f"{float(row[q + '_model_over_dem']):.3f}" for q in COMPARED)
        lines.append(
            f"| {float(row['kappa_star']):.0e} | {float(row['phi']):.2f} | {row['regime']} | "
            f"{_pm(row, 'p_star')} | {_pm(row, 's_star')} | {_pm(row, 'ratio')} | {_pm(row, 'T_star')} | "
            f"{float(row['coordination_dem']):.2f} | {ratios} | {float(row['dem_wall_s']):.0f} | "
            f"{float(row['model_us_per_state']):.2f} |"
        )
    return "\n".join(lines) + "\n"


def write_comparison(rows: Sequence[dict[str, str]], out: Path) -> tuple[Path, Path]:
    """comparison.csv and comparison.md in out."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    csv = out / "comparison.csv"
    write_table_atomically(csv, COLUMNS, rows)
    markdown = out / "comparison.md"
    markdown.write_text(markdown_table(rows))
    return csv, markdown
