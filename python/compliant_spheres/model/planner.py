"""The planner: the smallest set of effects whose omission costs no accuracy the scene cares about.

A scene's `[plan]` table says over which states the flow will live and how much error in p, s
and T its user accepts:

    [plan]
    phi = [0.0, 0.6]          # expected range of the solid volume fraction
    shear_rate = [1.0, 100.0] # expected range of u' [1/s] (> 0: relative errors at u' = 0 are 0/0)
    div_u = [-1.0, 1.0]       # optional, default [0, 0] (simple shear)
    tolerance = 0.01          # max relative error of p, s and T; or {p = 0.01, s = 0.01, T = 0.05}
    points = 25               # optional: grid points per range (u' log-spaced)
    pressure = [1.0, 1e3]     # optional [Pa]: what dense regions carry, for `stiffness = "plan"`
                              # (model/stiffness.py: the softest numerical E within tolerance)
    length = 0.01             # optional [m]: the smallest distance of the flow to walls or free
                              # surface (a chute's depth), for the verdict on conduction; a kind
                              # that knows it (a chute's depth, a silo's orifice) gives it by default

The full model (all five effects, MODEL.md "The effects") is the truth. Every admissible subset
of effects (contactNetwork only with compliance: 24 of the 32) is evaluated with the Python
reference on the grid, and its error is max over the grid of |q − q_full|/|q_full| for q in p, s, T.
Rigid spheres at φ ≥ φc are outside the theory (MODEL.md: inadmissible): where a subset without
compliance meets such a point its error is infinite, so compliance is kept whenever the range
reaches φc. A set is within tolerance when each of p, s, T is within its own tolerance.

The chosen set is the within-tolerance subset with the fewest effects (ties: the smaller error
relative to the tolerance, then MODEL.md's order). This is an exhaustive search — with 24
subsets it is cheaper than being clever, and unlike greedy removal it cannot miss a smaller set
because of the order in which effects were tried. The table also shows, for each effect, the
error of dropping it alone from the full model, and why it was kept or dropped.

Conduction of fluctuation energy (issue 30) is judged apart, because it is not a term of the local
balances the grid measures: with `length` in [plan] (or, without it, the scene kind's flow length:
a chute's depth, a silo's orifice), `judge_conduction` compares the largest conduction length
λ = (M σ L/(3(1−ε²)))^½ over the plan's states (model/conductivity.py) with that length h, estimates
the relative error of leaving conduction out as CONDUCTION_ERROR_PER_LENGTH λ/h (measured with the
1-D chute with conduction against the local model: docs/model-notes.md "Conduction", "Planner") and
says whether it is needed against the T tolerance. The verdict is `Plan.conduction`; when it is
needed, `Plan.effects` (what `effects = "plan"` runs) carries +conduction on top of the chosen set.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from itertools import product
from typing import Any

import numpy as np

from . import EFFECT_NAMES, Closures, CompliantSpheres, Effects, Limiters, Material
from .conductivity import DEFAULT_CONDUCTIVITY, conduction_length, conductivity_coefficient

QUANTITIES = ("p", "s", "T")
PLAN_KEYS = ("phi", "shear_rate", "div_u", "tolerance", "points", "pressure", "length")
# The relative error of leaving conduction out, per λ/h: the largest |Δ⟨T⟩|/⟨T⟩ (layer-averaged T; ū
# changes less) between the 1-D chute with conduction and the local model, per λ/h, measured by
# benchmarks/conduction_error.py for glass beads at θ = 24–29°, h = 5–40 σ (docs/model-notes.md
# "Conduction", "Planner"). It is largest at the shallowest angles, near the model's stopping angle.
CONDUCTION_ERROR_PER_LENGTH = 3.2
PLAN_LENGTH = "[plan] length"  # PlanSpec.length_origin of a length the [plan] table gives
CONDUCTION_QUANTITY = "T"  # the tolerance conduction is judged against: it is the T equation's term


@dataclass(frozen=True)
class PlanSpec:
    """The validated [plan] table: ranges of the state and the tolerance on p, s and T."""

    phi: tuple[float, float]
    shear_rate: tuple[float, float]
    div_u: tuple[float, float] = (0.0, 0.0)
    tolerance: dict[str, float] = field(default_factory=lambda: dict.fromkeys(QUANTITIES, 0.01), hash=False)
    points: int = 25
    pressure: tuple[float, float] | None = None  # Pa; the stiffness planner's range (model/stiffness.py)
    # m; the smallest distance to walls/free surface (conduction's verdict);
    length: float | None = None  # unset: the kind's (flow_length: a chute's depth, a silo's orifice)
    # where the length comes from: the [plan] table, or the scene kind's own (SceneKind.flow_length);
    # not a key of the table
    length_origin: str = field(default=PLAN_LENGTH, compare=False, metadata={"key": False})

    def grid(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The states (φ, u', ∇·u) the planner evaluates: a tensor grid over the three ranges."""
        phi = np.linspace(*self.phi, self.points if self.phi[1] > self.phi[0] else 1)
        rate = np.geomspace(*self.shear_rate, self.points if self.shear_rate[1] > self.shear_rate[0] else 1)
        div_u = np.linspace(*self.div_u, self.points if self.div_u[1] > self.div_u[0] else 1)
        if self.div_u[0] < 0.0 < self.div_u[1]:
            div_u = np.union1d(div_u, [0.0])  # simple shear is always part of a range that spans it
        grids = np.meshgrid(phi, rate, div_u, indexing="ij")
        return tuple(g.ravel() for g in grids)

    def to_table(self) -> dict[str, Any]:
        """The [plan] table this spec was read from (for the copy a case carries)."""
        tolerance: Any = self.tolerance
        if len(set(self.tolerance.values())) == 1:
            tolerance = self.tolerance["p"]
        table = {
            "phi": list(self.phi),
            "shear_rate": list(self.shear_rate),
            "div_u": list(self.div_u),
            "tolerance": tolerance,
            "points": self.points,
        }
        if self.pressure is not None:
            table["pressure"] = list(self.pressure)
        if self.length is not None and self.length_origin == PLAN_LENGTH:  # a kind's is derived again
            table["length"] = self.length
        return table


def _number(name: str, value: Any) -> float:
    """A finite number, or a ValueError naming the key."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{name} = {value!r} must be a finite number")
    return float(value)


def _range(name: str, value: Any, low: float, high: float, admissible: str, open_low: bool = False):
    """A pair [lo, hi] with lo <= hi inside the admissible interval."""
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise ValueError(f"{name} = {value!r} must be a range [lo, hi]")
    lo, hi = (_number(name, v) for v in value)
    inside = (lo > low if open_low else lo >= low) and hi <= high
    if not (lo <= hi and inside):
        raise ValueError(f"{name} = {value!r} is out of range; admissible: [lo, hi] with {admissible}")
    return (lo, hi)


def _length(value: Any) -> float:
    """plan.length: a finite number > 0 (m), or a ValueError naming it and its range."""
    admissible = "a number > 0 (m: the smallest distance of the flow to walls or free surface)"
    if isinstance(value, bool) or not isinstance(value, int | float) or not 0.0 < value < math.inf:
        raise ValueError(f"plan.length = {value!r} is out of range; admissible: {admissible}")
    return float(value)


def _tolerance(value: Any) -> dict[str, float]:
    """One tolerance for p, s and T, or a table {p, s, T} (each > 0)."""
    if isinstance(value, dict):
        unknown = [key for key in value if key not in QUANTITIES]
        missing = [key for key in QUANTITIES if key not in value]
        if unknown or missing:
            raise ValueError(
                f"plan.tolerance = {value!r} is out of range; admissible: a number or a table of p, s, T"
            )
        values = {key: _number(f"plan.tolerance.{key}", value[key]) for key in QUANTITIES}
    else:
        values = dict.fromkeys(QUANTITIES, _number("plan.tolerance", value))
    for key, tol in values.items():
        if not 0.0 < tol < 1.0:
            raise ValueError(f"plan.tolerance.{key} = {tol!r} is out of range; admissible: 0 < tolerance < 1")
    return values


def plan_from_table(table: Any) -> PlanSpec:
    """Validate a [plan] table (raises ValueError naming the key, its value and its range)."""
    if not isinstance(table, dict):
        raise ValueError("[plan] must be a table")
    unknown = [key for key in table if key not in PLAN_KEYS]
    if unknown:
        raise ValueError(f"unknown key plan.{unknown[0]}; known: {', '.join(PLAN_KEYS)}")
    for key in ("phi", "shear_rate", "tolerance"):
        if key not in table:
            raise ValueError(f"missing key plan.{key}")
    points = table.get("points", 25)
    if isinstance(points, bool) or not isinstance(points, int) or not 2 <= points <= 200:
        raise ValueError(f"plan.points = {points!r} is out of range; admissible: an integer in 2..200")
    return PlanSpec(
        phi=_range("plan.phi", table["phi"], 0.0, 1.0 - 1e-12, "0 <= lo <= hi < 1"),
        shear_rate=_range("plan.shear_rate", table["shear_rate"], 0.0, math.inf, "0 < lo <= hi", True),
        div_u=_range("plan.div_u", table.get("div_u", [0.0, 0.0]), -math.inf, math.inf, "lo <= hi"),
        tolerance=_tolerance(table["tolerance"]),
        points=points,
        pressure=(
            _range("plan.pressure", table["pressure"], 0.0, math.inf, "0 < lo <= hi", True)
            if "pressure" in table
            else None
        ),
        length=_length(table["length"]) if "length" in table else None,
    )


def admissible_subsets() -> list[Effects]:
    """Every effects set MODEL.md allows (contactNetwork only with compliance): 24 of 32."""
    subsets = []
    for switches in product((True, False), repeat=len(EFFECT_NAMES)):
        values = dict(zip(EFFECT_NAMES, switches, strict=True))
        if values["contactNetwork"] and not values["compliance"]:
            continue
        subsets.append(Effects(**values))
    return subsets


def relative_error(candidate: np.ndarray, reference: np.ndarray) -> float:
    """max |c − r|/|r| over the grid; inf where c is inadmissible (NaN) or r = 0 ≠ c."""
    candidate, reference = np.asarray(candidate, float), np.asarray(reference, float)
    if np.any(~np.isfinite(candidate) & np.isfinite(reference)):
        return math.inf
    difference = np.abs(candidate - reference)
    scale = np.abs(reference)
    with np.errstate(divide="ignore", invalid="ignore"):
        errors = np.where(difference == 0.0, 0.0, difference / scale)
    return float(np.max(errors)) if errors.size else 0.0


@dataclass(frozen=True)
class SubsetError:
    """The max relative errors of p, s, T of one effects set against the full model."""

    effects: Effects
    errors: dict[str, float]

    def within(self, tolerance: dict[str, float]) -> bool:
        """Whether each quantity is within its own tolerance."""
        return all(self.errors[q] <= tolerance[q] for q in QUANTITIES)

    def worst(self) -> float:
        """The largest of the three errors."""
        return max(self.errors.values())

    def load(self, tolerance: dict[str, float]) -> float:
        """The largest error as a fraction of its tolerance (≤ 1: within)."""
        return max(self.errors[q] / tolerance[q] for q in QUANTITIES)


@dataclass(frozen=True)
class EffectDecision:
    """One row of the plan's table."""

    effect: str
    alone: SubsetError  # the full model without this effect (and what it forces off)
    kept: bool
    why: str


@dataclass(frozen=True)
class ConductionVerdict:
    """Whether the scene needs conduction of fluctuation energy, and the numbers that say so."""

    needed: bool
    conduction_length: float  # λ (m), the largest over the plan's states
    sigma: float  # m
    phi: float  # the state where λ is largest
    shear_rate: float  # 1/s
    length: float  # h (m), [plan] length
    error: float  # the estimated relative error of leaving conduction out
    tolerance: float  # the [plan] tolerance on T
    why: str
    length_origin: str = PLAN_LENGTH  # PlanSpec.length_origin


@dataclass(frozen=True)
class Plan:
    """The planner's answer: the chosen set, its error, one decision per effect, conduction's verdict."""

    spec: PlanSpec
    chosen: SubsetError
    decisions: tuple[EffectDecision, ...]
    subsets_tried: int
    states: int
    conduction: ConductionVerdict | None = None  # None without [plan] length: not judged

    @property
    def effects(self) -> Effects:
        """The effects the scene should run: the chosen local set, with conduction when it is needed."""
        needed = self.conduction is not None and self.conduction.needed
        return replace(self.chosen.effects, conduction=True) if needed else self.chosen.effects


class Planner:
    """Measures every admissible effects set against the full model on the plan's grid."""

    def __init__(
        self, material: Material, closures: Closures | None = None, limiters: Limiters | None = None
    ):
        """The material and closures of the scene; limiters only for rcp_gap (no ν cap, strict rigid)."""
        self.material = material
        self.closures = closures or Closures()
        base = limiters or Limiters()
        # The theory, not the CFD regularisation: rigid points at φ ≥ φc are NaN (inadmissible).
        self.limiters = Limiters(rcp_gap=base.rcp_gap, phic_gap=base.phic_gap)
        if not material.has_stiffness:
            raise ValueError(
                "kn = None is out of range; admissible: kn or youngs_modulus > 0 "
                "(the planner measures against the full model, which needs the contact stiffness)"
            )

    def model(self, effects: Effects) -> CompliantSpheres:
        """The reference model with one effects set."""
        return CompliantSpheres(self.material, effects, self.closures, self.limiters)

    def outputs(self, effects: Effects, states: tuple[np.ndarray, ...]) -> dict[str, np.ndarray]:
        """p, s, T of a set on the states."""
        result = self.model(effects).evaluate(*states)
        return {q: getattr(result, q) for q in QUANTITIES}

    def measure(self, spec: PlanSpec) -> list[SubsetError]:
        """The error of every admissible subset against the full model."""
        states = spec.grid()
        full = self.outputs(Effects.all(), states)
        measured = []
        for subset in admissible_subsets():
            out = self.outputs(subset, states)
            errors = {q: relative_error(out[q], full[q]) for q in QUANTITIES}
            measured.append(SubsetError(subset, errors))
        return measured

    def plan(self, spec: PlanSpec) -> Plan:
        """The smallest within-tolerance set and the table explaining it."""
        measured = self.measure(spec)
        by_effects = {m.effects: m for m in measured}
        tolerance = spec.tolerance
        order = {name: i for i, name in enumerate(EFFECT_NAMES)}
        within = [m for m in measured if m.within(tolerance)]  # never empty: the full model is in

        def rank(m: SubsetError) -> tuple:
            """Fewest effects, then smallest error/tolerance, then MODEL.md's order of what is on."""
            return (len(m.effects.enabled()), m.load(tolerance), [order[n] for n in m.effects.enabled()])

        chosen = min(within, key=rank)
        decisions = tuple(self._decide(name, by_effects, chosen, tolerance) for name in EFFECT_NAMES)
        return Plan(spec, chosen, decisions, len(measured), spec.grid()[0].size, self.conduction(spec))

    def conduction_lengths(self, spec: PlanSpec) -> tuple[np.ndarray, tuple[np.ndarray, ...]]:
        """λ = (M σ L/(3(1−ε²)))^½ (m) of the full model on the plan's states, and the states."""
        states = spec.grid()
        full = self.model(Effects.all())
        coefficient = conductivity_coefficient(self.material.e, DEFAULT_CONDUCTIVITY)
        correlation = full.evaluate(*states).L
        return conduction_length(coefficient, full.epsilon, self.material.sigma, correlation), states

    def conduction(self, spec: PlanSpec) -> ConductionVerdict | None:
        """Conduction's verdict from the largest λ against [plan] length; None without a length."""
        if spec.length is None:
            return None
        lengths, (phi, rate, _) = self.conduction_lengths(spec)
        k = int(np.nanargmax(lengths))
        return judge_conduction(
            float(lengths[k]),
            spec.length,
            spec.tolerance[CONDUCTION_QUANTITY],
            self.material.sigma,
            float(phi[k]),
            float(rate[k]),
            spec.length_origin,
        )

    @staticmethod
    def _decide(
        name: str, by_effects: dict[Effects, SubsetError], chosen: SubsetError, tolerance: dict[str, float]
    ) -> EffectDecision:
        """Why one effect is kept or dropped."""
        alone = by_effects[Effects.all().without(name)]
        kept = name in chosen.effects.enabled()
        worst = _worst_quantity(alone, tolerance)
        if kept and not alone.within(tolerance):
            value = alone.errors[worst]
            reason = "inadmissible without it (rigid spheres at phi >= phic)" if math.isinf(value) else ""
            why = reason or f"dropping it alone: {worst} off by {value:.3g} > {tolerance[worst]:g}"
        elif kept:
            why = "within tolerance alone, but not together with the dropped effects"
        elif name == "contactNetwork" and not chosen.effects.compliance:
            why = "goes with compliance"
        else:
            why = f"the chosen set is within tolerance (max error {chosen.worst():.3g})"
        return EffectDecision(name, alone, kept, why)


def _worst_quantity(subset: SubsetError, tolerance: dict[str, float]) -> str:
    """The quantity whose error is largest relative to its tolerance."""
    return max(QUANTITIES, key=lambda q: subset.errors[q] / tolerance[q])


def conduction_error(conduction_length: float | np.ndarray, length: float | np.ndarray) -> np.ndarray:
    """The estimated relative error of leaving conduction out: CONDUCTION_ERROR_PER_LENGTH λ/h."""
    return CONDUCTION_ERROR_PER_LENGTH * np.asarray(conduction_length, dtype=float) / np.asarray(length)


def judge_conduction(
    conduction_length: float,
    length: float,
    tolerance: float,
    sigma: float,
    phi: float = math.nan,
    shear_rate: float = math.nan,
    length_origin: str = PLAN_LENGTH,
) -> ConductionVerdict:
    """Needed when the estimated error CONDUCTION_ERROR_PER_LENGTH λ/h exceeds the T tolerance."""
    error = float(conduction_error(conduction_length, length))
    needed = error > tolerance
    thickness = (
        f"the flow ({length / sigma:.3g} sigma) is {'not much thicker than' if needed else 'thick against'} "
        f"the layers over which conduction evens out T (lambda = {conduction_length / sigma:.3g} sigma)"
    )
    c = CONDUCTION_ERROR_PER_LENGTH
    why = (
        f"{thickness}: error ~ {c:g} lambda/length = {c:g} x {conduction_length / length:.3g} = "
        f"{error:.3g} {'>' if needed else '<='} tolerance {tolerance:g}"
    )
    return ConductionVerdict(
        needed, conduction_length, sigma, phi, shear_rate, length, error, tolerance, why, length_origin
    )


def plan_effects(
    material: Material, spec: PlanSpec, closures: Closures | None = None, limiters: Limiters | None = None
) -> Plan:
    """The plan for a material over a [plan] spec."""
    return Planner(material, closures, limiters).plan(spec)


def format_plan(plan: Plan) -> str:
    """The plan as a text table: effect, max relative errors if dropped, kept or dropped, why."""
    header = f"{'effect':<17} {'p if dropped':>12} {'s if dropped':>12} {'T if dropped':>12}  decision  why"
    lines = [header, "-" * len(header)]
    for row in plan.decisions:
        errors = " ".join(f"{row.alone.errors[q]:>12.3g}" for q in QUANTITIES)
        lines.append(f"{row.effect:<17} {errors}  {'kept' if row.kept else 'dropped':<8}  {row.why}")
    tolerance = ", ".join(f"{q} {plan.spec.tolerance[q]:g}" for q in QUANTITIES)
    chosen = ", ".join(f"{q} {plan.chosen.errors[q]:.3g}" for q in QUANTITIES)
    lines += [
        "",
        f"chosen effects: {plan.effects.spelling()}",
        f"its max relative error against the full model: {chosen} (tolerance: {tolerance})",
        f"measured: {plan.subsets_tried} admissible effects sets on {plan.states} states (phi "
        f"{list(plan.spec.phi)}, u' {list(plan.spec.shear_rate)} 1/s, div u {list(plan.spec.div_u)} 1/s)",
        format_conduction(plan.conduction),
    ]
    return "\n".join(lines)


def cfd_note(verdict: ConductionVerdict) -> str:
    """What a needed conduction means for the CFD run ("" when not needed)."""
    if not verdict.needed:
        return ""
    near_stop = (
        "; more still near h_stop, where a layer the local model lets flow may in fact stop"
        if verdict.error > 0.3
        else ""
    )
    return (
        "kept: the plan's effects carry +conduction (the OpenFOAM model then solves T's balance; the kinds "
        "that write T's wall conditions accept it, the others refuse it by name); without it expect the "
        f"layer-averaged T and flow to be off by about {verdict.error:.0%}{near_stop}"
    )


def format_conduction(verdict: ConductionVerdict | None) -> str:
    """Conduction's verdict as text: one line when not judged, else λ, the length, the error, why."""
    if verdict is None:
        return (
            "conduction: cannot judge (no [plan] length: the smallest distance of the flow to walls or "
            "free surface, m)"
        )
    lam, sigma = verdict.conduction_length, verdict.sigma
    relation = ">" if verdict.needed else "<="
    lines = [
        f"conduction: {'needed' if verdict.needed else 'not needed'} (estimated error of leaving it out "
        f"{verdict.error:.3g} {relation} tolerance {verdict.tolerance:g} on {CONDUCTION_QUANTITY})",
        f"  conduction length lambda = {lam:.3g} m = {lam / sigma:.3g} sigma (the largest over the plan's "
        f"states, at phi {verdict.phi:.4g}, u' {verdict.shear_rate:.3g} 1/s)",
        f"  compared with {verdict.length_origin} = {verdict.length:.3g} m = {verdict.length / sigma:.3g} "
        "sigma (the smallest distance of the flow to walls or free surface)",
        f"  why: {verdict.why}",
        f"  the estimate {CONDUCTION_ERROR_PER_LENGTH:g} lambda/length: measured on glass-bead chutes at "
        "24-29 deg (benchmarks/conduction_error.py); closer to the stopping angle the error is larger, "
        "about h_stop/length",
    ]
    if verdict.needed:
        lines.append(f"  {cfd_note(verdict)}")
    return "\n".join(lines)
