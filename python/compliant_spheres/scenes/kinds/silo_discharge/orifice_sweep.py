"""A sweep of a silo over the orifice's width D: its scenes, its table, Beverloo's fit and its
log–log plot (laws.py). The runs go through harness/sweep.py (resumable, concurrent);
commands/silo_sweep.py puts the two together.

Every point keeps the base scene's cell size, silo width, fill height, collector depth (at least
2 D), material, model and numerics: only D (a whole number of cells) changes, so that W(D) is
measured on one mesh spacing at one fill, as Beverloo's law is stated (W independent of the fill's
height and of the silo's width once these are large).

With `similar` (silo-sweep --similar) every point is instead the base silo scaled with D: the same
cells across the orifice, silo width, fill height and collector depth in D, the time step in
proportion to D (so the same elastic crossings of a cell per step), and the discharge's duration
in (D/g)^½. Every point then resolves its orifice and its contact network alike (W depends on both:
docs/validation.md "The silo"), and costs about the same. The scaled step must divide the fill's
time on the closed orifice and the write interval (the scene's own check says so otherwise).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .check import SiloCheck
from .laws import PUBLISHED, BeverlooFit, bulk_fraction, fit_beverloo

if TYPE_CHECKING:
    from ...schema import Scene

DEFAULT_ORIFICES_IN_GRAINS: tuple[float, ...] = (6.0, 10.0, 14.0, 20.0, 28.0, 40.0)


def orifice_scene(base: Scene, orifice: float) -> Scene:
    """The base scene with an orifice of `orifice` m, rounded to whole cells of the base's size."""
    if not (orifice > 0 and math.isfinite(orifice)):
        raise ValueError(f"--width = {orifice!r} is out of range; admissible: finite numbers > 0")
    flow = base.flow
    cell = flow.orifice / base.mesh.cells_across
    cells = max(2, round(orifice / cell))
    width = cells * cell
    if not width < flow.silo_width - 2 * cell:
        raise ValueError(
            f"--width = {orifice!r} is out of range for the base silo, {flow.silo_width!r} m wide; "
            f"admissible: < {flow.silo_width - 2 * cell!r} m"
        )
    return replace(
        base,
        name=f"D{width * 1e3:.4g}mm",
        flow=replace(
            flow,
            orifice=width,
            width=flow.silo_width,
            fill_height=flow.fill,
            collector_depth=max(flow.collector, 2.0 * width),
        ),
        mesh=replace(base.mesh, cells_across=cells),
    )


def similar_scene(base: Scene, orifice: float) -> Scene:
    """The base silo scaled to an orifice of `orifice` m: its cells across D, silo width, fill height
    and collector depth in D, its time step in proportion to D, and its discharge's duration in
    (D/g)^½, rounded up to whole write intervals (the fill's time on the closed orifice is kept)."""
    if not (orifice > 0 and math.isfinite(orifice)):
        raise ValueError(f"--width = {orifice!r} is out of range; admissible: finite numbers > 0")
    flow, numerics = base.flow, base.numerics
    scale = orifice / flow.orifice
    interval = numerics.write_interval or numerics.end_time - flow.fill_time
    writes = math.ceil((numerics.end_time - flow.fill_time) * math.sqrt(scale) / interval - 1e-9)
    return replace(
        base,
        name=f"D{orifice * 1e3:.4g}mm",
        flow=replace(
            flow,
            orifice=orifice,
            width=flow.silo_width * scale,
            fill_height=flow.fill * scale,
            collector_depth=flow.collector * scale,
        ),
        numerics=replace(
            numerics,
            delta_t=float(f"{numerics.delta_t * scale:.12g}"),
            end_time=round(flow.fill_time + writes * interval, 12),
        ),
    )


def orifice_scenes(
    base: Scene, orifices: Sequence[float], name: Callable[[Scene], str], similar: bool = False
) -> list[Scene]:
    """One scene per orifice width (the base's cells, or with `similar` the base scaled with D),
    named by `name` (the sweep's label-and-hash folder names)."""
    scenes = [similar_scene(base, d) if similar else orifice_scene(base, d) for d in orifices]
    return [replace(scene, name=name(scene)) for scene in scenes]


def outcome_row(check: SiloCheck, seconds: float) -> dict:
    """One point of the table."""
    scene, window = check.scene, check.window
    return {
        "name": scene.name,
        "D_m": scene.flow.orifice,
        "D_over_sigma": scene.flow.orifice / scene.material.sigma,
        "W_kg_per_m_s": window.rate if window is not None else None,
        "window_start_s": window.start if window is not None else None,
        "window_end_s": window.end if window is not None else None,
        "fill_height_at_end_over_D": window.fill_height_end / scene.flow.orifice
        if window is not None
        else None,
        "base_over_weight": check.fill.base_ratio,
        "balance_error": check.balance_error,
        "passed": check.passed,
        "seconds": seconds,
    }


def fits(rows: Sequence[dict], base: Scene) -> dict[str, BeverlooFit]:
    """Beverloo fitted to the points with a steady W: the exponent free, and held at 3/2."""
    steady = [row for row in rows if row["W_kg_per_m_s"] is not None]
    d = np.array([row["D_m"] for row in steady])
    w = np.array([row["W_kg_per_m_s"] for row in steady])
    rho_b = bulk_fraction(base) * base.material.rho_p
    out: dict[str, BeverlooFit] = {}
    for label, exponent in (("free exponent", None), ("exponent 3/2", 1.5)):
        try:
            out[label] = fit_beverloo(d, w, base.material.sigma, rho_b, base.flow.g, exponent)
        except ValueError:
            continue
    return out


def write_table(rows: Sequence[dict], path: Path) -> Path:
    """All points in one CSV."""
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return path


def plot_sweep(rows: Sequence[dict], fitted: dict[str, BeverlooFit], base: Scene, path: Path) -> Path:
    """W against D − kσ (k of the free fit), log–log, with the fits and the published 2-D laws."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sigma, g = base.material.sigma, base.flow.g
    rho_b = bulk_fraction(base) * base.material.rho_p
    k = fitted["free exponent"].k if "free exponent" in fitted else 0.0
    steady = [row for row in rows if row["W_kg_per_m_s"] is not None]
    d = np.array([row["D_m"] for row in steady])
    w = np.array([row["W_kg_per_m_s"] for row in steady])
    figure, axis = plt.subplots(figsize=(6.4, 4.8))
    fine = np.geomspace(max(d.min() - k * sigma, sigma) / 1.3, (d.max() - k * sigma) * 1.3, 100)
    for label, row in PUBLISHED.items():
        opening = fine + k * sigma - row.k * sigma
        axis.plot(
            fine, row.C * rho_b * math.sqrt(g) * np.clip(opening, 0, None) ** row.exponent, lw=1, label=label
        )
    for (label, fit), style in zip(fitted.items(), ("k-", "k--"), strict=False):
        opening = fine + k * sigma - fit.k * sigma
        model = fit.C * rho_b * math.sqrt(g) * np.clip(opening, 0, None) ** fit.exponent
        axis.plot(
            fine,
            model,
            style,
            lw=1.5,
            label=f"fit, {label}: C {fit.C:.3g}, k {fit.k:.3g}, n {fit.exponent:.3g}",
        )
    axis.plot(d - k * sigma, w, "o", color="tab:red", ms=7, label="twoPhaseEulerFoam")
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.set_xlabel(r"$D - k\sigma$ [m]" + f" (k = {k:.3g})")
    axis.set_ylabel("W [kg/(m s)]")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(fontsize=7, loc="upper left")
    axis.set_title(f"{base.name}: silo discharge against Beverloo's 2-D law", fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return Path(path)


def write_report(rows: Sequence[dict], fitted: dict[str, BeverlooFit], path: Path, figure: Path) -> Path:
    """A markdown table of the points, the fits against the published constants, the figure."""
    lines = [
        "# Silo discharge: W against the orifice's width",
        "",
        "| D/σ | W (kg/(m s)) | steady window (s) | fill at its end (D) | base/weight | balance | check | "
        "wall time (s) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        steady = row["W_kg_per_m_s"] is not None
        lines.append(
            f"| {row['D_over_sigma']:.3g} | {row['W_kg_per_m_s']:.4g} | "
            f"{row['window_start_s']:.3f}–{row['window_end_s']:.3f} | "
            f"{row['fill_height_at_end_over_D']:.2f} | "
            if steady
            else f"| {row['D_over_sigma']:.3g} | none | – | – | "
        )
        lines[-1] += (
            f"{row['base_over_weight']:.4f} | {row['balance_error']:.1e} | "
            f"{'pass' if row['passed'] else 'FAIL'} | {row['seconds']:.0f} |"
        )
    lines += ["", "| Beverloo 2-D | C | k | exponent | largest residual |", "|---|---|---|---|---|"]
    for label, fit in fitted.items():
        lines.append(
            f"| this sweep, {label} | {fit.C:.3g} | {fit.k:.3g} | {fit.exponent:.3g} | {fit.residual:.1%} |"
        )
    for label, row in PUBLISHED.items():
        lines.append(f"| {label} ({row.source}) | {row.C:g} | {row.k:g} | {row.exponent:g} | |")
    lines += ["", f"![{figure.stem}]({figure.name})", ""]
    Path(path).write_text("\n".join(lines))
    return Path(path)
