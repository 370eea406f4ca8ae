"""What a silo is measured by, from its case: the fill before opening (base pressure against its
weight, the side walls' normal stress against the static bed's), the discharge rate W(t) through
the orifice, its steady window, and the particles' volume balance.

- W(t) = ρp Q(t)/Δz per unit thickness [kg/(m s)], Q the solver's own particle volume flux through
  the orifice's faces each step (run.py's function object), Δz the case's one-cell thickness.
- The steady window: the longest stretch of the run after opening over which W, averaged over
  STEADY_AVERAGE (one (D/g)^½), stays within ±`band` of its mean (Beverloo's W holds while the
  fill is high; the fill's height at the window's end is reported as what "high" is here).
- The balance: the fill's particle volume from the written fields (α in every cell above the floor)
  against its initial volume less ∫Q dt up to that time.
- Before opening: the fill's base pressure is the floor's normal stress, averaged over the floor,
  against the fill's buoyant weight per unit width, (ρp − ρf) g V_fill/width (frictionless walls:
  the floor carries it all). The normal stress is the solver's traction on the floor: p in the
  bottom row of cells (the particle pressure's flux has no gradient at a wall), less the particles'
  viscous normal stress there,
  ρp φ ν (2 ∂v/∂y − (2/3) ∇·u) (MODEL.md's ν = s/(ρp φ u') with no bulk viscosity, λ = 0, as
  twoPhaseEulerFoam applies it, −αρν dev(2D);
  ∂v/∂y = v/(Δ/2) to the floor, where v = 0): a fill at rest still creeps at ~1e-7 m/s as its
  contacts settle, and at the viscosity cap (nuMax 1e3 m²/s) that creep carries 5–15 % of a glass
  fill's weight (docs/hard-cases.md section 8).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ....openfoam.read import read_fields, time_folders
from ..static_bed import floor_viscous_normal_stress, fluid_density, integrate_down
from .case import SiloMesh, initial_alpha, silo_mesh
from .run import FLUX_OBJECT

if TYPE_CHECKING:
    from ...schema import Scene

BAND = 0.05  # the steady window's band: ±5 % of its mean W
STEADY_AVERAGE = 1.0  # the running average of W over this many (D/g)^½ (the flow's own time)


@dataclass(frozen=True)
class FillAtRest:
    """The fill on the closed orifice at fill_time."""

    weight: float  # Pa: its buoyant weight per unit width
    base_pressure: float  # Pa: the floor's mean normal stress (particle pressure and viscous part)
    base_range: tuple[float, float]  # Pa: its least and largest over the floor
    wall_y: np.ndarray  # m: heights of the wall cells
    wall_pressure: np.ndarray  # Pa: p in the cells beside the side walls (mean of both walls)
    static_pressure: np.ndarray  # Pa: the reference's static bed at those heights
    viscous_share: float = 0.0  # of the base pressure, what the viscous normal stress carries

    @property
    def base_ratio(self) -> float:
        """Base pressure over weight (1 for a fill that carries its weight)."""
        return self.base_pressure / self.weight


@dataclass(frozen=True)
class Discharge:
    """W(t) after opening and the fill's volume balance."""

    times: np.ndarray  # s since opening, every step
    rate: np.ndarray  # kg/(m s), W
    balance_times: np.ndarray  # s since opening, the written times
    fill_volumes: np.ndarray  # m², the fill's particle volume per unit depth at those times
    drained_volumes: np.ndarray  # m², ∫Q dt/Δz up to those times
    initial_volume: float  # m², at opening

    @property
    def balance_errors(self) -> np.ndarray:
        """(V_fill + ∫Q dt − V_0)/V_0 at each written time."""
        return (self.fill_volumes + self.drained_volumes - self.initial_volume) / self.initial_volume


@dataclass(frozen=True)
class SteadyWindow:
    """The steady stretch of W."""

    start: float  # s since opening
    end: float
    rate: float  # kg/(m s), mean W over it
    spread: float  # half its range over its mean (the ± of the band)
    fill_height_end: float  # m, the fill's mean height at the window's end


def fill_cells(mesh: SiloMesh) -> np.ndarray:
    """Which cells lie above the floor (the silo)."""
    return mesh.centres()[1] > 0.0


def buoyant_weight_density(scene: Scene) -> float:
    """(ρp − ρf) g [N/m³]."""
    return (scene.material.rho_p - fluid_density(scene)) * scene.flow.g


def fill_at_rest(case: Path, scene: Scene) -> FillAtRest:
    """The fill at fill_time (the written time closest to it)."""
    mesh = silo_mesh(scene)
    times = time_folders(case)
    if not times:
        raise ValueError(f"{case}: no time written after 0: run the case first")
    time = min(times, key=lambda t: abs(float(t) - scene.flow.fill_time))
    fields = read_fields(case, time)
    x, y = mesh.centres()
    silo = fill_cells(mesh)
    gamma = buoyant_weight_density(scene)
    bottom = silo & (y < mesh.cell)
    viscous = floor_viscous_stress(fields.alpha, fields.U, fields.nut, mesh, bottom, scene.material.rho_p)
    # the floor's traction as the solver has it: p at the wall is its cell's (the particle pressure's
    # flux has no gradient there), and the cell-centred creep of the wall cell, reconstructed from a
    # wall face without a pressure force, carries the bottom half cell's weight (its viscous estimate
    # is 0.94 of that weight at 5-20 cells; docs/hard-cases.md section 8). Adding the half cell's
    # hydrostatic weight as well counted it twice: 1.0165, 1.0082, 1.0041 at 5, 10, 20 cells.
    base = fields.p[bottom] - viscous
    weight = gamma * float(fields.alpha[silo].sum()) * mesh.cell**2 / mesh.width
    left, right = silo & (x < mesh.cell), silo & (x > mesh.width - mesh.cell)
    order = np.argsort(y[left])
    wall_y = y[left][order]
    wall_p = 0.5 * (fields.p[left][order] + fields.p[right][np.argsort(y[right])])
    _, static = integrate_down(scene, scene.flow.fill, np.clip(wall_y, 0.0, scene.flow.fill))
    return FillAtRest(
        weight,
        float(base.mean()),
        (float(base.min()), float(base.max())),
        wall_y,
        wall_p,
        static,
        float(-viscous.mean() / base.mean()),
    )


def floor_viscous_stress(
    alpha: np.ndarray, velocity: np.ndarray, nut: np.ndarray, mesh: SiloMesh, bottom: np.ndarray, rho_p: float
) -> np.ndarray:
    """ρp φ ν (2 ∂v/∂y − (2/3) ∇·u) at the floor below each bottom-row cell [Pa]: v = 0 on the floor,
    ∂u/∂x by central differences along the row (one-sided at its ends)."""
    x = mesh.centres()[0][bottom]
    order = np.argsort(x)
    u, v = velocity[0][bottom][order], velocity[1][bottom][order]
    dv_dy = v / (0.5 * mesh.cell)
    du_dx = np.gradient(u, x[order]) if u.size > 1 else np.zeros_like(u)
    stress = floor_viscous_normal_stress(rho_p, alpha[bottom][order], nut[bottom][order], dv_dy, du_dx)
    return stress[np.argsort(order)]


def orifice_flux(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, Q) of every step from the function object's files (a resumed run's later file wins)."""
    rows: dict[float, float] = {}
    folders = sorted((Path(case) / "postProcessing" / FLUX_OBJECT).glob("*"), key=lambda p: float(p.name))
    for folder in folders:
        data = np.loadtxt(folder / "surfaceFieldValue.dat", comments="#", ndmin=2)
        rows.update(zip(data[:, 0].tolist(), data[:, 1].tolist(), strict=True))
    if not rows:
        raise ValueError(
            f"{case}: no orifice flux written (postProcessing/{FLUX_OBJECT}): run the case first"
        )
    times = np.array(sorted(rows))
    return times, np.array([rows[t] for t in times])


def read_discharge(case: Path, scene: Scene) -> Discharge:
    """W(t) and the volume balance of a case, times counted from the opening."""
    mesh = silo_mesh(scene)
    t, q = orifice_flux(case)
    opening = scene.flow.fill_time
    depth = mesh.cell  # the case's thickness in z
    steps = np.diff(np.concatenate([[opening], t]))
    drained = np.cumsum(q * steps) / depth
    silo = fill_cells(mesh)
    balance_t, fill = [], []
    for time in time_folders(case):
        if float(time) < opening - 1e-12:
            continue
        balance_t.append(float(time) - opening)
        fill.append(float(read_fields(case, time).alpha[silo].sum()) * mesh.cell**2)
    balance_t_arr = np.array(balance_t)
    drained_at = np.interp(balance_t_arr + opening, t, drained, left=0.0)
    return Discharge(
        times=t - opening,
        rate=scene.material.rho_p * q / depth,
        balance_times=balance_t_arr,
        fill_volumes=np.array(fill),
        drained_volumes=drained_at,
        initial_volume=fill[0] if fill else float(initial_alpha(scene, mesh)[silo].sum()) * mesh.cell**2,
    )


def running_mean(times: np.ndarray, values: np.ndarray, width: float) -> np.ndarray:
    """The mean of values over the `width` before each time (trapezoids; shorter at the start)."""
    cumulative = np.concatenate([[0.0], np.cumsum(0.5 * (values[1:] + values[:-1]) * np.diff(times))])
    start = np.interp(times - width, times, cumulative, left=0.0)
    span = np.minimum(times - times[0], width)
    return np.where(span > 0, (cumulative - start) / np.where(span > 0, span, 1.0), values)


def steady_window(discharge: Discharge, scene: Scene, band: float = BAND) -> SteadyWindow | None:
    """The longest stretch where the running mean of W stays within ±band of its own mean (None: W
    never settles, e.g. a run too short)."""
    flow = scene.flow
    width = STEADY_AVERAGE * math.sqrt(flow.orifice / flow.g)
    t = discharge.times
    if t.size < 3 or t[-1] < 2 * width:
        return None
    grid = np.linspace(width, t[-1], 400)  # after one averaging width: the mean has filled
    w = np.interp(grid, t, running_mean(t, discharge.rate, width))
    best: tuple[int, int] | None = None
    for i in range(grid.size):
        low = high = w[i]
        j = i
        while j + 1 < grid.size:
            low, high = min(low, w[j + 1]), max(high, w[j + 1])
            if high - low > 2 * band * 0.5 * (high + low):
                break
            j += 1
        if j > i and (best is None or grid[j] - grid[i] > grid[best[1]] - grid[best[0]]):
            best = (i, j)
    if best is None:
        return None
    i, j = best
    mean = float(w[i : j + 1].mean())
    spread = float((w[i : j + 1].max() - w[i : j + 1].min()) / (2.0 * mean))  # ± about the mean
    volume_end = float(np.interp(grid[j], discharge.balance_times, discharge.fill_volumes))
    return SteadyWindow(float(grid[i]), float(grid[j]), mean, spread, fill_height(volume_end, scene))


def fill_height(volume: float, scene: Scene) -> float:
    """The fill's mean height [m] for a particle volume per unit depth [m²]: at its initial densest φ
    across the silo's width."""
    mesh = silo_mesh(scene)
    phi = float(initial_alpha(scene, mesh)[fill_cells(mesh)].max())
    return volume / (phi * mesh.width)
