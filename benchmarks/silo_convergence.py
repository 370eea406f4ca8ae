#!/usr/bin/env python3
"""The silo's discharge rate W against its mesh, time step and stiffness, with the cost (issue 32).

The tutorial's silo (tutorials/siloDischarge/scene.toml: 120 × 120 mm of 1 mm glass beads, a 20 mm
slot, the planner's effects and stiffness) with one setting changed per row:
`[mesh] cells_across` (cells across the orifice), `[numerics] delta_t`, and `[material]
youngs_modulus` with the planner's stiffness off (glass's own E); `--effects` sets [model] effects
(the tutorial's plan runs all five and conduction; `--effects all` the five local ones, a row named
compliantSpheres, against compliantSpheres+conduction); and optionally the μ(I) twin on the
same contact network (`--rheology muI`: μs 0.32, Δμ 0.28, I0 0.4, E = 25 MPa, as docs/validation.md
"The silo"). Each run goes on to --end-time after the opening, so that W has time to settle while the
fill is still high.

Per row: the floor's load before opening against the fill's weight, W's steady window (the kind's
check), the late W (the mean of W over the last --late seconds of the run, what W settles to when
the steady window is too short for the check; read it with the fill's height at the run's end, in
D), Beverloo's C = W/(ρb √g D^1.5) of both, and the solver's CPU.

    nice -n 5 .venv/bin/python benchmarks/silo_convergence.py [--cells 5,10,15,20] [--delta-t 1e-4]
        [--youngs-modulus plan] [--rheology compliantSpheres] [--effects all+conduction]
        [--end-time 0.52] [--out DIR]

Every combination of the lists runs; the tables keep the rows of earlier invocations (by case
folder), so rows with another --end-time or rheology join them. Resumable like
benchmarks/rheology_side_by_side.py (its run_or_reuse): a case that ran to its end is reused, one
stopped midway is resumed, a case whose scene.toml is another scene's is an error. Writes
silo_convergence.csv, a markdown table and silo_convergence.png (W(t) per row) under --out.
"""

from __future__ import annotations

import argparse
import csv
import itertools
import math
import sys
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, str(Path(__file__).resolve().parent))
from rheology_side_by_side import parse_row, read_toml, run_cost, run_or_reuse, write_csv

from compliant_spheres.commands.arguments import floats
from compliant_spheres.model import Effects
from compliant_spheres.scenes import Scene, load_scene, scene_from_dict
from compliant_spheres.scenes.kinds.silo_discharge.laws import beverloo_coefficient
from compliant_spheres.scenes.kinds.silo_discharge.measure import (
    Discharge,
    fill_height,
    read_discharge,
    running_mean,
)
from compliant_spheres.scenes.scene_file import CASE_SCENE

ROOT = Path(__file__).resolve().parent.parent
TUTORIAL = ROOT / "tutorials/siloDischarge/scene.toml"
MU_I = {"effects": "all", "rheology": "muI"}  # the twin's defaults: μs 0.32, Δμ 0.28, I0 0.4
MU_I_MODULUS = 2.5e7  # Pa: docs/validation.md "The silo"'s μ(I) rows


def positive_list(text: str, option: str) -> list[float]:
    """A comma-separated list of numbers > 0, or a ValueError naming the option."""
    try:
        values = floats(text)
    except ValueError:
        values = []
    if not values or not all(value > 0.0 and math.isfinite(value) for value in values):
        raise ValueError(f"{option} {text!r} is out of range; admissible: comma-separated numbers > 0")
    return values


def row_scene(
    raw: dict, cells: int, delta_t: float, modulus: str, rheology: str, end_time: float, effects: str | None
) -> Scene:
    """The tutorial's scene with one row's settings (effects: compliantSpheres's, None: the scene's)."""
    table = {section: dict(values) for section, values in raw.items()}
    if effects is not None:
        table["model"] = {**table["model"], "effects": effects}
    table["mesh"]["cells_across"] = cells
    table["numerics"]["delta_t"] = delta_t
    table["numerics"]["end_time"] = end_time
    if rheology == "muI":
        table["model"] = dict(MU_I)
        table["material"]["youngs_modulus"] = MU_I_MODULUS if modulus == "plan" else float(modulus)
        table.pop("plan", None)
    elif modulus != "plan":
        table["model"] = {key: value for key, value in table["model"].items() if key != "stiffness"}
        table["material"]["youngs_modulus"] = float(modulus)
    return scene_from_dict(table)


def row_rheology(scene: Scene) -> str:
    """The table's name of a row's model: the rheology, and +conduction when T is transported."""
    conduction = Effects.parse(scene.model.effects).conduction
    return scene.model.rheology + ("+conduction" if conduction else "")


def row_label(cells: int, delta_t: float, modulus: str, scene: Scene) -> str:
    """The row's case folder under --out."""
    return f"{row_rheology(scene).replace('+', '_')}_{cells}cells_dt{delta_t:g}_E{modulus}"


def late_rate(discharge: Discharge, late: float) -> float:
    """The mean of W over the last `late` seconds of the run [kg/(m s)]."""
    window = discharge.times >= discharge.times[-1] - late
    return float(discharge.rate[window].mean())


def measure(scene: Scene, case: Path, late: float) -> tuple[dict[str, Any], Discharge | None]:
    """One row: run or reuse the case, then its figures and cost."""
    report, note = run_or_reuse(scene, case, case.name)
    row: dict[str, Any] = {
        "case": case.name,
        "cells_across": scene.mesh.cells_across,
        "delta_t": scene.numerics.delta_t,
        "rheology": row_rheology(scene),
    }
    if report is None:
        return {**row, **run_cost(case, note)}, None
    discharge = read_discharge(case, scene)
    window = report.window
    late_w = late_rate(discharge, late)
    row |= {
        "youngs_modulus": report.scene.material.youngs_modulus,
        "floor_over_weight": report.fill.base_ratio,
        "steady_w": window.rate if window else math.nan,
        "steady_window": f"{window.start:.3f}-{window.end:.3f}" if window else "none",
        "steady_c": beverloo_coefficient(window.rate, scene) if window else math.nan,
        "late_w": late_w,
        "late_c": beverloo_coefficient(late_w, scene),
        "fill_height_end_D": fill_height(discharge.fill_volumes[-1], scene) / scene.flow.orifice,
        "check": "passed" if report.passed else "failed",
    }
    return {**row, **run_cost(case, note)}, discharge


def markdown(rows: list[dict]) -> str:
    """The table of docs/validation.md's silo convergence."""
    head = (
        "| rheology | cells across D | Δt (s) | E (Pa) | floor load / weight | steady W (window, s) | C | "
        "late W (fill at the end, D) | late C | CPU (s) |\n|---|---|---|---|---|---|---|---|---|---|\n"
    )
    lines = [
        "| "
        + " | ".join(
            [
                r["rheology"],
                str(r["cells_across"]),
                f"{r['delta_t']:g}",
                f"{r.get('youngs_modulus', math.nan):.3g}",
                f"{r.get('floor_over_weight', math.nan):.4f}",
                f"{r.get('steady_w', math.nan):.1f} ({r.get('steady_window', '–')})",
                f"{r.get('steady_c', math.nan):.2f}",
                f"{r.get('late_w', math.nan):.1f} ({r.get('fill_height_end_D', math.nan):.1f})",
                f"{r.get('late_c', math.nan):.2f}",
                f"{r['cpu_s']:.0f}",
            ]
        )
        + " |"
        for r in rows
    ]
    return head + "\n".join(lines) + "\n"


LINE_STYLES = {"compliantSpheres": "-", "compliantSpheres+conduction": "--", "muI": ":"}


def plot(rows: list[dict], discharges: list[Discharge | None], scenes: list[Scene], path: Path) -> None:
    """W(t), its running mean over (D/g)^½, one line per row: the style the model's, the colour the
    mesh and step's."""
    fig, ax = plt.subplots(figsize=(9.0, 5.2))
    settings = sorted({(row["cells_across"], -row["delta_t"]) for row in rows})
    colours = {key: plt.cm.tab10(i % 10) for i, key in enumerate(settings)}
    for row, discharge, scene in zip(rows, discharges, scenes, strict=True):
        if discharge is None:
            continue
        width = math.sqrt(scene.flow.orifice / scene.flow.g)
        label = (
            f"{row['rheology']}, {row['cells_across']} cells, Δt {row['delta_t']:g} s, "
            f"E {row['youngs_modulus']:.2g} Pa"
        )
        ax.plot(
            discharge.times,
            running_mean(discharge.times, discharge.rate, width),
            LINE_STYLES.get(row["rheology"], "-."),
            color=colours[(row["cells_across"], -row["delta_t"])],
            label=label,
        )
    ax.set_xlabel("time since opening (s)")
    ax.set_ylabel("W (kg/(m s)), running mean over (D/g)^½")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    """Run (or reuse) every row and write the tables and the figure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", default="5,10", help="cells across the orifice, comma-separated")
    parser.add_argument("--delta-t", default="1e-4", help="time steps (s), comma-separated")
    parser.add_argument(
        "--youngs-modulus", default="plan", help="'plan' (the planner's), or moduli (Pa), comma-separated"
    )
    parser.add_argument("--rheology", default="compliantSpheres", choices=("compliantSpheres", "muI"))
    parser.add_argument(
        "--effects",
        help="compliantSpheres's [model] effects (default: the scene's; the tutorial's plan: all+conduction)",
    )
    parser.add_argument(
        "--end-time", type=float, default=0.52, help="s, the run's end (the fill opens at 0.02)"
    )
    parser.add_argument("--late", type=float, default=0.1, help="s, the late W's averaging window")
    parser.add_argument("--scene", type=Path, default=TUTORIAL)
    parser.add_argument("--out", type=Path, default=ROOT / "results/benchmarks/silo_convergence")
    args = parser.parse_args(argv)
    try:
        cells = [int(value) for value in positive_list(args.cells, "--cells")]
        steps = positive_list(args.delta_t, "--delta-t")
        moduli = ["plan"]
        if args.youngs_modulus != "plan":
            moduli = [f"{v:g}" for v in positive_list(args.youngs_modulus, "--youngs-modulus")]
        if not args.late < args.end_time - 0.02:
            raise ValueError(f"--late {args.late} is out of range; admissible: < --end-time − 0.02")
    except ValueError as error:
        parser.error(str(error))
    raw = read_toml(args.scene)
    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    for n, dt, modulus in itertools.product(cells, steps, moduli):
        scene = row_scene(raw, n, dt, modulus, args.rheology, args.end_time, args.effects)
        rows.append(measure(scene, args.out / row_label(n, dt, modulus, scene), args.late)[0])
    rows = merged(args.out / "silo_convergence.csv", rows)
    write_csv(args.out / "silo_convergence.csv", rows)
    (args.out / "silo_convergence.md").write_text(markdown(rows))
    plot(rows, *case_discharges(rows, args.out), args.out / "silo_convergence.png")
    print(markdown(rows))
    return 0


def merged(path: Path, rows: list[dict]) -> list[dict]:
    """This invocation's rows over those of earlier ones (by case folder), in the order cells, Δt."""
    earlier: dict[str, dict] = {}
    if path.is_file():
        with path.open(newline="") as handle:
            for row in csv.DictReader(handle):
                earlier[row["case"]] = parse_row(row)
    earlier |= {row["case"]: row for row in rows}
    return sorted(earlier.values(), key=lambda r: (r["rheology"], r["cells_across"], -r["delta_t"]))


def case_discharges(rows: list[dict], out: Path) -> tuple[list[Discharge | None], list[Scene]]:
    """Each row's W(t) and scene, read again from its case folder (None where it has none)."""
    discharges, scenes = [], []
    for row in rows:
        case = out / row["case"]
        scene = load_scene(case / CASE_SCENE)
        scenes.append(scene)
        try:
            discharges.append(read_discharge(case, scene))
        except (ValueError, FileNotFoundError, OSError):
            discharges.append(None)
    return discharges, scenes


if __name__ == "__main__":
    sys.exit(main())
