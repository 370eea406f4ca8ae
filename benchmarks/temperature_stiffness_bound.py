#!/usr/bin/env python3
"""Why T* near φc cannot come within 20 % of the DEM at every stiffness (issue 33): a bound from the DEM.

In simple shear the local T balance (MODEL.md "The local T solve": the elastic stresses do no work,
every term carries the same frequency factor, which cancels) gives T = A B (σu')² with A =
2J/(15(1 − ε²)) and B the correlation-length bracket: T* depends on φ, e and μ only, not on κ*
(the `calibrated` closures add a weak κ* dependence, +4 % from κ* = 1e4 to 1e5, through their
inelastic contact value). The DEM's T* at the same (e, μ, φ) rises with κ* near and above φc (the
softer the grains, the more of the work their enduring contacts dissipate).

For each (e, μ, φ) the DEM ran at several κ*, let ρ(κ*) = T*_model/T*_DEM. Scaling the model's T*
by any κ*-independent factor c (any change of A, B, J, ε or a closure that does not depend on κ*)
gives errors c ρ − 1; the best c makes the largest |c ρ − 1| equal to
(ρ_max − ρ_min)/(ρ_max + ρ_min). So within 20 % at every κ* of the group is reachable by such a
change only if ρ_max/ρ_min ≤ 1.5. The script counts the groups where it is not: there, only a T
closure that depends on the grains' stiffness (or a T balance with the network's own dissipation)
can meet the target.

A second bound needs no κ*: below φc the same balance ties T* to s/p, (s/p) √T* = c_η, one constant
per (e, μ) (c_η = (J/15)/((1 + ε) √π/12), MODEL.md's collisional s/p (eqs. 41–42) times √T*;
0.3026 at e = 0.7, μ = 0.5, in every preset), while the
DEM's (s/p) √T* spreads over each pair's collisional points. With the model's s/p within 10 % of
the DEM's (the s/p target), its T* = c_η²/(s/p)² can be within 20 % of the DEM's at all of them only
if (X_max/X_min · 0.9/1.1)² ≤ 1.5, X = (s/p) √T* of the DEM.

DEM: docs/dem-calibration/points.csv (the calibration's 555 points) and, if present, the fresh
validation set results/dem-onset-validation/*/*/results.json (issue 33, part 3).

    .venv/bin/python benchmarks/temperature_stiffness_bound.py [--preset calibratedOnset] [--pair 1e4,1e5]
"""

from __future__ import annotations

import argparse
import csv
import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from compliant_spheres.model.rheology import Closures, dimensionless_model

ROOT = Path(__file__).resolve().parent.parent
CALIBRATION = ROOT / "docs" / "dem-calibration" / "points.csv"
VALIDATION = sorted((ROOT / "results" / "dem-onset-validation").glob("e*_mu*/kappa*_phi*/results.json"))
TARGET = 0.2  # issue 33: T* within 20 %
PRESETS = ("default", "calibrated", "calibratedOnset")

Groups = dict[tuple[float, float, float], dict[float, tuple[float, float]]]
S_OVER_P_SLACK = 0.1  # the s/p target: within 10 %


def dem_groups() -> Groups:
    """(e, μ, φ) → {κ*: (DEM T*, DEM s/p)} from the calibration points and the fresh validation sets."""
    groups: Groups = defaultdict(dict)
    with open(CALIBRATION, newline="") as handle:
        for row in csv.DictReader(handle):
            key = (float(row["e"]), float(row["mu"]), round(float(row["phi"]), 4))
            groups[key][float(row["kappa_star"])] = (float(row["T_star"]), float(row["ratio"]))
    for path in VALIDATION:
        point = json.loads(path.read_text())
        means = point["means"]
        key = (float(point["e"]), float(point["mu"]), round(float(point["phi"]), 4))
        groups[key][float(point["kappa_star"])] = (means["T_star"]["value"], means["ratio"]["value"])
    return groups


def model_temperature(preset: str, e: float, mu: float, kappa: float, phi: float) -> float:
    """The preset's T* in simple shear at (e, μ, κ*, φ), u' = 1."""
    model = dimensionless_model(kappa, e, mu, closures=Closures.of_preset(preset))
    return float(np.asarray(model.evaluate(np.array([phi]), 1.0).T).ravel()[0])


def best_error(ratios: list[float]) -> float:
    """The smallest max |c ρ − 1| over κ*-independent factors c: (ρ_max − ρ_min)/(ρ_max + ρ_min)."""
    return (max(ratios) - min(ratios)) / (max(ratios) + min(ratios))


def study(preset: str, pair: tuple[float, float] | None) -> list[dict]:
    """One row per (e, μ, φ) with two κ* or more (only `pair` if given)."""
    rows = []
    for (e, mu, phi), by_kappa in sorted(dem_groups().items()):
        kappas = sorted(k for k in by_kappa if pair is None or k in pair)
        if len(kappas) < 2:
            continue
        model = [model_temperature(preset, e, mu, k, phi) for k in kappas]
        ratios = [m / by_kappa[k][0] for m, k in zip(model, kappas, strict=True)]
        rows.append(
            {
                "e": e,
                "mu": mu,
                "phi": phi,
                "kappas": kappas,
                "dem_rise": by_kappa[kappas[-1]][0] / by_kappa[kappas[0]][0],
                "model_rise": model[-1] / model[0],
                "worst_now": max(abs(r - 1) for r in ratios),
                "bound": best_error(ratios),
            }
        )
    return rows


def collisional_study(preset: str) -> list[dict]:
    """Per (e, μ): the DEM's (s/p) √T* over its points below the preset's φc, the model's c_η, and
    the best T* error reachable with s/p within 10 %."""
    by_pair: dict[tuple[float, float], list[tuple[float, float, float]]] = defaultdict(list)
    for (e, mu, phi), by_kappa in dem_groups().items():
        phic = dimensionless_model(1e4, e, mu, closures=Closures.of_preset(preset)).phic
        if phi < phic:
            by_pair[(e, mu)] += [(phi, t, ratio) for t, ratio in by_kappa.values()]
    rows = []
    for (e, mu), points in sorted(by_pair.items()):
        x = np.array([ratio * np.sqrt(t) for _, t, ratio in points])
        model = dimensionless_model(1e4, e, mu, closures=Closures.of_preset(preset))
        out = model.evaluate(np.array([0.3]), 1.0)
        c_eta = float(np.asarray(out.s).ravel()[0] / np.asarray(out.p).ravel()[0] * np.sqrt(out.T).ravel()[0])
        spread = max(1.0, x.max() / x.min() * (1 - S_OVER_P_SLACK) / (1 + S_OVER_P_SLACK)) ** 2
        rows.append(
            {
                "e": e,
                "mu": mu,
                "points": len(points),
                "x_min": float(x.min()),
                "x_max": float(x.max()),
                "c_eta": c_eta,
                "bound": (spread - 1) / (spread + 1),
            }
        )
    return rows


def collisional_report(rows: list[dict]) -> str:
    """The second bound's table: one row per (e, μ)."""
    lines = [
        f"below φc: (s/p) √T* of the DEM against the model's constant c_η; {len(rows)} (e, μ) pairs, "
        f"{sum(r['bound'] > TARGET for r in rows)} where T* within {TARGET:.0%} at every point is out of "
        f"reach with s/p within {S_OVER_P_SLACK:.0%}",
        "",
        "the pairs whose DEM spreads beyond the s/p slack (best reachable > 0):",
        "",
        "| e | μ | points below φc | DEM (s/p) √T* | model c_η | best reachable T* error |",
        "|---|---|---|---|---|---|",
    ]
    for r in (r for r in rows if r["bound"] > 0):
        lines.append(
            f"| {r['e']:g} | {r['mu']:g} | {r['points']} | {r['x_min']:.3f}–{r['x_max']:.3f} | "
            f"{r['c_eta']:.4f} | {r['bound']:.0%} |"
        )
    return "\n".join(lines)


def report(rows: list[dict], preset: str, pair: tuple[float, float] | None) -> str:
    """The counts, then the groups where no κ*-independent change reaches the target."""
    over_now = [r for r in rows if r["worst_now"] > TARGET]
    impossible = [r for r in rows if r["bound"] > TARGET]
    span = "κ* = " + " and ".join(f"{k:g}" for k in pair) if pair else "all κ* the DEM ran"
    lines = [
        f"preset {preset}, T* in simple shear against the DEM at {span}: {len(rows)} (e, μ, φ) groups",
        f"- T* off by more than {TARGET:.0%} at some κ* of the group now: {len(over_now)}",
        f"- of those, beyond the reach of any κ*-independent change (bound > {TARGET:.0%}): "
        f"{sum(r['bound'] > TARGET for r in over_now)}",
        "",
        "| e | μ | φ | κ* | DEM T* rise over κ* | model's rise | worst |T*/DEM − 1| now | best reachable |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in sorted(impossible, key=lambda r: -r["bound"]):
        lines.append(
            f"| {r['e']:g} | {r['mu']:g} | {r['phi']:g} | {', '.join(f'{k:g}' for k in r['kappas'])} | "
            f"{r['dem_rise']:.2f}× | {r['model_rise']:.2f}× | {r['worst_now']:.0%} | {r['bound']:.0%} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Parse the arguments, print the counts and the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="calibratedOnset", help=f"one of {', '.join(PRESETS)}")
    parser.add_argument("--pair", default=None, help="two κ* to compare only, e.g. 1e4,1e5 (default: all)")
    args = parser.parse_args(argv)
    if args.preset not in PRESETS:
        parser.error(f"--preset {args.preset!r} is out of range; admissible: {', '.join(PRESETS)}")
    pair = None
    if args.pair is not None:
        try:
            pair = tuple(float(k) for k in args.pair.split(","))
        except ValueError:
            pair = ()
        if len(pair) != 2 or not all(k > 0 for k in pair):
            parser.error(f"--pair {args.pair!r} is out of range; admissible: two κ* > 0, e.g. 1e4,1e5")
    print(report(study(args.preset, pair), args.preset, pair))
    print()
    print(collisional_report(collisional_study(args.preset)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
