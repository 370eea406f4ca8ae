"""The numbers behind the paper's Figs 5–7: p*, s* and s/p against φ, one curve per κ*."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .model import dimensionless_model
from .table import format_value, write_table_atomically

DEFAULT_KAPPAS: tuple[float, ...] = (1e1, 1e3, 1e5, 1e7, 1e9, 1e11)
CURVE_COLUMNS: tuple[str, ...] = ("kappa_star", "phi", "regime", "p_star", "s_star", "ratio", "T_star")


@dataclass
class Curve:
    """One κ* (None: rigid spheres) over a φ grid, in dimensionless form."""

    kappa_star: float | None
    phi: np.ndarray
    regime: np.ndarray
    p_star: np.ndarray
    s_star: np.ndarray
    ratio: np.ndarray
    T_star: np.ndarray


def phi_grid(start: float = 0.45, stop: float = 0.66, count: int = 421) -> np.ndarray:
    """The volume fractions of the figures (both sides of φc and of 0.64)."""
    return np.linspace(start, stop, count)


def compute_curves(
    e: float, mu: float, kappas: Sequence[float] = DEFAULT_KAPPAS, phi: np.ndarray | None = None
) -> list[Curve]:
    """The full model at each κ*, plus the rigid limit (compliance off), at u' = 1."""
    phi = phi_grid() if phi is None else np.asarray(phi, dtype=float)
    curves = []
    for kappa in [*kappas, None]:
        effects = "all" if kappa is not None else "pairDistribution+friction+correlation"
        out = dimensionless_model(kappa, e, mu, effects=effects).evaluate(phi, 1.0)
        curves.append(Curve(kappa, phi, out.regime, out.p_star, out.s_star, out.ratio, out.T_star))
    return curves


def write_curves_csv(curves: Sequence[Curve], path: Path) -> None:
    """All curves in one long table (κ* empty for the rigid limit)."""
    rows = []
    for curve in curves:
        for i in range(curve.phi.size):
            rows.append(
                {
                    "kappa_star": "" if curve.kappa_star is None else format_value(curve.kappa_star),
                    "phi": format_value(curve.phi[i]),
                    "regime": str(curve.regime[i]),
                    "p_star": format_value(curve.p_star[i]),
                    "s_star": format_value(curve.s_star[i]),
                    "ratio": format_value(curve.ratio[i]),
                    "T_star": format_value(curve.T_star[i]),
                }
            )
    write_table_atomically(Path(path), CURVE_COLUMNS, rows)
