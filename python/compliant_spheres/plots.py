"""Pictures people would rather look at than read: the paper's Figs 5–7."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .curves import Curve

FIGURES: tuple[tuple[str, str, str, bool], ...] = (
    ("fig5_pressure.png", "p_star", r"$p^* = p/(\rho_p \sigma^2 u'^2)$", True),
    ("fig6_shear_stress.png", "s_star", r"$s^* = s/(\rho_p \sigma^2 u'^2)$", True),
    ("fig7_stress_ratio.png", "ratio", r"$s/p$", False),
)


def _label(kappa: float | None) -> str:
    """Legend text of one curve."""
    return "rigid" if kappa is None else rf"$\kappa^* = 10^{{{round(math.log10(kappa))}}}$"


def plot_curves(
    curves: Sequence[Curve],
    phic: float,
    out_dir: Path,
    title: str,
    points: dict[str, Sequence[tuple[float, float, str]]] | None = None,
) -> list[Path]:
    """Write Figs 5–7 as PNGs; optional `points` per quantity overlay (φ, value, label)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    colours = plt.cm.viridis([i / max(len(curves) - 1, 1) for i in range(len(curves))])
    for filename, quantity, axis_label, logarithmic in FIGURES:
        figure, axes = plt.subplots(figsize=(6.4, 4.8))
        for curve, colour in zip(curves, colours, strict=True):
            style = "--" if curve.kappa_star is None else "-"
            colour = "black" if curve.kappa_star is None else colour
            axes.plot(
                curve.phi, getattr(curve, quantity), style, color=colour, label=_label(curve.kappa_star)
            )
        for phi, value, label in (points or {}).get(quantity, []):
            axes.plot([phi], [value], "o", color="crimson", markersize=5, label=label)
        axes.axvline(phic, color="grey", linestyle=":", label=rf"$\phi_c = {phic:.3f}$")
        if logarithmic:
            axes.set_yscale("log")
        axes.set_xlabel(r"$\phi$")
        axes.set_ylabel(axis_label)
        axes.set_title(title)
        handles, labels = axes.get_legend_handles_labels()
        unique = dict(zip(labels, handles, strict=True))
        axes.legend(unique.values(), unique.keys(), fontsize=8)
        figure.tight_layout()
        path = out_dir / filename
        figure.savefig(path, dpi=120)
        plt.close(figure)
        written.append(path)
    return written
