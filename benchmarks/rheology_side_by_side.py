#!/usr/bin/env python3
"""compliantSpheres ("default", "calibrated") and μ(I) side by side against the laboratory laws (issue 31).

Three flows, each run on the same cases for the three rheologies (same grains, contact network,
mesh and time step), against the laboratory's laws, with the solver's CPU cost:

1. Column collapse (kind columnCollapse) at a = H/L = 1, 3, 6: tutorials/columnCollapse/sweep.toml
   (1 mm glass beads, L = 10 mm, 5 cells across L, no-slip base) with `[flow] packing = "static"`
   for all three (the column starts in the static bed under its own weight, φ = φc at its top: μ(I),
   whose pressure is the contact network's alone, carries nothing in a loose column below φc) and
   the stiffness planner's E for sweep.toml given explicitly to all three (`stiffness = "plan"` is
   compliantSpheres' only), so that they share the contact network and Δt (elastic_courant = 1).
   Per run: (L∞−L)/L, H∞/L, time to rest, the kind's check, CPU, CPU per step and the distance to
   the laws of scenes/kinds/column_collapse/laws.py; a = 3 also at 10 cells across L (convergence).
   The collapse also runs μ(I) with Lagrée, Staron & Popinet 2011's viscosity floor (`muIFloor`:
   ν_min = σ (g σ)^½, 9.90e-5 m²/s for 1 mm), at 5 cells; the chute and the silo run without it.
2. Inclined chute (kind inclinedChute): θ = 22…28°, h = 10, 20, 30 σ. The steady 1-D solution of each
   rheology (the kind's reference_profile, which the CFD chute matches within 1–2 %) gives ū and
   Fr = ū/√(g h cosθ) (Pouliquen 1999's definition; benchmarks/h_stop.py uses √(g h), 2–6 % larger),
   against Pouliquen's flow rule Fr = β h/h_stop(θ) (constants imported from benchmarks/h_stop.py).
   Then the CFD chute of each rheology at θ = 24°, h = 20 σ (as benchmarks/mu_i_chute.py sets it
   up, 40 cells, Δt = 1.25e-5 s) for its cost and its distance to its own 1-D solution.
3. Silo (kind siloDischarge): results/silo/sweep_base.toml at D = 20 mm (E = 25 MPa, Δt = 1e-4 s, 3
   outer correctors: docs/validation.md "The silo"'s settings), W and Beverloo's C = W/(ρb √g D^1.5).

The materials are chosen before any comparison, never fitted to it:
- μ(I) for glass beads: Jop, Forterre & Pouliquen 2005, J. Fluid Mech. 541, 167 (their glass beads,
  d = 0.5 mm): μs = tan 20.9° = 0.382, μ2 = tan 32.76° = 0.643 (Δμ = 0.261), I0 = 0.279. The same
  constants in all three flows.
- The collapse and the silo: the tutorials' 1 mm glass beads (ρp = 2500 kg/m³, e = 0.9, μ = 0.4).
- The chute: Pouliquen 1999's glass beads, σ = 0.5 mm, ρp = 2500 kg/m³, e = 0.9, μ = 0.5 (the glass
  of benchmarks/h_stop.py, which compares with the same flow rule; the chute tutorial's e = 0.7 is a
  soft-grain test value), at the chute tutorial's and benchmark's stiffness kn = 1000 N/m (E = 2.5 MPa).

    nice -n 10 .venv/bin/python benchmarks/rheology_side_by_side.py [--flows collapse,convergence,chute,silo]
        [--aspects 1,3,6] [--collapse-rheologies default,calibrated,muI,muIFloor]
        [--out results/benchmarks/side_by_side]

Resumable: a case that ran to its end is reused, one stopped midway is resumed; one whose solver
failed is recorded (CASE.failed) and reported, not rerun (delete the file to retry); a case whose
scene.toml is not this scene's (other settings) is an error, never reused, resumed or rerun. The
collapse table merges the rows of earlier invocations (collapse.csv). Writes a CSV and
a markdown table per flow under --out, docs/side_by_side_collapse.png and docs/side_by_side_chute.png.
"""

from __future__ import annotations

import argparse
import csv
import math
import re
import sys
import time
import tomllib
from pathlib import Path
from typing import Any

import numpy as np

from compliant_spheres.harness.check import check_case
from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.openfoam.read import latest_time
from compliant_spheres.openfoam.run import RunError
from compliant_spheres.scenes import Scene, scene_from_dict
from compliant_spheres.scenes.kinds.column_collapse.aspect_sweep import aspect_scene
from compliant_spheres.scenes.kinds.column_collapse.laws import distance_to_laws, laws_of
from compliant_spheres.scenes.kinds.inclined_chute.case import reference_profile
from compliant_spheres.scenes.kinds.silo_discharge.laws import beverloo_coefficient
from compliant_spheres.scenes.scene_file import CASE_SCENE, scene_to_toml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from h_stop import BETA, LENGTH, THETA1, THETA2, pouliquen_h_stop

ROOT = Path(__file__).resolve().parent.parent
G = 9.81
MU_I = {"rheology": "muI", "mu_s": 0.382, "delta_mu": 0.261, "i0": 0.279}  # Jop et al. 2005, glass
RHEOLOGIES: dict[str, dict[str, Any]] = {
    "default": {"effects": "all", "closures": "default"},
    "calibrated": {"effects": "all", "closures": "calibrated"},
    "muI": MU_I,
}
# the collapse's fourth: μ(I) with Lagrée, Staron & Popinet 2011 (J. Fluid Mech. 686, 378) §2.3.1's
# viscosity floor η_min = ρ d (g d)^½, i.e. ν_min = σ (g σ)^½ (viscosity_floor; as
# tutorials/muIColumnCollapse/scene.toml), which keeps grains that left the jammed body (φ < φc, p = 0)
# from sliding on without stress; the chute and the silo keep the three above
COLLAPSE_RHEOLOGIES = (*RHEOLOGIES, "muIFloor")
LABELS = {
    "default": 'compliantSpheres "default"',
    "calibrated": 'compliantSpheres "calibrated"',
    "muI": "μ(I)",
    "muIFloor": "μ(I) with ν_min",
}
CHUTE_GRAINS = {"sigma": 5e-4, "rho_p": 2500.0, "e": 0.9, "mu": 0.5, "kn": 1000.0}
CHUTE_ANGLES = (22.0, 24.0, 26.0, 28.0)
CHUTE_DEPTHS = (10.0, 20.0, 30.0)  # σ
SILO_ORIFICE = 0.02  # m
NO_RUN = False  # --no-run: report what the cases hold, start no solver


def read_toml(path: Path) -> dict:
    """A TOML file as a dict."""
    return tomllib.loads(path.read_text())


def viscosity_floor(raw: dict) -> float:
    """Lagrée et al. 2011's η_min/ρ = σ (g σ)^½ [m²/s] for the grains of the scene table `raw`."""
    sigma = float(raw["material"]["sigma"])
    return sigma * math.sqrt(float(raw["flow"].get("g", G)) * sigma)


def with_model(raw: dict, name: str) -> dict:
    """A scene table with [model] set to the rheology `name` (other [model] keys dropped)."""
    table = {section: dict(values) for section, values in raw.items()}
    if name == "muIFloor":
        table["model"] = {**MU_I, "nu_min": viscosity_floor(raw)}
    else:
        table["model"] = dict(RHEOLOGIES[name])
    return table


def cpu_and_steps(case: Path) -> tuple[float, int]:
    """The solver's CPU time (sum of the last ExecutionTime of every twoPhaseEulerFoam log, resumed
    runs and a silo's fill included) and its number of time steps."""
    cpu, steps = 0.0, 0
    for log in sorted(case.glob("log*.twoPhaseEulerFoam*")):  # log., log.fill., log.<n> kept on resume
        text = log.read_text(errors="replace")
        times = re.findall(r"^ExecutionTime = ([0-9.eE+-]+) s", text, re.M)
        cpu += float(times[-1]) if times else 0.0
        steps += len(re.findall(r"^Time = ", text, re.M))
    return cpu, steps


def run_cost(case: Path, note: str) -> dict[str, Any]:
    """A row's cost columns: the solver's CPU, its steps, CPU per step (NaN before any run) and the note."""
    cpu, steps = cpu_and_steps(case) if (case / "log.twoPhaseEulerFoam").exists() else (math.nan, 0)
    return {
        "cpu_s": cpu,
        "steps": steps,
        "cpu_per_step_ms": 1e3 * cpu / steps if steps else math.nan,
        "note": note,
    }


def run_or_reuse(scene: Scene, case: Path, label: str) -> tuple[Any | None, str]:
    """The kind's check of the case (run or resumed here unless it ran to its end) and a note."""
    carried = case / CASE_SCENE
    if carried.is_file() and carried.read_text() != scene_to_toml(scene):
        raise ValueError(
            f"{case}: its {CASE_SCENE} is not this scene's (other settings); it is neither reused, resumed "
            "nor rerun as this one: move it aside to run this scene there"
        )
    failed = case.with_name(case.name + ".failed")
    try:
        return check_case(case), "reused"
    except (ValueError, FileNotFoundError, OSError):
        pass
    if failed.exists():
        print(f"  {label}: failed before ({failed.name}); not rerun", flush=True)
        return latest_check(case), failed.read_text().strip()
    if NO_RUN:
        reached = latest_time(case) if (case / "system").is_dir() else "–"
        print(f"  {label}: not finished (latest time {reached}); --no-run: reported as it stands", flush=True)
        return latest_check(case), f"not finished (latest t = {reached} s of {scene.numerics.end_time:.4g})"
    print(f"  {label}: running {case} (end time {scene.numerics.end_time:g} s) …", flush=True)
    start = time.time()
    try:
        run_scene(scene, case, resume=True)
    except RunError as error:
        note = f"solver failed: {str(error).splitlines()[0][:200]}"
        failed.write_text(note + "\n")
        print(f"  {label}: {note}", flush=True)
        return latest_check(case), note
    print(f"  {label}: done in {time.time() - start:.0f} s of wall time", flush=True)
    return check_case(case), "run"


def latest_check(case: Path) -> Any | None:
    """The kind's check at the latest written time of a run that stopped early (None if nothing after 0)."""
    try:
        if float(latest_time(case)) <= 0.0:
            return None
        return check_case(case, latest=True)
    except (ValueError, FileNotFoundError, OSError, IndexError):
        return None


def write_csv(path: Path, rows: list[dict]) -> None:
    """Rows as CSV (the union of their keys as header)."""
    columns: list[str] = []
    for row in rows:
        columns += [key for key in row if key not in columns]
    with path.open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)


def verdict(row: dict) -> str:
    """The row's check, with its note where the run did not simply run or get reused."""
    check = row.get("check", "not run")
    return check if row["note"] in ("run", "reused") else f"{check} ({row['note']})"


def fmt(value: Any, spec: str = ".3f") -> str:
    """A number in `spec`, or a dash for None / NaN."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "–"
    return format(value, spec)


# ---------------------------------------------------------------- the column collapse


def collapse_base() -> tuple[dict, float]:
    """sweep.toml's table with the planner's E (3 significant digits) given explicitly, packing static."""
    raw = read_toml(ROOT / "tutorials/columnCollapse/sweep.toml")
    planned = scene_from_dict(raw).material.youngs_modulus  # stiffness = "plan": the planner's E
    modulus = float(f"{planned:.3g}")
    raw["material"]["youngs_modulus"] = modulus
    raw["flow"]["packing"] = "static"
    raw.pop("plan", None)
    return raw, planned


def collapse_scene(raw: dict, name: str, aspect: float, cells: int) -> Scene:
    """The base at aspect ratio `aspect`, `cells` across L, with the rheology `name`."""
    table = with_model(raw, name)
    table["mesh"] = {**table["mesh"], "cells_across": cells}
    point = aspect_scene(scene_from_dict(table), aspect)
    # take the point's height, end time and writes and load it afresh, so that elastic_courant sets
    # Δt from the point's own write interval as the loader does for a scene file (aspect_scene only
    # shrinks the base's step to whole steps per write); the committed tables were run so
    table["scene"] = {**table["scene"], "name": f"{name}_a{aspect:g}_n{cells}"}
    table["flow"] = {**table["flow"], "height": point.flow.height}
    table["numerics"] = {
        **table["numerics"],
        "end_time": point.numerics.end_time,
        "write_interval": point.numerics.write_interval,
    }
    return scene_from_dict(table)


def collapse_row(name: str, scene: Scene, case: Path, report: Any, note: str) -> dict:
    """One collapse run's figures (NaN where the run has none)."""
    a = scene.flow.aspect_ratio
    row: dict[str, Any] = {
        "rheology": name,
        "aspect_ratio": a,
        "cells_across": scene.mesh.cells_across,
        "delta_t_s": scene.numerics.delta_t,
        "end_time_s": scene.numerics.end_time,
        "runout_normalised": math.nan,
        "height_normalised": math.nan,
        "time_to_rest_s": math.nan,
        "check": "not run",
        **run_cost(case, note),
    }
    if report is None:
        return row
    h = report.history
    runout, height = h.normalised()
    row.update(
        runout_normalised=runout,
        height_normalised=height,
        time_to_rest_s=math.nan if h.time_to_rest is None else h.time_to_rest,
        check=collapse_verdict(report),
        fastest_deposit_m_s=float(h.deposit_speeds.max()),
        volume_error=report.volume_error,
        last_time_s=float(h.times[-1]),
        runout_before_far_wall_normalised=front_before_far_wall(h),
    )
    # a run whose front reached the far wall (a film of grains, not the deposit): its run-out's distance
    # to the laws is that of the front before it (marked † in the table)
    basis = row["runout_before_far_wall_normalised"]
    row["runout_basis"] = "front before the far wall" if math.isfinite(basis) else "deposit"
    for quantity, value in (("runout", basis if math.isfinite(basis) else runout), ("height", height)):
        for label, distance in distance_to_laws(quantity, a, value).items():
            row[f"{quantity} vs {label}"] = distance
    return row


def front_before_far_wall(h: Any) -> float:
    """(x_f − L)/L at the last written time before the front first came within two cells of the far
    wall (NaN if it never did): the deposit's front before a film of grains ran out to the wall."""
    far = (h.mesh.nx - 2) * h.mesh.cell
    reached = np.nonzero(h.fronts >= far)[0]
    if reached.size == 0 or reached[0] == 0:
        return math.nan
    length = h.scene.flow.length
    return float((h.fronts[reached[0] - 1] - length) / length)


def collapse_verdict(report: Any) -> str:
    """pass, or FAIL with the criteria that failed."""
    h = report.history
    misses = [
        text
        for failed, text in (
            (not report.in_domain, "α out of [0, 1)"),
            (not report.within_free_fall, "faster than free fall"),
            (report.volume_error > report.tolerance, "volume"),
            (not report.front_moved, "front < 2 cells"),
            (h.time_to_rest is None, "not at rest"),
            (h.reaches_far_wall, "far wall"),
        )
        if failed
    ]
    return "pass" if not misses else "FAIL: " + ", ".join(misses)


def run_collapse(
    out: Path, aspects: list[float], cells_list: list[int], names: tuple[str, ...] = COLLAPSE_RHEOLOGIES
) -> list[dict]:
    """Every (rheology, a, cells) collapse, run or reused, as rows (rheologies in the order `names`)."""
    raw, planned = collapse_base()
    print(
        f"collapse: the planner's E for sweep.toml is {planned:.6g} Pa; every rheology runs at "
        f"{raw['material']['youngs_modulus']:.3g} Pa, packing static (muIFloor's ν_min = "
        f"{viscosity_floor(raw):.3g} m²/s)",
        flush=True,
    )
    rows = []
    for cells in cells_list:
        for aspect in aspects:
            for name in names:
                scene = collapse_scene(raw, name, aspect, cells)
                case = out / "cases" / "collapse" / scene.name
                case.parent.mkdir(parents=True, exist_ok=True)
                report, note = run_or_reuse(scene, case, scene.name)
                row = collapse_row(name, scene, case, report, note)
                rows.append(row)
                print(
                    f"  {scene.name}: run-out {fmt(row['runout_normalised'])}, H∞/L "
                    f"{fmt(row['height_normalised'])}, {row['check']}, CPU {fmt(row['cpu_s'], '.0f')} s",
                    flush=True,
                )
    return rows


def collapse_markdown(rows: list[dict]) -> str:
    """The collapse table and the distance to each law."""
    laws = [key for row in rows for key in row if " vs " in key]
    laws = list(dict.fromkeys(laws))
    lines = [
        "| rheology | a | cells across L | Δt [s] | (L∞−L)/L | H∞/L | at rest [s] | check | CPU [s] | "
        "steps | CPU/step [ms] | (x_f−L)/L before the far wall |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {LABELS[r['rheology']]} | {r['aspect_ratio']:g} | {r['cells_across']} | "
            f"{r['delta_t_s']:.3g} | "
            f"{fmt(r['runout_normalised'])} | {fmt(r['height_normalised'])} | "
            f"{fmt(r['time_to_rest_s'], '.3g') if r['check'] != 'not run' else '–'} | {verdict(r)} | "
            f"{fmt(r['cpu_s'], '.0f')} | {r['steps']} | {fmt(r['cpu_per_step_ms'], '.2f')} | "
            f"{fmt(r.get('runout_before_far_wall_normalised'))} |"
        )
    lines += [
        "",
        "Distance to the laws (model / law − 1; laws.py; †: the front before a film of grains reached "
        "the far wall, not the measured L∞):",
        "",
    ]
    lines += ["| rheology | a | cells | " + " | ".join(laws) + " |", "|---|---|---|" + "---|" * len(laws)]
    for r in rows:
        mark = "†" if r.get("runout_basis") == "front before the far wall" else ""
        cells = [fmt(r.get(key), "+.0%") + (mark if key.startswith("runout") else "") for key in laws]
        lines.append(
            f"| {LABELS[r['rheology']]} | {r['aspect_ratio']:g} | {r['cells_across']} | "
            + " | ".join(cells)
            + " |"
        )
    return "\n".join(lines)


def plot_collapse(rows: list[dict], path: Path) -> None:
    """Run-out and H∞/L against a: the rheologies (5 and 10 cells) and the published laws."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fine = np.geomspace(0.7, 8.0, 200)
    figure, axes = plt.subplots(1, 2, figsize=(12, 7.0))
    colours = {
        "default": "tab:blue",
        "calibrated": "tab:orange",
        "muI": "tab:green",
        "muIFloor": "tab:purple",
    }
    for axis, quantity, key, ylabel in (
        (axes[0], "runout", "runout_normalised", r"$(L_\infty - L)/L$"),
        (axes[1], "height", "height_normalised", r"$H_\infty/L$"),
    ):
        for law, style in zip(laws_of(quantity), ("k-", "k--", "k:"), strict=False):
            axis.plot(fine, law(fine), style, lw=1.2, label=law.label)
        before = "runout_before_far_wall_normalised"
        for name in COLLAPSE_RHEOLOGIES:
            for cells, marker, fill in ((5, "o-", "full"), (10, "s--", "none")):
                mine = [r for r in rows if r["rheology"] == name and r["cells_across"] == cells]
                mine = [r for r in mine if math.isfinite(r[key]) and r[key] > 0]
                walled = [r for r in mine if math.isfinite(r.get(before, math.nan))]
                if quantity == "runout":  # a front at the far wall is a film's, not the deposit's
                    mine = [r for r in mine if r not in walled]
                if mine:
                    axis.plot(
                        [r["aspect_ratio"] for r in mine],
                        [r[key] for r in mine],
                        marker,
                        color=colours[name],
                        fillstyle=fill,
                        ms=7,
                        label=f"{LABELS[name]}, {cells} cells across L",
                    )
                if quantity == "runout" and walled:
                    axis.plot(
                        [r["aspect_ratio"] for r in walled],
                        [r[before] for r in walled],
                        "^" if cells == 5 else "v",
                        color=colours[name],
                        fillstyle=fill,
                        ms=8,
                        label=f"{LABELS[name]}, {cells} cells: front before a film reached the far wall",
                    )
        axis.set(xscale="log", yscale="log", xlabel=r"aspect ratio $a = H/L$", ylabel=ylabel)
        axis.set_xticks([1, 2, 3, 6], labels=["1", "2", "3", "6"])
        axis.xaxis.set_minor_formatter(plt.NullFormatter())
        axis.grid(True, which="both", alpha=0.3)
        # below the panel: the points of a = 3 and 6 lie where an inner legend would sit
        axis.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
    figure.suptitle(
        "Column collapse, 1 mm glass, L = 10 mm, static packing, the same E and Δt for every rheology",
        fontsize=10,
    )
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def report_collapse(rows: list[dict], out: Path, figures: Path) -> None:
    """Print and write the collapse table (merging rows of earlier invocations), draw the figure."""
    path = out / "collapse.csv"
    keep = {(r["rheology"], r["aspect_ratio"], r["cells_across"]) for r in rows}
    if path.exists():
        with path.open() as handle:
            earlier = [parse_row(r) for r in csv.DictReader(handle)]
        rows = rows + [
            r for r in earlier if (r["rheology"], r["aspect_ratio"], r["cells_across"]) not in keep
        ]
    order = list(COLLAPSE_RHEOLOGIES)
    rows.sort(key=lambda r: (r["cells_across"], r["aspect_ratio"], order.index(r["rheology"])))
    write_csv(path, rows)
    table = collapse_markdown(rows)
    (out / "collapse.md").write_text(table + "\n")
    print("\n" + table + "\n", flush=True)
    plot_collapse(rows, figures / "side_by_side_collapse.png")
    print(f"wrote {path}, {out / 'collapse.md'}, {figures / 'side_by_side_collapse.png'}", flush=True)


def parse_row(row: dict[str, str]) -> dict[str, Any]:
    """A CSV row back to numbers where it holds one (empty: NaN)."""
    parsed: dict[str, Any] = {}
    for key, text in row.items():
        if key in ("rheology", "check", "note"):
            parsed[key] = text
            continue
        try:
            parsed[key] = float(text) if text != "" else math.nan
        except ValueError:
            parsed[key] = text
    for key in ("cells_across", "steps"):
        parsed[key] = int(parsed[key])
    return parsed


# ---------------------------------------------------------------- the inclined chute


def chute_table(name: str, theta: float, depth: float, cells: int = 40) -> dict:
    """The inclinedChute scene table of rheology `name` (a layer `depth` m under 0.25 depth of air)."""
    model = dict(RHEOLOGIES[name])
    if name != "muI":
        model["full_pressure_gradient"] = "on"  # the chute tutorial's: the weight is carried by ∇p
    height = 1.25 * depth
    return {
        "scene": {
            "name": f"{name}_chute_{theta:g}deg_{depth / CHUTE_GRAINS['sigma']:g}sigma",
            "kind": "inclinedChute",
        },
        "material": dict(CHUTE_GRAINS),
        "model": model,
        "flow": {"theta": theta, "depth": depth, "height": height},
        "mesh": {"cells_across": cells, "cells_along": 1},
    }


def steady_range_in(message: str) -> tuple[float, float] | None:
    """The steady range of θ (degrees) a reference's out-of-range error names."""
    found = re.search(r"admissible: ([0-9.eE+-]+) < theta < ([0-9.eE+-]+) degrees", message)
    return (float(found.group(1)), float(found.group(2))) if found else None


def chute_1d_row(name: str, theta: float, depth_sigma: float) -> dict:
    """ū and Fr = ū/√(g h cosθ) of the rheology's steady 1-D chute against Pouliquen's flow rule."""
    sigma = CHUTE_GRAINS["sigma"]
    depth = depth_sigma * sigma
    h_stop = pouliquen_h_stop(theta)
    rule = BETA * depth_sigma / h_stop if depth_sigma > h_stop else 0.0
    row: dict[str, Any] = {
        "rheology": name,
        "theta_deg": theta,
        "depth_sigma": depth_sigma,
        "h_stop_sigma": h_stop,
        "h_over_h_stop": depth_sigma / h_stop,
        "froude_pouliquen": rule,
        "u_mean_m_s": math.nan,
        "froude": math.nan,
        "ratio": math.nan,
        "regime": "",
    }
    start = time.perf_counter()
    try:
        profile = reference_profile(scene_from_dict(chute_table(name, theta, depth)))
    except ValueError as error:
        span = steady_range_in(str(error))
        if span is None:
            raise
        row["regime"] = (
            f"stops (below its steady range {span[0]:.2f}–{span[1]:.2f}°)"
            if theta <= span[0]
            else f"accelerates (above its steady range {span[0]:.2f}–{span[1]:.2f}°)"
        )
        return row
    if profile.u[-1] == 0.0:
        row["regime"] = "stops (a static layer above φc)"
        return row
    mean = float(np.trapezoid(profile.u, profile.y) / depth)
    froude = mean / math.sqrt(G * depth * math.cos(math.radians(theta)))
    row.update(
        u_mean_m_s=mean,
        froude=froude,
        ratio=froude / rule if rule > 0 else math.nan,
        regime="steady",
        phi_base=float(profile.phi[0]),
        seconds=time.perf_counter() - start,
    )
    return row


def chute_cfd_scene(name: str, end_time: float, theta: float = 24.0, depth_sigma: float = 20.0) -> Scene:
    """The CFD chute of benchmarks/mu_i_chute.py (40 cells over 1.25 h, Δt = 1.25e-5 s) with this
    flow's grains, started from the rheology's own 1-D solution."""
    table = chute_table(name, theta, depth_sigma * CHUTE_GRAINS["sigma"])
    table["numerics"] = {"delta_t": 1.25e-5, "end_time": end_time, "write_interval": end_time / 2}
    return scene_from_dict(table)


def chute_cfd_row(name: str, scene: Scene, case: Path, report: Any, note: str) -> dict:
    """A CFD chute's cost and its deviations from its own 1-D solution."""
    row: dict[str, Any] = {
        "rheology": name,
        "theta_deg": scene.flow.theta,
        "depth_sigma": scene.flow.depth / scene.material.sigma,
        "cells": scene.mesh.cells_across,
        "delta_t_s": scene.numerics.delta_t,
        "end_time_s": scene.numerics.end_time,
        **run_cost(case, note),
    }
    if report is not None:
        for quantity in ("phi", "u", "T", "p"):
            row[f"dev_{quantity}"] = report.deviations.get(quantity, math.nan)
        row.update(
            unsteadiness=report.unsteadiness, check="pass" if report.passed else "FAIL", time_s=report.time
        )
    return row


def report_chute(out: Path, figures: Path, end_time: float) -> None:
    """The 1-D flow rule of the three rheologies against Pouliquen's, then one CFD chute each for its cost."""
    print("chute: the steady 1-D solutions (θ, h) of each rheology against Pouliquen's flow rule", flush=True)
    rows = [
        chute_1d_row(name, theta, depth)
        for name in RHEOLOGIES
        for theta in CHUTE_ANGLES
        for depth in CHUTE_DEPTHS
    ]
    write_csv(out / "chute_flow_rule.csv", rows)
    print("chute: the CFD chute at θ = 24°, h = 20 σ, one rheology after the other", flush=True)
    cfd = []
    for name in RHEOLOGIES:
        scene = chute_cfd_scene(name, end_time)
        case = out / "cases" / "chute" / scene.name
        case.parent.mkdir(parents=True, exist_ok=True)
        report, note = run_or_reuse(scene, case, scene.name)
        cfd.append(chute_cfd_row(name, scene, case, report, note))
    write_csv(out / "chute_cfd.csv", cfd)
    table = chute_markdown(rows, cfd)
    (out / "chute.md").write_text(table + "\n")
    print("\n" + table + "\n", flush=True)
    plot_chute(rows, figures / "side_by_side_chute.png")
    print(
        f"wrote {out / 'chute_flow_rule.csv'}, chute_cfd.csv, chute.md, {figures / 'side_by_side_chute.png'}"
    )


def chute_markdown(rows: list[dict], cfd: list[dict]) -> str:
    """The flow-rule table (one row per θ, h; one column per rheology) and the CFD cost table."""
    names = list(RHEOLOGIES)
    lines = [
        "Fr = ū/√(g h cosθ) of each rheology's steady 1-D chute (glass, σ = 0.5 mm, e = 0.9, μ = 0.5, "
        "kn = 1000 N/m, no-slip base), against Pouliquen's flow rule Fr = β h/h_stop(θ) (ratio in brackets):",
        "",
        "| θ [°] | h/σ | h/h_stop | Pouliquen | " + " | ".join(LABELS[n] for n in names) + " |",
        "|---|---|---|---|" + "---|" * len(names),
    ]
    for theta in CHUTE_ANGLES:
        for depth in CHUTE_DEPTHS:
            mine = {r["rheology"]: r for r in rows if r["theta_deg"] == theta and r["depth_sigma"] == depth}
            first = mine[names[0]]
            rule = (
                f"{first['froude_pouliquen']:.3f}"
                if first["froude_pouliquen"] > 0
                else "no flow (h < h_stop)"
            )
            cells = []
            for name in names:
                r = mine[name]
                if r["regime"] != "steady":
                    cells.append(r["regime"])
                elif r["froude_pouliquen"] > 0:
                    cells.append(f"{r['froude']:.3f} ({r['ratio']:.2f})")
                else:
                    cells.append(f"{r['froude']:.3f} (flows where the rule has none)")
            lines.append(
                f"| {theta:g} | {depth:g} | {first['h_over_h_stop']:.2f} | {rule} | "
                + " | ".join(cells)
                + " |"
            )
    lines += [
        "",
        "The CFD chute at θ = 24°, h = 20 σ (40 cells over 1.25 h, Δt = 1.25e-5 s), started from each "
        "rheology's own 1-D solution, one after the other in the same invocation: its distance to that "
        "solution over the interior y < 0.8 h (the kind's check) and its cost:",
        "",
        "| rheology | t [s] | φ | u | T | p | unsteadiness | check | CPU [s] | steps | CPU/step [ms] |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in cfd:
        lines.append(
            f"| {LABELS[r['rheology']]} | {fmt(r.get('time_s'), 'g')} | {fmt(r.get('dev_phi'), '.2%')} | "
            f"{fmt(r.get('dev_u'), '.2%')} | {fmt(r.get('dev_T'), '.2%')} | {fmt(r.get('dev_p'), '.2%')} | "
            f"{fmt(r.get('unsteadiness'), '.2%')} | {verdict(r)} | {fmt(r['cpu_s'], '.0f')} | "
            f"{r['steps']} | {fmt(r['cpu_per_step_ms'], '.2f')} |"
        )
    return "\n".join(lines)


def plot_chute(rows: list[dict], path: Path) -> None:
    """Fr against h/σ, one panel per θ: the three rheologies' 1-D chutes and Pouliquen's rule."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {"default": "tab:blue", "calibrated": "tab:orange", "muI": "tab:green"}
    figure, axes = plt.subplots(1, len(CHUTE_ANGLES), figsize=(14, 4.2), sharey=True)
    for axis, theta in zip(axes, CHUTE_ANGLES, strict=True):
        h_stop = pouliquen_h_stop(theta)
        depths = np.linspace(h_stop, 35.0, 100)
        axis.plot(depths, BETA * depths / h_stop, "k-", label="Pouliquen: β h/h_stop")
        axis.axvline(h_stop, color="k", ls=":", lw=0.8)
        for name in RHEOLOGIES:
            mine = [r for r in rows if r["rheology"] == name and r["theta_deg"] == theta]
            flowing = [r for r in mine if r["regime"] == "steady"]
            if flowing:
                axis.plot(
                    [r["depth_sigma"] for r in flowing],
                    [r["froude"] for r in flowing],
                    "o-",
                    color=colours[name],
                    label=LABELS[name],
                )
            still = [r for r in mine if r["regime"] != "steady"]
            if still:
                axis.plot(
                    [r["depth_sigma"] for r in still],
                    [0.0] * len(still),
                    "x",
                    color=colours[name],
                    ms=9,
                    label=f"{LABELS[name]}: {still[0]['regime'].split(' (')[0]}",
                )
        axis.set(title=f"θ = {theta:g}° (h_stop = {h_stop:.1f} σ)", xlabel="h / σ", xlim=(0, 35))
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=6.5, loc="upper left")
    axes[0].set_ylabel(r"Fr = $\bar u/\sqrt{g h \cos\theta}$")
    figure.suptitle(
        "Steady 1-D chutes, glass σ = 0.5 mm (e = 0.9, μ = 0.5), no-slip base, against Pouliquen's flow rule "
        f"(θ1 = {THETA1}°, θ2 = {THETA2}°, L = {LENGTH} d, β = {BETA})",
        fontsize=10,
    )
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


# ---------------------------------------------------------------- the silo


def silo_scene(name: str) -> Scene:
    """results/silo/sweep_base.toml (docs/validation.md's silo settings) at D = 20 mm, rheology `name`."""
    table = with_model(read_toml(ROOT / "results/silo/sweep_base.toml"), name)
    table["scene"] = {**table["scene"], "name": f"silo_{name}"}
    table["flow"] = {**table["flow"], "orifice": SILO_ORIFICE}
    return scene_from_dict(table)


def silo_row(name: str, scene: Scene, case: Path, report: Any, note: str) -> dict:
    """W, Beverloo's C and the cost of one silo run (CPU of the fill and of the discharge)."""
    row: dict[str, Any] = {
        "rheology": name,
        "case": str(case.relative_to(ROOT)) if case.is_relative_to(ROOT) else str(case),
        "youngs_modulus_pa": scene.material.youngs_modulus,
        "delta_t_s": scene.numerics.delta_t,
        **run_cost(case, note),
    }
    if report is None:
        return row
    window = report.window
    row.update(
        base_over_weight=report.fill.base_ratio,
        W_kg_m_s=window.rate if window else math.nan,
        window=f"{window.start:.2f}–{window.end:.2f} s" if window else "none",
        C=beverloo_coefficient(window.rate, scene) if window else math.nan,
        W_over_beverloo=window.rate / report.beverloo() if window else math.nan,
        fastest_over_free_fall=report.jet.speed_max / report.free_fall_speed,
        check="pass" if report.passed else "FAIL",
    )
    return row


def report_silo(out: Path, default_case: Path) -> None:
    """The silo of the three rheologies (the default's from an existing case when given), its table."""
    rows = []
    for name in ("default", "calibrated", "muI"):
        scene = silo_scene(name)
        case = out / "cases" / "silo" / scene.name
        if name == "default" and default_case.is_dir():
            print(f"  silo_default: reusing {default_case}", flush=True)
            case, report, note = (
                default_case,
                check_case(default_case),
                "reused (the orifice sweep's D = 20 mm)",
            )
        else:
            case.parent.mkdir(parents=True, exist_ok=True)
            report, note = run_or_reuse(scene, case, scene.name)
        rows.append(silo_row(name, scene, case, report, note))
    write_csv(out / "silo.csv", rows)
    lines = [
        "| rheology, E, Δt | base pressure / weight before opening | steady W (kg/(m s)) | "
        "C = W/(ρb √g D^1.5) | W / Beverloo (Staron 2014 CD) | fastest grains / free fall | check | "
        "CPU [s] | steps | CPU/step [ms] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {LABELS[r['rheology']]}, {r['youngs_modulus_pa'] / 1e6:g} MPa, {r['delta_t_s']:g} s | "
            f"{fmt(r.get('base_over_weight'), '.4f')} | "
            f"{fmt(r.get('W_kg_m_s'), '.1f')} ({r.get('window', '–')}) | "
            f"{fmt(r.get('C'), '.2f')} | {fmt(r.get('W_over_beverloo'), '.2f')} | "
            f"{fmt(r.get('fastest_over_free_fall'), '.2f')} | {verdict(r)} | "
            f"{fmt(r['cpu_s'], '.0f')} | {r['steps']} | {fmt(r['cpu_per_step_ms'], '.1f')} |"
        )
    table = "\n".join(lines)
    (out / "silo.md").write_text(table + "\n")
    print("\n" + table + "\n", flush=True)
    print(f"wrote {out / 'silo.csv'}, {out / 'silo.md'}", flush=True)


# ---------------------------------------------------------------- main


def main() -> None:
    """Run (or reuse) the flows asked for, print and write their tables, draw the figures."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--flows",
        default="collapse,convergence,chute,silo",
        help="comma-separated, run in this order: collapse (5 cells), convergence (a = 3 at 10 cells), "
        "chute, silo",
    )
    parser.add_argument("--aspects", default="1,3,6", help="collapse aspect ratios a = H/L")
    parser.add_argument(
        "--collapse-rheologies",
        default=",".join(COLLAPSE_RHEOLOGIES),
        help="the collapse's (5 cells) rheologies, run in this order; the table keeps earlier rows",
    )
    parser.add_argument("--convergence-aspect", type=float, default=3.0)
    parser.add_argument("--chute-end-time", type=float, default=0.1, help="s, the CFD chutes' run")
    parser.add_argument(
        "--silo-default-case",
        type=Path,
        default=ROOT / "results/silo/sweep_cs/points/D20mm_f00d014f62",
        help="an existing finished silo case of the default closures at these settings to reuse "
        "(the orifice sweep's D = 20 mm point); run afresh if absent",
    )
    parser.add_argument("--out", type=Path, default=ROOT / "results/benchmarks/side_by_side")
    parser.add_argument("--figures", type=Path, default=ROOT / "docs")
    parser.add_argument(
        "--no-run",
        action="store_true",
        help="start no solver: report finished cases, and unfinished ones at their latest written time",
    )
    args = parser.parse_args()
    global NO_RUN
    NO_RUN = args.no_run
    flows = [flow.strip() for flow in args.flows.split(",") if flow.strip()]
    unknown = set(flows) - {"collapse", "convergence", "chute", "silo"}
    if unknown:
        parser.error(
            f"--flows: unknown {', '.join(sorted(unknown))}; admissible: collapse, convergence, chute, silo"
        )
    args.out.mkdir(parents=True, exist_ok=True)
    aspects = [float(a) for a in args.aspects.split(",")]
    names = tuple(name.strip() for name in args.collapse_rheologies.split(",") if name.strip())
    if set(names) - set(COLLAPSE_RHEOLOGIES):
        parser.error(
            f"--collapse-rheologies: unknown {', '.join(sorted(set(names) - set(COLLAPSE_RHEOLOGIES)))}; "
            f"admissible: {', '.join(COLLAPSE_RHEOLOGIES)}"
        )
    if "collapse" in flows or "convergence" in flows:
        rows = run_collapse(args.out, aspects, [5], names) if "collapse" in flows else []
        if "convergence" in flows:
            # the two rheologies furthest apart first: the finer runs cost 8 times the coarse ones
            rows += run_collapse(args.out, [args.convergence_aspect], [10], ("default", "muI", "calibrated"))
        report_collapse(rows, args.out, args.figures)
    if "chute" in flows:
        report_chute(args.out, args.figures, args.chute_end_time)
    if "silo" in flows:
        report_silo(args.out, args.silo_default_case)


if __name__ == "__main__":
    main()
