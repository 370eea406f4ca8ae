#!/usr/bin/env python3
"""The accuracy–cost study: error against time for each knob (T solve, mesh, Δt, end time, effects).

Runs the points of accuracy_cost_points.py (homogeneous shear: exact error; Debian's
fluidisedBed: error against the most accurate run of the same knob), each identical setting
once per round (the base appears under every knob), rounds alternating the points, repeating
the cheap homogeneous runs to take medians. The cost is the solver's own CPU time of the run
(its last ExecutionTime; on a quiet machine a serial run's wall time, and unlike the wall time
not inflated when other jobs share the cores) or, with --time-axis wall, the wall time of
blockMesh (+ setFields) + solver. Writes, in --out:

- accuracy_cost.csv — scene, knob, value, error (α and Θ parts for the bed), time_s (the
  chosen cost), wall_s, cpu_s, cpu_per_step_s, time_ratio (to the scene's base), saved_s
  (base − point), pareto (on the scene's error–time front), base, most_accurate;
- accuracy_cost.png — error vs time, log–log, one marker per knob, one panel per scene;
- accuracy_cost.md — the same as markdown tables.

Usage: nice -n 10 .venv/bin/python benchmarks/accuracy_cost.py [--scenes homogeneousShear,fluidisedBed]
       [--repeats 3] [--bed-repeats 1] [--time-axis cpu|wall] [--out results/benchmarks/accuracy_cost]
       [--quick]
"""

from __future__ import annotations

import argparse
import csv
import statistics
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from accuracy_cost_points import Point, Run, bed_points, homogeneous_points, score
from tqdm import tqdm

SCENES = ("homogeneousShear", "fluidisedBed")
EXACT_SCENES = ("homogeneousShear",)  # scored against an exact reference
COLUMNS = (
    "scene",
    "knob",
    "value",
    "error",
    "error_alpha",
    "error_theta",
    "time_s",
    "wall_s",
    "cpu_s",
    "cpu_per_step_s",
    "time_ratio",
    "saved_s",
    "pareto",
    "base",
    "most_accurate",
)
MARKERS = {"tolerance": "o", "maxIterations": "s", "mesh": "^", "deltaT": "v", "endTime": "D", "effects": "P"}


def run_points(points: list[Point], out: Path, repeats: dict[str, int]) -> dict[str, Run]:
    """Run every distinct setting (repeats per scene); the median wall time, the first run's result."""
    distinct = {point.key: point for point in points}
    folders = {
        key: out / "cases" / f"{p.scene}_{p.knob}_{p.value}".replace("/", "_") for key, p in distinct.items()
    }
    samples: dict[str, list[Run]] = {key: [] for key in distinct}
    total = sum(repeats[p.scene] for p in distinct.values())
    with tqdm(total=total, desc="accuracy-cost", unit="run") as bar:
        # alternate the points round by round, so that a change of machine load hits them alike
        for repeat in range(max(repeats.values())):
            for key, point in distinct.items():
                if repeat < repeats[point.scene]:
                    samples[key].append(point.run(folders[key]))
                    bar.update()
    return {
        key: Run(
            statistics.median(r.wall_s for r in runs),
            statistics.median(r.cpu_s for r in runs),
            statistics.median(r.cpu_per_step for r in runs),
            runs[0].observed,
        )
        for key, runs in samples.items()
    }


def pareto_front(rows: list[dict]) -> set[int]:
    """Indices of the rows that no comparable row beats in both error and time.

    Errors are comparable across knobs where they share one reference (homogeneous shear: the
    exact one); for the bed each knob has its own most accurate run, so each knob its own front.
    """

    def group(row: dict) -> tuple[str, ...]:
        return (row["scene"],) if row["scene"] in EXACT_SCENES else (row["scene"], row["knob"])

    front = set()
    for i, row in enumerate(rows):
        dominated = any(
            group(other) == group(row)
            and other["error"] <= row["error"]
            and other["time_s"] <= row["time_s"]
            and (other["error"] < row["error"] or other["time_s"] < row["time_s"])
            for other in rows
        )
        if not dominated:
            front.add(i)
    return front


def table_rows(points: list[Point], runs: dict[str, Run], time_axis: str = "cpu") -> list[dict]:
    """One row per point; time_s is the solver CPU s or the wall s (time_axis), ratio and saving vs base."""
    errors = score(points, runs)
    cost = {key: run.cpu_s if time_axis == "cpu" else run.wall_s for key, run in runs.items()}
    base_time = {p.scene: cost[p.key] for p in points if p.is_base}
    rows = []
    for p in points:
        run = runs[p.key]
        rows.append(
            {
                "scene": p.scene,
                "knob": p.knob,
                "value": p.value,
                "error": errors[(p.scene, p.knob, p.value)][0],
                "error_alpha": errors[(p.scene, p.knob, p.value)][1],
                "error_theta": errors[(p.scene, p.knob, p.value)][2],
                "time_s": cost[p.key],
                "wall_s": run.wall_s,
                "cpu_s": run.cpu_s,
                "cpu_per_step_s": run.cpu_per_step,
                "time_ratio": cost[p.key] / base_time[p.scene] if p.scene in base_time else float("nan"),
                "saved_s": base_time[p.scene] - cost[p.key] if p.scene in base_time else float("nan"),
                "base": p.is_base,
                "most_accurate": p.most_accurate,
            }
        )
    front = pareto_front(rows)
    for i, row in enumerate(rows):
        row["pareto"] = i in front
    return rows


def write_csv(path: Path, rows: list[dict]) -> None:
    """The study's CSV."""
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(COLUMNS))
        writer.writeheader()
        for row in rows:
            writer.writerow(
                {key: f"{row[key]:.4g}" if isinstance(row[key], float) else row[key] for key in COLUMNS}
            )


def write_plot(path: Path, rows: list[dict], time_axis: str = "cpu") -> None:
    """Error vs time, log–log, one panel per scene, one marker per knob, the Pareto front(s) dashed.

    An error of exactly 0 (a knob's own reference run, or a bit-identical result) is drawn as a
    hollow marker at the bottom of the panel, a third of the smallest non-zero error.
    """
    scenes = [s for s in SCENES if any(r["scene"] == s for r in rows)]
    figure, axes = plt.subplots(1, len(scenes), figsize=(6.5 * len(scenes), 5), squeeze=False)
    for axis, scene in zip(axes[0], scenes, strict=True):
        mine = [r for r in rows if r["scene"] == scene]
        floor = min((r["error"] for r in mine if r["error"] > 0), default=1.0) / 3
        shown = {id(r): max(r["error"], floor) for r in mine}
        for index, (knob, marker) in enumerate(MARKERS.items()):
            points = [r for r in mine if r["knob"] == knob]
            if not points:
                continue
            colour = f"C{index}"
            for zero in (False, True):
                chosen = [r for r in points if (r["error"] == 0) == zero]
                axis.scatter(
                    [r["time_s"] for r in chosen],
                    [shown[id(r)] for r in chosen],
                    marker=marker,
                    facecolors="none" if zero else colour,
                    edgecolors=colour,
                    label=None if zero else knob,
                    alpha=0.85,
                )
            for r in points:
                axis.annotate(r["value"], (r["time_s"], shown[id(r)]), fontsize=6, alpha=0.7)
            if scene not in EXACT_SCENES:  # each knob its own front
                front = sorted((r for r in points if r["pareto"]), key=lambda r: r["time_s"])
                axis.plot(
                    [r["time_s"] for r in front], [shown[id(r)] for r in front], "--", color=colour, lw=0.8
                )
        if scene in EXACT_SCENES:
            front = sorted((r for r in mine if r["pareto"]), key=lambda r: r["time_s"])
            axis.plot(
                [r["time_s"] for r in front], [shown[id(r)] for r in front], "k--", lw=0.8, label="Pareto"
            )
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel(
            "solver CPU time per run [s] (median)" if time_axis == "cpu" else "wall time per run [s] (median)"
        )
        axis.set_ylabel(
            "error: max rel. vs exact reference"
            if scene in EXACT_SCENES
            else "error: rel. L2 of α(y), Θ(y) vs the knob's best run (hollow: 0)"
        )
        axis.set_title(scene + ("" if scene in EXACT_SCENES else " (dashed: each knob's Pareto front)"))
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def _maybe(value: float) -> str:
    """A number for the table, or a dash for NaN (no such component)."""
    return "–" if value != value else f"{value:.2e}"


def markdown(rows: list[dict]) -> str:
    """The study as a markdown table per scene."""
    lines = []
    for scene in SCENES:
        mine = [r for r in rows if r["scene"] == scene]
        if not mine:
            continue
        lines += [
            f"### {scene}",
            "",
            "| knob | value | error | α err | Θ err | time s | × base | saved s | wall s | CPU s/step "
            "| Pareto |",
            "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|:-:|",
        ]
        for r in mine:
            value = f"**{r['value']}** (base)" if r["base"] else r["value"]
            value += " (ref)" if r["most_accurate"] and scene == "fluidisedBed" and not r["base"] else ""
            lines.append(
                f"| {r['knob']} | {value} | {r['error']:.2e} | {_maybe(r['error_alpha'])} | "
                f"{_maybe(r['error_theta'])} | {r['time_s']:.3g} | {r['time_ratio']:.2f} | "
                f"{r['saved_s']:+.2f} | {r['wall_s']:.3g} | {r['cpu_per_step_s']:.3g} | "
                f"{'✓' if r['pareto'] else ''} |"
            )
        lines.append("")
    return "\n".join(lines)


def rows_from_csv(path: Path) -> list[dict]:
    """The rows of an earlier study's CSV, typed again (to redraw its plot and table without rerunning)."""
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    for row in rows:
        for key in COLUMNS:
            if key in ("base", "most_accurate", "pareto"):
                row[key] = row[key] == "True"
            elif key not in ("scene", "knob", "value"):
                row[key] = float(row[key])
    front = pareto_front(rows)
    for i, row in enumerate(rows):
        row["pareto"] = i in front
    return rows


def write_outputs(out: Path, rows: list[dict], time_axis: str) -> None:
    """CSV, plot and markdown of the study in out."""
    write_csv(out / "accuracy_cost.csv", rows)
    write_plot(out / "accuracy_cost.png", rows, time_axis)
    (out / "accuracy_cost.md").write_text(markdown(rows))


def study(
    scenes: list[str], out: Path, repeats: dict[str, int], quick: bool = False, time_axis: str = "cpu"
) -> list[dict]:
    """Run the study and write CSV, plot and markdown into out; return the rows."""
    out.mkdir(parents=True, exist_ok=True)
    points: list[Point] = []
    if "homogeneousShear" in scenes:
        points += homogeneous_points(quick=quick)
    if "fluidisedBed" in scenes:
        points += bed_points()
    rows = table_rows(points, run_points(points, out, repeats), time_axis)
    write_outputs(out, rows, time_axis)
    return rows


def main() -> None:
    """Parse arguments, run the study, print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", default=",".join(SCENES), help=f"comma-separated, of {', '.join(SCENES)}")
    parser.add_argument(
        "--repeats", type=int, default=3, help="runs per homogeneous-shear point (median time)"
    )
    parser.add_argument("--bed-repeats", type=int, default=1, help="runs per fluidised-bed point (default 1)")
    parser.add_argument("--out", default="results/benchmarks/accuracy_cost", help="output folder")
    parser.add_argument(
        "--time-axis",
        choices=("cpu", "wall"),
        default="cpu",
        help="cost measure: the solver's CPU time (default; robust to other load) or wall time",
    )
    parser.add_argument(
        "--from-csv",
        action="store_true",
        help="run nothing: redraw plot and table from OUT/accuracy_cost.csv",
    )
    parser.add_argument(
        "--quick",
        action="store_true",
        help="homogeneous shear only: the tightest tolerance and one effect dropped, tiny mesh",
    )
    args = parser.parse_args()
    scenes = ["homogeneousShear"] if args.quick else [s.strip() for s in args.scenes.split(",") if s.strip()]
    unknown = [s for s in scenes if s not in SCENES]
    if unknown or not scenes:
        raise SystemExit(f"--scenes = {args.scenes!r} is out of range; admissible: {', '.join(SCENES)}")
    if args.repeats < 1 or args.bed_repeats < 1:
        raise SystemExit("--repeats and --bed-repeats must be >= 1")
    out = Path(args.out)
    repeats = {"homogeneousShear": args.repeats, "fluidisedBed": args.bed_repeats}
    if args.from_csv:
        write_outputs(out, rows_from_csv(out / "accuracy_cost.csv"), args.time_axis)
    else:
        study(scenes, out, repeats, args.quick, args.time_axis)
    print((out / "accuracy_cost.md").read_text())
    print(
        f"CSV: {out / 'accuracy_cost.csv'}\nplot: {out / 'accuracy_cost.png'}\n"
        f"table: {out / 'accuracy_cost.md'}"
    )


if __name__ == "__main__":
    main()
