#!/usr/bin/env python3
"""Where the DEM's load sits at the jamming transition (issue 33): Z and the stress split by contact duration.

At φ around the calibrated preset's φc(μ = 0.5) = 0.5819 and κ* = 1e3 … 1e6 (e = 0.7, μ = 0.5),
one LAMMPS run per point (the harness's packing, Lees–Edwards shear, samples and block averages of
p*, s*, s/p, T*, Z: docs/dem.md), with bursts of contact dumps (dem/contacts.py) that split the
contact stress by how long each contact lasts: ≤ 1.5 t_c (binary collisions last t_c) against
longer than 3 or 10 t_c (enduring contacts). Each point's result is kept as JSON in
results/benchmarks/jamming_diagnosis/points/ (a rerun skips finished points; the LAMMPS files are in
work/, the dumps deleted once read). Then the table (markdown, docs/dem.md) and the figure.

    nice -n 19 .venv/bin/python benchmarks/jamming_diagnosis.py                 # run/resume, table, figure
    .venv/bin/python benchmarks/jamming_diagnosis.py --no-run                   # table + figure only
    nice -n 19 .venv/bin/python benchmarks/jamming_diagnosis.py --kappa 1e4 --phi 0.58 --particles 500
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from compliant_spheres.dem.averaging import after, as_dict, averages, drift, read_thermo, samples_from_rows
from compliant_spheres.dem.contact import contact
from compliant_spheres.dem.contacts import (
    BurstLayout,
    burst_instants,
    burst_layout,
    burst_shear_input,
    coordination,
    pairing_error,
    read_atoms_dump,
    read_local_dump,
)
from compliant_spheres.dem.lammps_input import PREP_RESTART, prep_input, schedule
from compliant_spheres.dem.runner import run_lammps
from compliant_spheres.dem.settings import DemSettings

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "results" / "benchmarks" / "jamming_diagnosis"
FIGURE = ROOT / "docs" / "jamming_diagnosis.png"
PHIS = (0.552, 0.562, 0.567, 0.572, 0.577, 0.582, 0.587, 0.592)  # φc ± 0.01, and below for contrast
KAPPAS = (1e3, 1e4, 1e5, 1e6)
E, MU = 0.7, 0.5
PHIC = 0.5819  # the calibrated preset's φc(μ = 0.5)
THRESHOLDS = (1.5, 2.0, 3.0, 5.0, 10.0)  # contact durations (t_c) the stress is split at
ENDURING = 3.0  # the table's "enduring": longer than this many t_c
MARGIN = 10.0  # t_c of each burst's ends not used as instants (contacts up to this long seen whole)
BURST = 40.0  # t_c per burst
VERSION = 1


def point_name(kappa: float, phi: float) -> str:
    """e.g. kappa1e+04_phi0.577."""
    return f"kappa{kappa:.0e}_phi{phi:.3f}"


def identity(kappa: float, phi: float, args: argparse.Namespace) -> dict[str, Any]:
    """What a point is: a stored result is reused only if this matches."""
    return {
        "version": VERSION,
        "kappa_star": kappa,
        "phi": phi,
        "e": E,
        "mu": MU,
        "particles": args.particles,
        "transient_strain": args.transient_strain,
        "averaging_strain": args.averaging_strain,
        "bursts": args.bursts,
        "seed": args.seed,
        "thresholds": list(THRESHOLDS),
        "burst_contact_times": BURST,
        "margin_contact_times": MARGIN,
    }


def model_values(kappa: float, phi: float) -> dict[str, Any] | None:
    """The calibrated preset's p*, s*, s/p and regime at the point (None if the model cannot be loaded)."""
    try:
        from compliant_spheres.model import dimensionless_model
        from compliant_spheres.model.rheology import Closures

        model = dimensionless_model(kappa, E, MU, closures=Closures.of_preset("calibrated"))
        out = model.evaluate(np.array([phi]), 1.0)
    except Exception as error:  # the model is edited elsewhere: the DEM does not depend on it
        print(f"  (model not evaluated: {error})")
        return None
    return {
        "p_star": float(out.p_star[0]),
        "s_star": float(out.s_star[0]),
        "ratio": float(out.ratio[0]),
        "regime": str(out.regime[0]),
    }


def analyse_bursts(
    folder: Path, plan_dt: float, contact_time: float, layout: BurstLayout, particles: int, tilt_step: float
) -> dict:
    """Contact statistics of the bursts: per burst means, then their mean and standard error."""
    frame_time = layout.frame_steps * plan_dt
    per_burst: list[dict[str, Any]] = []
    virial_errors: list[float] = []
    pairing = math.nan
    for burst in range(1, layout.bursts + 1):
        dump = folder / f"pairs.{burst:03d}.dump"
        frames = list(read_local_dump(dump))
        steps = np.array([f.step for f in frames])
        if not np.all(np.diff(steps) == layout.frame_steps):
            raise RuntimeError(f"{dump}: frames not evenly spaced by {layout.frame_steps} steps")
        lammps = np.loadtxt(folder / f"virial.{burst:03d}.txt", comments="#", ndmin=2)
        by_step = {int(row[0]): row[1:] for row in lammps}
        for frame in frames:
            if frame.step in by_step:
                w = frame.virial().sum(axis=0) / frame.volume
                ours = np.array([w[0, 0], w[1, 1], w[2, 2], w[0, 1]])
                scale = abs(by_step[frame.step][:3].mean())
                virial_errors.append(float(np.max(np.abs(ours - by_step[frame.step])) / scale))
        if burst == 1:
            _, positions = read_atoms_dump(folder / "atoms.001.dump")
            pairing = pairing_error(frames[-1], positions)
        instants = burst_instants(frames, frame_time, contact_time, THRESHOLDS, MARGIN)
        per_burst.append(
            {
                "instants": len(instants),
                "contacts": float(np.mean([i.contacts for i in instants])),
                "p_contact": float(np.mean([i.p_contact for i in instants])),
                "s_contact": float(np.mean([i.s_contact for i in instants])),
                "p_longer": np.mean([i.p_longer for i in instants], axis=0).tolist(),
                "s_longer": np.mean([i.s_longer for i in instants], axis=0).tolist(),
                "contacts_longer": np.mean([i.contacts_longer for i in instants], axis=0).tolist(),
                "overlap_longer": np.nanmean([i.overlap_longer for i in instants], axis=0).tolist(),
                "overlap_shorter": np.nanmean([i.overlap_shorter for i in instants], axis=0).tolist(),
            }
        )

    def mean_error(values: np.ndarray) -> dict[str, list[float]]:
        """Mean over bursts and its standard error, per threshold."""
        values = np.asarray(values, dtype=float)
        error = values.std(axis=0, ddof=1) / math.sqrt(len(values)) if len(values) > 1 else values * np.nan
        return {"value": np.atleast_1d(values.mean(axis=0)).tolist(), "error": np.atleast_1d(error).tolist()}

    p_contact = np.array([b["p_contact"] for b in per_burst])
    s_contact = np.array([b["s_contact"] for b in per_burst])
    p_share = np.array([np.array(b["p_longer"]) / b["p_contact"] for b in per_burst])
    s_share = np.array([np.array(b["s_longer"]) / b["s_contact"] for b in per_burst])
    z_longer = np.array([coordination(np.array(b["contacts_longer"]), particles) for b in per_burst])
    return {
        "frame_time": frame_time,
        "instants": int(sum(b["instants"] for b in per_burst)),
        "per_burst": per_burst,
        "p_contact": mean_error(p_contact),
        "s_contact": mean_error(s_contact),
        "coordination_dump": mean_error([coordination(b["contacts"], particles) for b in per_burst]),
        "p_share_of_contact_longer": mean_error(p_share),
        "s_share_of_contact_longer": mean_error(s_share),
        "coordination_longer": mean_error(z_longer),
        "overlap_longer": np.nanmean([b["overlap_longer"] for b in per_burst], axis=0).tolist(),
        "overlap_shorter": np.nanmean([b["overlap_shorter"] for b in per_burst], axis=0).tolist(),
        "virial_check_max_relative": float(max(virial_errors)) if virial_errors else math.nan,
        "virial_check_median_relative": float(np.median(virial_errors)) if virial_errors else math.nan,
        "pairing_check_max_distance_error": pairing,
        # LAMMPS' ghost images across y lag the box tilt by one step (fix deform at end of step):
        # pairs across that boundary differ by up to u' L_y dt from the positions' distances
        "pairing_check_tilt_step": tilt_step,
    }


def run_point(kappa: float, phi: float, args: argparse.Namespace) -> dict:
    """Run one point in work/<name>/ (prep, then the shear with bursts) and analyse it."""
    name = point_name(kappa, phi)
    folder = args.out / "work" / name
    folder.mkdir(parents=True, exist_ok=True)
    dem = DemSettings(
        particles=args.particles,
        transient_strain=args.transient_strain,
        averaging_strain=args.averaging_strain,
        block_strain=args.block_strain,
        seed=args.seed,
    )
    spring = contact(kappa, E, MU)
    plan = schedule(phi, spring, dem)
    layout = burst_layout(
        plan.time_step,
        spring.contact_time,
        plan.sample_steps,
        dem.transient_strain,
        dem.averaging_strain,
        args.bursts,
        BURST,
    )
    (folder / "in.prep").write_text(prep_input(phi, spring, dem, plan))
    comment = f"kn = {spring.kn!r}, e = {E}, mu = {MU}, t_c = {spring.contact_time!r}"
    (folder / "in.bursts").write_text(
        burst_shear_input(PREP_RESTART, comment, plan.time_step, plan.sample_steps, layout)
    )
    start, before = time.process_time(), os.times()
    wall = run_lammps(folder, "in.prep", "log.prep")
    wall += run_lammps(folder, "in.bursts", "log.bursts")
    children = os.times()
    rows = read_thermo(folder / "log.bursts", 0)
    samples = samples_from_rows(rows, plan.time_step)
    steady = after(samples, layout.transient_steps * plan.time_step)
    means = averages(steady, dem.block_strain)
    contacts = analyse_bursts(
        folder, plan.time_step, spring.contact_time, layout, dem.particles, plan.box_length * plan.time_step
    )
    if not contacts["pairing_check_max_distance_error"] <= 1.01 * plan.box_length * plan.time_step + 1e-9:
        raise RuntimeError(f"{folder}: the dumped pair ids and distances do not line up with the positions")
    for path in [*folder.glob("pairs.*.dump"), *folder.glob("atoms.*.dump")]:
        path.unlink()
    p_star, T_star = means["p_star"].value, means["T_star"].value
    return {
        "identity": identity(kappa, phi, args),
        "name": name,
        "contact": asdict(spring),
        "layout": asdict(layout),
        "time_step": plan.time_step,
        "means": as_dict(means),
        "drift_in_error_bars": drift(steady, dem.block_strain),
        "max_overlap": float(1.0 - steady.min_distance.min()),
        "kinetic_share_of_p": phi * T_star / p_star,  # p_kin* = n m T* = φ T*
        "network_overlap_scale": 2.0 * p_star / kappa,  # p/((π/8)E) = 2 p*/κ*
        "contacts": contacts,
        "model_calibrated": model_values(kappa, phi),
        "wall_seconds": wall,
        "lammps_cpu_seconds": children.children_user
        + children.children_system
        - before.children_user
        - before.children_system,
        "python_cpu_seconds": time.process_time() - start,
    }


def share_of_p(result: dict, threshold: float) -> tuple[float, float]:
    """Share of the total p* carried by contacts longer than `threshold` t_c (± burst error)."""
    k = THRESHOLDS.index(threshold)
    share = result["contacts"]["p_share_of_contact_longer"]
    contact_part = 1.0 - result["kinetic_share_of_p"]
    return share["value"][k] * contact_part, share["error"][k] * contact_part


def share_of_s(result: dict, threshold: float) -> tuple[float, float]:
    """Share of the contact s* carried by contacts longer than `threshold` t_c (± burst error)."""
    k = THRESHOLDS.index(threshold)
    share = result["contacts"]["s_share_of_contact_longer"]
    return share["value"][k], share["error"][k]


def table(results: list[dict]) -> str:
    """The markdown table of docs/dem.md."""
    head = (
        "| κ* | φ | φ − φc | p* | s* | s/p | T* | Z | Z (> 3 t_c) | p kinetic | p ≤ 1.5 t_c | p > 3 t_c |"
        " p > 10 t_c | s > 3 t_c | 2p*/κ* | overlap > 3 t_c | p* cal/DEM | s/p cal/DEM | regime (cal) |"
    )
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in sorted(results, key=lambda r: (r["identity"]["kappa_star"], r["identity"]["phi"])):
        ident, m, c = r["identity"], r["means"], r["contacts"]
        k3 = THRESHOLDS.index(ENDURING)
        short = (1.0 - c["p_share_of_contact_longer"]["value"][0]) * (1.0 - r["kinetic_share_of_p"])
        p3, p3e = share_of_p(r, ENDURING)
        p10, _ = share_of_p(r, 10.0)
        s3, _ = share_of_s(r, ENDURING)
        model = r["model_calibrated"]
        ratio = f"{model['p_star'] / m['p_star']['value']:.3f}" if model else "–"
        ratio_sp = f"{model['ratio'] / m['ratio']['value']:.3f}" if model else "–"
        regime = model["regime"] if model else "–"
        lines.append(
            f"| {ident['kappa_star']:.0e} | {ident['phi']:.3f} | {ident['phi'] - PHIC:+.4f}"
            f" | {m['p_star']['value']:.4g} ± {m['p_star']['error']:.2g}"
            f" | {m['s_star']['value']:.4g} | {m['ratio']['value']:.4f} | {m['T_star']['value']:.3f}"
            f" | {m['coordination']['value']:.2f} | {c['coordination_longer']['value'][k3]:.2f}"
            f" | {r['kinetic_share_of_p']:.3f} | {short:.3f} | {p3:.3f} ± {p3e:.3f} | {p10:.3f} | {s3:.3f}"
            f" | {r['network_overlap_scale']:.2g} | {c['overlap_longer'][k3]:.2g}"
            f" | {ratio} | {ratio_sp} | {regime} |"
        )
    return "\n".join(lines)


def onset_summary(results: list[dict]) -> str:
    """Per κ*: where the network's overlap c = 2 p*(> 3 t_c)/κ* extrapolates to 0 from the two densest
    points (φ_on, slope dc/dφ), c and p* at the point nearest φc, and s/p at the densest point."""
    lines = [
        "| κ* | φ_on (c → 0) | dc/dφ | φc − φ_on | c at φc | p* at φc | s/p at densest φ |",
        "|---|---|---|---|---|---|---|",
    ]
    for kappa in sorted({r["identity"]["kappa_star"] for r in results}):
        rows = sorted(
            (r for r in results if r["identity"]["kappa_star"] == kappa), key=lambda r: r["identity"]["phi"]
        )
        if len(rows) < 2:
            continue
        (a, b), near = rows[-2:], min(rows, key=lambda r: abs(r["identity"]["phi"] - PHIC))
        ca, cb = network_overlap(a), network_overlap(b)
        slope = (cb - ca) / (b["identity"]["phi"] - a["identity"]["phi"])
        onset = b["identity"]["phi"] - cb / slope
        lines.append(
            f"| {kappa:.0e} | {onset:.4f} | {slope:.2f} | {PHIC - onset:.4f} | {network_overlap(near):.2g}"
            f" | {near['means']['p_star']['value']:.4g} | {b['means']['ratio']['value']:.4f} |"
        )
    return "\n".join(lines)


def network_overlap(result: dict, threshold: float = ENDURING) -> float:
    """The overlap c the model's network would need for the DEM's enduring p: p_el = (π/8)E c → 2 p_el*/κ*."""
    return (
        2.0
        * share_of_p(result, threshold)[0]
        * result["means"]["p_star"]["value"]
        / result["identity"]["kappa_star"]
    )


def _calibrated(kappa: float) -> Any:
    """The calibrated model at κ* (None if it cannot be loaded)."""
    try:
        from compliant_spheres.model import dimensionless_model
        from compliant_spheres.model.rheology import Closures

        return dimensionless_model(kappa, E, MU, closures=Closures.of_preset("calibrated"))
    except Exception:
        return None


def figure(results: list[dict], path: Path) -> None:
    """Z(φ), the enduring share of p(φ), p*(φ) with the calibrated model and the network overlap
    2 p_el*/κ* against the model's φ − φc, per κ*, φc marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kappas = sorted({r["identity"]["kappa_star"] for r in results})
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, max(len(kappas), 1)))
    fig, axes = plt.subplots(2, 3, figsize=(17, 9.5))
    axes = axes.ravel()
    k3 = THRESHOLDS.index(ENDURING)
    for kappa, colour in zip(kappas, colours, strict=True):
        rows = [r for r in results if r["identity"]["kappa_star"] == kappa]
        rows.sort(key=lambda r: r["identity"]["phi"])
        phi = np.array([r["identity"]["phi"] for r in rows])
        label = f"κ* = {kappa:.0e}"
        z = [r["means"]["coordination"]["value"] for r in rows]
        z3 = [r["contacts"]["coordination_longer"]["value"][k3] for r in rows]
        axes[0].plot(phi, z, "o-", color=colour, label=f"{label}: all contacts")
        axes[0].plot(phi, z3, "s--", color=colour, mfc="none", label=f"{label}: > 3 t_c")
        p3 = np.array([share_of_p(r, ENDURING) for r in rows])
        p10 = np.array([share_of_p(r, 10.0)[0] for r in rows])
        axes[1].errorbar(
            phi, p3[:, 0], p3[:, 1], fmt="o-", color=colour, capsize=2, label=f"{label}: > 3 t_c"
        )
        axes[1].plot(phi, p10, "^:", color=colour, mfc="none", label=f"{label}: > 10 t_c")
        p = np.array([r["means"]["p_star"]["value"] for r in rows])
        pe = np.array([r["means"]["p_star"]["error"] for r in rows])
        axes[2].errorbar(phi, p, pe, fmt="o", color=colour, capsize=2, label=f"DEM {label}")
        model = _calibrated(kappa)
        curve = np.linspace(phi.min() - 0.004, phi.max() + 0.004, 400)
        if model is not None:
            axes[2].plot(curve, model.evaluate(curve, 1.0).p_star, "-", color=colour, lw=1)
        overlaps = np.array([network_overlap(r) for r in rows])
        axes[3].plot(phi, overlaps, "o-", color=colour, label=label)
        near = min(rows, key=lambda r: abs(r["identity"]["phi"] - PHIC))
        width = network_overlap(near)
        axes[4].plot(
            (phi - PHIC) / width, overlaps / width, "o-", color=colour, label=f"{label}: w = {width:.2g}"
        )
        ratio = np.array([r["means"]["ratio"]["value"] for r in rows])
        ratio_error = np.array([r["means"]["ratio"]["error"] for r in rows])
        axes[5].errorbar(phi, ratio, ratio_error, fmt="o", color=colour, capsize=2, label=f"DEM {label}")
        if model is not None:
            axes[5].plot(curve, model.evaluate(curve, 1.0).ratio, "-", color=colour, lw=1)
    phis = [r["identity"]["phi"] for r in results]
    curve = np.linspace(min(phis) - 0.004, max(phis) + 0.004, 400)
    axes[3].plot(curve, np.maximum(curve - PHIC, 0.0), "k-", lw=1.5, label="model: c = φ − φc (sharp)")
    x = np.linspace(-3.0, 8.0, 200)
    axes[4].plot(x, np.maximum(x, 0.0), "k-", lw=1.5, label="model (sharp): c/w = max(x, 0)")
    axes[4].plot(x, x + 1.0, "k:", lw=1, label="c/w = x + 1")
    for ax in axes:
        ax.axvline(0.0 if ax is axes[4] else PHIC, color="0.4", ls="--", lw=1)
        ax.set_xlabel("x = (φ − φc)/w" if ax is axes[4] else "φ")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("Z (contacts per sphere)")
    axes[0].set_title("(a) coordination: all contacts, and those lasting > 3 t_c")
    axes[1].set_ylabel("share of p* on contacts lasting > 3 t_c (> 10 t_c)")
    axes[1].set_title("(b) enduring-contact share of the pressure")
    axes[1].set_ylim(0, 1)
    axes[2].set_yscale("log")
    axes[2].set_ylabel("p*")
    axes[2].set_title("(c) p*: DEM (points), calibrated model (lines)")
    axes[3].set_yscale("log")
    axes[3].set_ylabel("2 p*(> 3 t_c)/κ*  (= p_el/((π/8)E))")
    axes[3].set_title("(d) the network's overlap c the DEM's enduring p needs")
    axes[4].set_xlim(-3.0, 8.0)
    axes[4].set_ylim(0.0, 9.0)
    axes[4].set_ylabel("c/w, w = c at φc")
    axes[4].set_title("(e) the onset in units of the overlap scale w = 2p*/κ* at φc")
    axes[5].set_ylabel("s/p")
    axes[5].set_title("(f) s/p: DEM (points), calibrated model (lines)")
    for ax, size in ((axes[0], 6), (axes[1], 6), (axes[2], 7), (axes[3], 7), (axes[4], 7), (axes[5], 7)):
        ax.legend(fontsize=size, ncol=2 if size == 6 else 1)
    fig.suptitle(
        "DEM at the jamming transition: e = 0.7, μ = 0.5, homogeneous shear, N = "
        f"{results[0]['identity']['particles']} (dashed: the calibrated φc = {PHIC}; issue 33)"
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def parse(argv: list[str] | None = None) -> argparse.Namespace:
    """Command line."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--phi", default=",".join(map(str, PHIS)), help="comma-separated φ")
    parser.add_argument("--kappa", default=",".join(f"{k:.0e}" for k in KAPPAS), help="comma-separated κ*")
    parser.add_argument("--particles", type=int, default=1000, help="spheres per point (default 1000)")
    parser.add_argument("--transient-strain", type=float, default=3.0, help="strain discarded (default 3)")
    parser.add_argument("--averaging-strain", type=float, default=12.0, help="strain averaged (default 12)")
    parser.add_argument("--block-strain", type=float, default=2.0, help="block of the error bars (default 2)")
    parser.add_argument("--bursts", type=int, default=8, help="bursts of contact dumps per point (default 8)")
    parser.add_argument("--seed", type=int, default=4711, help="random initial positions (default 4711)")
    parser.add_argument("--out", type=Path, default=OUT, help=f"output folder (default {OUT})")
    parser.add_argument("--figure", type=Path, default=FIGURE, help=f"figure (default {FIGURE})")
    parser.add_argument("--no-run", action="store_true", help="only the table and figure of finished points")
    parser.add_argument("--rerun", action="store_true", help="run the points again even if finished")
    args = parser.parse_args(argv)
    args.phis = [float(v) for v in args.phi.split(",")]
    args.kappas = [float(v) for v in args.kappa.split(",")]
    return args


def main(argv: list[str] | None = None) -> int:
    """Run (resume) the points cheapest first, then print the table and draw the figure."""
    args = parse(argv)
    points_dir = args.out / "points"
    points_dir.mkdir(parents=True, exist_ok=True)
    todo = [(k, p) for k in sorted(args.kappas) for p in args.phis]
    results = []
    for number, (kappa, phi) in enumerate(todo, 1):
        path = points_dir / f"{point_name(kappa, phi)}.json"
        stored = json.loads(path.read_text()) if path.is_file() else None
        if stored is not None and stored["identity"] == identity(kappa, phi, args) and not args.rerun:
            results.append(stored)
            status = "stored"
        elif args.no_run:
            continue
        else:
            stored = run_point(kappa, phi, args)
            temporary = path.with_suffix(".tmp")
            temporary.write_text(json.dumps(stored, indent=1) + "\n")
            os.replace(temporary, path)
            results.append(stored)
            status = f"ran {stored['wall_seconds']:.0f} s"
        m = stored["means"]
        p3, _ = share_of_p(stored, ENDURING)
        print(
            f"[{number}/{len(todo)}] {point_name(kappa, phi)} ({status}): p* = {m['p_star']['value']:.4g},"
            f" s/p = {m['ratio']['value']:.4f}, Z = {m['coordination']['value']:.2f},"
            f" p share > 3 t_c = {p3:.3f},"
            f" virial check {stored['contacts']['virial_check_median_relative']:.1e},"
            f" LAMMPS CPU {stored['lammps_cpu_seconds']:.0f} s",
            flush=True,
        )
    if not results:
        print("no finished points")
        return 0
    markdown = table(results) + "\n\n" + onset_summary(results)
    print(markdown)
    (args.out / "table.md").write_text(markdown + "\n")
    cpu = sum(r["lammps_cpu_seconds"] for r in results)
    print(f"LAMMPS CPU time of these {len(results)} points: {cpu / 60:.1f} min")
    figure(results, args.figure)
    print(f"figure: {args.figure}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
