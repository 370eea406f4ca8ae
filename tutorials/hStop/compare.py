#!/usr/bin/env python3
"""tutorials/hStop: which layers stop and which flow, with conduction, against Pouliquen's glass beads.

    ../../.venv/bin/python compare.py run          # the CFD cases (resumable: finished ones are kept)
    ../../.venv/bin/python compare.py report --plot hStop.png

For each angle θ the 1-D chute with conduction (conduction_reference.py) gives h_stop(θ), the thinnest
layer with a steady flowing solution. The CFD (twoPhaseEulerFoam with compliantSpheres and the conduction
effect, scene.toml with θ, the depth and the mesh set per case) runs layers of 0.6, 2 and 4 h_stop:
- the layer below h_stop starts from the local model's steady flow and must come to rest; the local
  model (effects "all") runs beside it and keeps flowing (a local rheology has no h_stop);
- the layers above start from the 1-D solution with conduction and must stay on it.
The report prints each case's verdict (stopped: surface u below 1e-3 (g h)^½) and its depth-averaged
velocity against the 1-D solution's, and draws the flow rule ū/√(g h) against h/h_stop with Pouliquen's
law β h/h_stop (β = 0.136; Pouliquen 1999, Phys. Fluids 11, 542; Jop, Forterre & Pouliquen 2005) and
the 1-D local and conduction solutions. Pouliquen's h_stop(θ) = L (tanθ2 − tanθ)/(tanθ − tanθ1),
θ1 = 20.9°, θ2 = 32.76°, L = 1.65 d, is drawn against the 1-D reference's in a second panel.
"""

from __future__ import annotations

import argparse
import math
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.openfoam.read import read_fields, time_folders
from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.kinds.inclined_chute import conduction_reference as cr
from compliant_spheres.scenes.kinds.inclined_chute.reference import chute_profile

HERE = Path(__file__).resolve().parent
ANGLES = (24.0, 25.0, 27.0)  # degrees, between the model's stopping angle (22.6°) and θ2 − 2°
MULTIPLES = (0.6, 2.0, 4.0)  # depths in units of the 1-D reference's h_stop
CELLS_PER_SIGMA = 4
MIN_LAYER_CELLS = 8  # a layer thinner than 2 σ gets finer cells (the base's boundary layer is ~ σ)
STOP_TIME = 0.4  # s, the run of a layer below h_stop (0.2 s for the others)
AIR_SIGMA = 2.0  # air above the layer, in σ
STOPPED = 1e-3  # a layer whose largest u is below this × (g h)^½ has stopped
THETA1, THETA2, LENGTH, BETA = 20.9, 32.76, 1.65, 0.136  # Pouliquen's glass beads (degrees, d, –)


@dataclass(frozen=True)
class Case:
    """One CFD case: its angle, depth (m), effects and folder."""

    theta: float
    depth: float
    effects: str
    h_stop: float

    @property
    def name(self) -> str:
        """The case folder's name."""
        local = "-local" if "conduction" not in self.effects else ""
        return f"theta{self.theta:g}-h{self.depth / self.sigma:.3g}sigma{local}"

    @property
    def sigma(self) -> float:
        """The grains' diameter (the template's)."""
        return template()["material"]["sigma"]


def template() -> dict:
    """scene.toml as a table."""
    return tomllib.loads((HERE / "scene.toml").read_text())


def reference_model():
    """The template's compliantSpheres reference (its material and effects)."""
    return scene_from_dict(template()).reference()


def h_stops() -> dict[float, float]:
    """h_stop(θ) (m) of the 1-D chute with conduction for every angle."""
    model = reference_model()
    return {
        theta: cr.h_stop(model, math.radians(theta), samples=9, max_depth=30.0, rounds=3) for theta in ANGLES
    }


def cases(stops: dict[float, float]) -> list[Case]:
    """Every case: the multiples of h_stop with conduction, and the local model below h_stop."""
    chosen = []
    for theta, stop in stops.items():
        for multiple in MULTIPLES:
            chosen.append(Case(theta, multiple * stop, "all+conduction", stop))
            if multiple < 1.0:
                chosen.append(Case(theta, multiple * stop, "all", stop))
    return chosen


def scene_of(case: Case):
    """The template with the case's θ, depth, height, mesh and effects."""
    raw = template()
    sigma = raw["material"]["sigma"]
    height = case.depth + AIR_SIGMA * sigma
    raw["scene"]["name"] = case.name
    raw["model"]["effects"] = case.effects
    raw["flow"].update(theta=case.theta, depth=case.depth, height=height)
    # at least CELLS_PER_SIGMA per σ and MIN_LAYER_CELLS across the layer, the step shrunk with the cell
    per_sigma = max(CELLS_PER_SIGMA, MIN_LAYER_CELLS * sigma / case.depth)
    raw["mesh"]["cells_across"] = round(per_sigma * height / sigma)
    raw["numerics"]["delta_t"] /= math.ceil(per_sigma / CELLS_PER_SIGMA)  # whole steps per written time
    if "conduction" not in case.effects:  # the local model is on its steady flow from the start
        raw["numerics"].update(end_time=0.05, write_interval=0.025)
    elif case.depth < case.h_stop:  # a layer that must stop: from the local flow, given time to
        raw["numerics"].update(end_time=STOP_TIME, write_interval=STOP_TIME / 4)
    return scene_from_dict(raw)


def finished(folder: Path, scene) -> bool:
    """Whether the case reached its end time."""
    times = time_folders(folder) if folder.is_dir() else []
    return bool(times) and abs(float(times[-1]) - scene.numerics.end_time) < 1e-9


def run(stops: dict[float, float]) -> None:
    """Run every case not finished yet under cases/."""
    for case in tqdm(cases(stops), desc="hStop cases", unit="case"):
        scene, folder = scene_of(case), HERE / "cases" / case.name
        if not finished(folder, scene):
            run_scene(scene, folder, overwrite=folder.exists())


def measured(case: Case) -> tuple[bool, float]:
    """(stopped, depth-averaged u of the layer's cells) of a finished case under cases/."""
    return measured_in(HERE / "cases" / case.name, case)


def measured_in(folder: Path, case: Case) -> tuple[bool, float]:
    """(stopped, depth-averaged u of the layer's cells) of the case run in folder."""
    scene = scene_of(case)
    fields = read_fields(folder)
    layer = fields.alpha > 0.1
    u = fields.U[0][layer]
    stopped = float(np.max(np.abs(u))) < STOPPED * math.sqrt(scene.flow.g * case.depth)
    return stopped, float(np.mean(u))


def one_d(case: Case) -> float:
    """ū of the 1-D solution of the case's effects (0 below h_stop with conduction)."""
    model = reference_model()
    theta = math.radians(case.theta)
    if "conduction" not in case.effects:
        return cr.depth_averaged_velocity(chute_profile(model, theta, case.depth))
    if case.depth < case.h_stop:
        return 0.0
    return cr.depth_averaged_velocity(cr.conduction_chute_profile(model, theta, case.depth))


def report(stops: dict[float, float], plot_path: Path | None) -> int:
    """Print the verdicts and velocities; draw the flow rule; exit 1 if a verdict is wrong."""
    g, sigma = 9.81, template()["material"]["sigma"]
    rows, wrong = [], 0
    print("| θ (°) | h/σ | h/h_stop | effects | CFD | ū CFD (m/s) | ū 1-D (m/s) | Fr CFD | Pouliquen Fr |")
    print("|---|---|---|---|---|---|---|---|---|")
    for case in cases(stops):
        stopped, u_cfd = measured(case)
        u_ref = one_d(case)
        expected_stop = "conduction" in case.effects and case.depth < case.h_stop
        wrong += stopped != expected_stop
        froude = u_cfd / math.sqrt(g * case.depth)
        pouliquen = BETA * case.depth / (pouliquen_h_stop(case.theta) * sigma)
        rows.append((case, stopped, froude, u_ref / math.sqrt(g * case.depth)))
        verdict = "stops" if stopped else "flows"
        cells = [
            f"{case.theta:g}",
            f"{case.depth / sigma:.3g}",
            f"{case.depth / case.h_stop:.2g}",
            case.effects,
        ]
        cells += [verdict, f"{u_cfd:.4g}", f"{u_ref:.4g}", f"{froude:.3g}", f"{pouliquen:.3g}"]
        print("| " + " | ".join(cells) + " |")
    found = ", ".join(f"{t:g}°: {h / sigma:.3g} σ" for t, h in stops.items())
    print(f"\nh_stop of the 1-D chute with conduction: {found}")
    print(f"Pouliquen's fit: {', '.join(f'{t:g}°: {pouliquen_h_stop(t):.3g} d' for t in stops)}")
    if plot_path is not None:
        draw(rows, stops, plot_path)
    print("every verdict as expected" if not wrong else f"{wrong} verdict(s) not as expected")
    return 1 if wrong else 0


def pouliquen_h_stop(theta: float) -> float:
    """Pouliquen's h_stop(θ)/d for glass beads (θ in degrees)."""
    tan = math.tan(math.radians(theta))
    t1, t2 = math.tan(math.radians(THETA1)), math.tan(math.radians(THETA2))
    return LENGTH * (t2 - tan) / (tan - t1)


def draw(rows: list, stops: dict[float, float], path: Path) -> None:
    """The flow rule (CFD points, 1-D lines, Pouliquen's law) and h_stop(θ)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sigma = template()["material"]["sigma"]
    model = reference_model()
    figure, (rule, stop) = plt.subplots(1, 2, figsize=(11, 4.4))
    x = np.linspace(0.0, 4.5, 50)
    rule.plot(x, BETA * x, "k-", lw=1.2, label="Pouliquen: Fr = 0.136 h/h_stop (his h_stop)")
    for k, theta in enumerate(stops):
        depths = np.array([1.2, 1.5, 2.0, 3.0, 4.0]) * stops[theta]
        conduct = [
            cr.froude_number(cr.conduction_chute_profile(model, math.radians(theta), h)) for h in depths
        ]
        local = [cr.froude_number(chute_profile(model, math.radians(theta), h)) for h in depths]
        scale = pouliquen_h_stop(theta) * sigma
        rule.plot(depths / scale, conduct, "-", color=f"C{k}", lw=1, label=f"1-D, conduction, {theta:g}°")
        rule.plot(depths / scale, local, ":", color=f"C{k}", lw=1, label=f"1-D, local, {theta:g}°")
        for case, stopped, froude, _ in rows:
            if case.theta != theta:
                continue
            marker = "x" if stopped else ("s" if "conduction" not in case.effects else "o")
            rule.plot(case.depth / scale, froude, marker, color=f"C{k}", mfc="none", ms=7)
    rule.plot([], [], "ko", mfc="none", label="CFD, conduction (x: stopped)")
    rule.plot([], [], "ks", mfc="none", label="CFD, local model")
    rule.set(xlabel="h / h_stop(θ) (Pouliquen's h_stop)", ylabel="ū / (g h)^½", ylim=(-0.05, None))
    rule.legend(fontsize=6.5)
    rule.grid(alpha=0.3)
    thetas = np.linspace(21.5, 30.5, 60)
    stop.plot(thetas, [pouliquen_h_stop(t) for t in thetas], "k-", label="Pouliquen's fit (glass beads)")
    stop.plot(list(stops), [h / sigma for h in stops.values()], "o-", color="C3", label="1-D with conduction")
    stop.set(xlabel="θ (°)", ylabel="h_stop / d", yscale="log")
    stop.legend(fontsize=8)
    stop.grid(alpha=0.3, which="both")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    print(f"wrote {path}")


def main() -> int:
    """The command line."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("run", help="run the CFD cases (resumable)")
    shown = commands.add_parser("report", help="verdicts, velocities and the plot")
    shown.add_argument("--plot", type=Path, help="write the figure here")
    args = parser.parse_args()
    stops = h_stops()
    if args.command == "run":
        run(stops)
        return 0
    return report(stops, args.plot)


if __name__ == "__main__":
    sys.exit(main())
