"""The pointwise stress matrix of issue 5: a grid of hard states through the Python reference.

Every valid effect set (24) × every closure set of CLOSURES (every pair of the radial and
restitution tables, every other row of the correlation-length and φc tables, every preset) × e × μ
× κ* (compliant sets only) defines one model; each model is evaluated on φ × u' × ∇·u. The φ axis holds both
sides of every φc of the μ axis, of 0.49 (where Torquato's g0 changes branch), of
0.64 − rcpGap and of 0.64. The same states (a stride of them) go through the C++ core via the
CSV contract (tests/cross/test_stress_matrix.py). Dimensionless materials: ρp = σ = 1, kn = κ*, so
κ* is the stiffness at u' = 1 and the u' axis spans κ*(u') = κ*/u'² far beyond 1e1..1e11.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from .model import (
    CORRELATION_MODELS,
    EFFECT_NAMES,
    NETWORK_MODELS,
    ONSET_MODELS,
    PHIC_MODELS,
    PRESET_NAMES,
    RADIAL_MODELS,
    RESTITUTION_MODELS,
    Closures,
    CompliantSpheres,
    Effects,
    Limiters,
    Material,
)

KAPPA_STARS = tuple(10.0**k for k in range(1, 12))  # 1e1 … 1e11
RESTITUTIONS = (0.05, 0.1, 0.7, 0.99, 0.999)
FRICTIONS = (0.0, 0.1, 0.5, 2.0)  # φc(μ) = 0.634, 0.613, 0.587, 0.581
SHEAR_RATES = (0.0, 1e-12, 1e-6, 1e-2, 1.0, 1e2, 1e4)
DIVERGENCES = (0.0, 1e-3, 10.0, -1e-3, -10.0)
# Closure sets as the CSV contract names them: (radial, restitution, correlation, critical, preset,
# network, onset), "" = the preset's (the first preset: MODEL.md's closures). Every pair of the first two
# tables; each other row of the other families; each other preset.
CLOSURE_COLUMNS = ("radial", "restitution", "correlation", "critical", "preset", "network", "onset")
CLOSURES: tuple[tuple[str, str, str, str, str, str, str], ...] = (
    *(
        (radial, restitution, "", "", "", "", "")
        for radial, restitution in itertools.product(RADIAL_MODELS, RESTITUTION_MODELS)
    ),
    *(("", "", correlation, "", "", "", "") for correlation in CORRELATION_MODELS[1:]),
    *(("", "", "", critical, "", "", "") for critical in PHIC_MODELS[1:]),
    *(("", "", "", "", preset, "", "") for preset in PRESET_NAMES[1:]),
    *(("", "", "", "", "", network, "") for network in NETWORK_MODELS[1:]),
    *(("", "", "", "", "", "", onset) for onset in ONSET_MODELS[1:]),
)
RCP_GAP = 1e-4
NU_MAX = 1e3  # the OpenFOAM model's default cap, applied in the matrix so capped states are counted
TORQUATO_BRANCH = 0.49
# Decreases of p at Torquato's branch switch (φ = 0.49) are counted apart: since MODEL.md's
# correction (g_CS(0.49) exactly) there must be none; the earlier 6-digit constant made 1.2e-6.
TORQUATO_STEP = 1.22e-6
# Decreases this small (relative) are round-off of the T solve (tolerance 1e-14 on T^½), counted apart.
ROUNDOFF = 1e-12


def _phi_axis() -> np.ndarray:
    """φ from 0 to 0.7, with both sides of every singular or switching point."""
    points = [0.0, 1e-6, 0.05, 0.1, 0.2, 0.3, 0.4, 0.45, 0.48, 0.5, 0.52, 0.55, 0.57, 0.6, 0.62]
    points += [0.625, 0.63, 0.636, 0.638, 0.639, 0.645, 0.65, 0.66, 0.68, 0.7]
    points += [TORQUATO_BRANCH - 1e-9, TORQUATO_BRANCH, TORQUATO_BRANCH + 1e-9]
    for phic in (0.634, 0.613, 0.587, 0.581):
        points += [phic - 1e-3, phic - 1e-7, phic, phic + 1e-7, phic + 1e-3]
    rcp = 0.64 - RCP_GAP
    points += [rcp - 1e-7, rcp, rcp + 1e-7, 0.64 - 1e-7, 0.64, 0.64 + 1e-7]
    return np.unique(np.array(points))


PHIS = _phi_axis()


def effect_sets() -> list[Effects]:
    """Every valid effect set (contactNetwork needs compliance): 24."""
    sets = []
    for bits in itertools.product((False, True), repeat=len(EFFECT_NAMES)):
        values = dict(zip(EFFECT_NAMES, bits, strict=True))
        if values["contactNetwork"] and not values["compliance"]:
            continue
        sets.append(Effects(**values))
    return sets


@dataclass(frozen=True)
class MatrixModel:
    """One material + effects + closures of the matrix."""

    effects: Effects
    closures: tuple[str, str, str, str, str]  # as CLOSURES
    e: float
    mu: float
    kappa_star: float | None

    def build(self, limit_rigid: bool = False) -> CompliantSpheres:
        """The reference model (uncapped CSV mode unless told; rigid points inadmissible)."""
        material = Material(sigma=1.0, rho_p=1.0, e=self.e, mu=self.mu, kn=self.kappa_star)
        limiters = Limiters(rcp_gap=RCP_GAP, nu_max=NU_MAX, limit_rigid=limit_rigid)
        return CompliantSpheres(material, self.effects, closures_of(self.closures), limiters)


def closures_of(names: tuple[str, ...]) -> Closures:
    """The Closures of one CLOSURES entry (its names in CLOSURE_COLUMNS' order)."""
    radial, restitution, correlation, critical, preset, network, onset = names
    return Closures.of_preset(preset, radial, restitution, correlation, critical, network, onset)


def models() -> Iterator[MatrixModel]:
    """Every model of the matrix."""
    for effects in effect_sets():
        kappas = KAPPA_STARS if effects.compliance else (None,)
        for names, e, mu, kappa in itertools.product(CLOSURES, RESTITUTIONS, FRICTIONS, kappas):
            yield MatrixModel(effects, names, e, mu, kappa)


def state_grid() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(φ, u', ∇·u) arrays of shape (len(u'), len(∇·u), len(φ)): φ varies along the last axis."""
    shear, div, phi = np.meshgrid(SHEAR_RATES, DIVERGENCES, PHIS, indexing="ij")
    return phi, shear, div


@dataclass
class MatrixSummary:
    """What the Python pass over the matrix found."""

    models: int = 0
    states: int = 0
    counts: dict[str, int] = field(default_factory=dict)
    rigid_limited: int = 0  # the same grid in CFD mode (limit_rigid)
    nonfinite: list[str] = field(default_factory=list)
    negative: list[str] = field(default_factory=list)
    decreasing: list[str] = field(default_factory=list)  # outside the documented Torquato step
    torquato_steps: int = 0  # decreases of p at φ = 0.49 with Torquato (documented)
    largest_torquato_step: float = 0.0  # relative
    roundoff_drops: int = 0  # decreases of at most ROUNDOFF (relative): the T solve's tolerance
    largest_roundoff_drop: float = 0.0


def _add(total: dict[str, int], counts: dict[str, int]) -> None:
    """Accumulate counts (max_iterations as a maximum)."""
    for name, value in counts.items():
        total[name] = (
            max(total.get(name, 0), value) if name == "max_iterations" else total.get(name, 0) + value
        )


def check_model(spec: MatrixModel, summary: MatrixSummary) -> None:
    """Evaluate one model on the grid; record non-finite, negative and decreasing states."""
    phi, shear, div = state_grid()
    out = spec.build().evaluate(phi, shear, div)
    summary.models += 1
    summary.states += phi.size
    _add(summary.counts, out.counts())
    admissible = out.regime != "inadmissible"
    for name in ("T", "p", "s", "ratio", "L", "collision_frequency", "p_prime", "nu"):
        values = getattr(out, name)
        bad = admissible & ~np.isfinite(values)
        if np.any(bad):
            summary.nonfinite.append(f"{spec}: {name} at {np.count_nonzero(bad)} states")
    for name in ("T", "p"):
        bad = admissible & (getattr(out, name) < 0)
        if np.any(bad):
            summary.negative.append(f"{spec}: {name} < 0 at {np.count_nonzero(bad)} states")
    _check_monotone(spec, out.p, admissible, summary)
    if not spec.effects.compliance:
        summary.rigid_limited += (
            spec.build(limit_rigid=True).evaluate(phi, shear, div).counts()["rigid_limited"]
        )


def _check_monotone(spec: MatrixModel, p: np.ndarray, admissible: np.ndarray, summary: MatrixSummary) -> None:
    """p non-decreasing along φ (last axis) over consecutive admissible states."""
    pair = admissible[..., 1:] & admissible[..., :-1]
    with np.errstate(invalid="ignore", over="ignore"):  # p from 0 to large: -inf, not a drop
        drop = (p[..., :-1] - p[..., 1:]) / np.maximum(np.abs(p[..., :-1]), 1e-300)
    falling = pair & (drop > ROUNDOFF)
    summary.roundoff_drops += int(np.count_nonzero(pair & (drop > 0) & ~falling))
    summary.largest_roundoff_drop = max(
        summary.largest_roundoff_drop, float(np.max(drop[pair & ~falling], initial=0))
    )
    if not np.any(falling):
        return
    at_branch = np.zeros_like(falling)
    at_branch[..., np.searchsorted(PHIS, TORQUATO_BRANCH) - 1] = True
    # (any closure: only Torquato's switches branch there, and since MODEL.md's correction none does)
    torquato = falling & at_branch & (drop < TORQUATO_STEP)
    summary.torquato_steps += int(np.count_nonzero(torquato))
    summary.largest_torquato_step = max(
        summary.largest_torquato_step, float(np.max(drop[torquato], initial=0))
    )
    other = falling & ~torquato
    if np.any(other):
        index = tuple(i[0] for i in np.nonzero(other))
        summary.decreasing.append(
            f"{spec}: p falls by {drop[index]:.3g} from phi = {float(PHIS[index[-1]])!r} "
            f"(u' = {SHEAR_RATES[index[0]]}, div u = {DIVERGENCES[index[1]]}); "
            f"{np.count_nonzero(other)} states"
        )


def run_python_matrix() -> MatrixSummary:
    """The whole matrix through the Python reference."""
    summary = MatrixSummary()
    for spec in models():
        check_model(spec, summary)
    return summary


def csv_rows(stride: int = 1) -> list[list[str]]:
    """Rows of the CSV contract (`compliant-spheres evaluate --input`) for every stride-th state."""
    phi, shear, div = (a.ravel() for a in state_grid())
    rows: list[list[str]] = []
    offset = 0
    for spec in models():
        kn = "" if spec.kappa_star is None else repr(spec.kappa_star)
        effects = spec.effects.spelling()
        for index in range(offset % stride, phi.size, stride):
            state = [repr(float(phi[index])), repr(float(shear[index])), repr(float(div[index]))]
            rows.append([*state, kn, "1.0", "1.0", repr(spec.e), repr(spec.mu), "0.0", ""])
            rows[-1] += [effects, *spec.closures]
        offset += 1  # a different phase per model: every state of the grid is sampled somewhere
    return rows


def states_per_model() -> int:
    """φ × u' × ∇·u."""
    return len(PHIS) * len(SHEAR_RATES) * len(DIVERGENCES)
