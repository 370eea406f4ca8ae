"""Figs 5–7 (the reference curves by κ*) with the DEM points and their error bars on top."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..curves import compute_curves
from ..model import critical_volume_fraction
from ..plots import FIGURES


def dem_figures(finished: Sequence[dict], e: float, mu: float, out: Path) -> list[Path]:
    """One PNG per quantity: a model curve per κ* of the DEM points, the points in the same colour."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    kappas = sorted({r["kappa_star"] for r in finished})
    curves = [c for c in compute_curves(e, mu, kappas) if c.kappa_star is not None]
    colours = plt.cm.viridis([i / max(len(kappas) - 1, 1) * 0.8 for i in range(len(kappas))])
    phic = critical_volume_fraction(mu)
    written = []
    for filename, quantity, axis_label, logarithmic in FIGURES:
        figure, axes = plt.subplots(figsize=(6.4, 4.8))
        for curve, colour in zip(curves, colours, strict=True):
            exponent = round(math.log10(curve.kappa_star))
            axes.plot(
                curve.phi,
                getattr(curve, quantity),
                "-",
                color=colour,
                label=rf"model $\kappa^*=10^{exponent}$",
            )
            points = sorted(
                (r for r in finished if r["kappa_star"] == curve.kappa_star), key=lambda r: r["phi"]
            )
            axes.errorbar(
                [r["phi"] for r in points],
                [r["means"][quantity]["value"] for r in points],
                yerr=[r["means"][quantity]["error"] for r in points],
                fmt="o",
                color=colour,
                markeredgecolor="black",
                capsize=3,
                label=rf"DEM (LAMMPS) $\kappa^*=10^{exponent}$",
            )
        axes.axvline(phic, color="grey", linestyle=":", label=rf"$\phi_c = {phic:.3f}$")
        if logarithmic:
            axes.set_yscale("log")
        axes.set_xlim(0.48, 0.64)
        axes.set_xlabel(r"$\phi$")
        axes.set_ylabel(axis_label)
        axes.set_title(f"DEM against the model, e = {e}, μ = {mu}")
        axes.legend(fontsize=8)
        figure.tight_layout()
        path = out / filename.replace(".png", "_dem.png")
        figure.savefig(path, dpi=120)
        plt.close(figure)
        written.append(path)
    return written


def calibration_figures(
    points: Sequence,
    e: float,
    mu: float,
    out: Path,
    held_out: bool = False,
    preset: object = "calibrated",
    constants: object = None,
) -> list[Path]:
    """Figs 5–7 for one (e, μ) side by side: default (dashed) and preset (solid) curves per κ*, DEM points."""
    import numpy as np

    from ..model import Closures, dimensionless_model
    from .calibration import closures_with

    fitted = closures_with(preset, constants)
    fitted_label = preset if isinstance(preset, str) else "fitted"
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    mine = [p for p in points if abs(p.e - e) < 1e-9 and abs(p.mu - mu) < 1e-9]
    kappas = sorted({p.kappa_star for p in mine})
    colours = plt.cm.viridis([i / max(len(kappas) - 1, 1) * 0.85 for i in range(len(kappas))])
    phi = np.linspace(0.45, 0.639, 400)
    names = {"p_star": "p", "s_star": "s", "ratio": "ratio"}
    curves = {
        (kappa, label): dimensionless_model(kappa, e, mu, closures=closures).evaluate(phi, 1.0)
        for kappa in kappas
        for closures, label in ((Closures(), "default"), (fitted, fitted_label))
    }
    figure, panels = plt.subplots(1, 3, figsize=(15, 4.6))
    for axes, (_, quantity, axis_label, logarithmic) in zip(panels, FIGURES, strict=True):
        for kappa, colour in zip(kappas, colours, strict=True):
            exponent = round(math.log10(kappa))
            for label, style in (("default", "--"), (fitted_label, "-")):
                axes.plot(
                    phi,
                    getattr(curves[kappa, label], names[quantity]),
                    style,
                    color=colour,
                    linewidth=1.2,
                    label=rf"{label} $\kappa^*=10^{{{exponent}}}$",
                )
            mine_k = sorted((p for p in mine if p.kappa_star == kappa), key=lambda p: p.phi)
            axes.errorbar(
                [p.phi for p in mine_k],
                [getattr(p, quantity) for p in mine_k],
                yerr=[getattr(p, f"{quantity}_error") for p in mine_k],
                fmt="o",
                color=colour,
                markeredgecolor="black",
                capsize=3,
                label=rf"DEM $\kappa^*=10^{{{exponent}}}$",
            )
        if logarithmic:
            axes.set_yscale("log")
        axes.set_xlim(0.48, 0.64)
        axes.set_xlabel(r"$\phi$")
        axes.set_ylabel(axis_label)
    panels[0].legend(fontsize=6, ncol=2)
    tag = "held out" if held_out else "fitted"
    figure.suptitle(
        f"Figs 5-7, e = {e}, μ = {mu} ({tag}): default closures dashed, {fitted_label} solid, DEM points"
    )
    figure.tight_layout()
    path = out / f"figs5-7_e{e}_mu{mu}.png"
    figure.savefig(path, dpi=80)
    plt.close(figure)
    return [path]
