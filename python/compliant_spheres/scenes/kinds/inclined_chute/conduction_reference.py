"""The 1-D steady chute with conduction of fluctuation energy (issue 30): h_stop and the flow rule.

A layer of depth h on a bumpy base inclined at θ, uniform along the slope, y normal to the base,
z = h − y the depth below the free surface. As in `reference.py` (the local model) the momentum
balance gives dp/dy = −ρp φ g cosθ and ds/dy = −ρp φ g sinθ, so s/p = tanθ everywhere. In every
regime of the model (kinetic network) s/p = c_η σu'/T^½ (MODEL.md eq. 46), so the slope fixes

    r = σu'/T^½ = tanθ/c_η   at every depth,   u' = r T^½/σ.

With conduction T is no longer set by the local balance; it obeys the steady balance of
fluctuation energy (issue 30; MODEL.md eq. 14 with the flux kept)

    0 = −dq/dy + s_coll u' − Γ,   q = −κ dT/dy,   κ = (M/6) ρp φ σ² f  (model/conductivity.py),

with p, s, Γ the model's own at (φ, T, u') (`evaluate_at_temperature`: the same f, compliance and
correlation length as the local model). The unknowns are φ(y), T(y), q(y); p = P(φ, T) is the
model's pressure, so the weight gives dφ/dz = (ρp φ g cosθ − ∂P/∂T dT/dz)/(∂P/∂φ).

Boundary conditions (docs/model-notes.md "Conduction"):
- free surface (z = 0): p = 0 and q = 0 (no energy crosses it: Jenkins 2007, Jenkins & Berzi 2010);
- bumpy base (z = h): no slip (as `reference.py`), so the slip work s v of the Jenkins–Richman
  condition q = s v − D vanishes and the base only dissipates:
  q(0) = −D, D = (2/π)^½ (1 − e_b) p T^½ (the collisional dissipation at a wall of restitution e_b,
  Jenkins 1992, J. Appl. Mech. 59, 120, frictionless part; e_b = ε by default: base spheres of the
  flow's material).

Solution by shooting from the free surface: for a surface temperature T_s the surface conditions fix
the whole trajectory in z, and every depth z at which q + D = 0 is a layer of that depth in steady
flow. A trajectory ends where the base reaches φc (the contact network spans the layer: no
collisional flow below) or T → 0. h_stop(θ) is the least such depth over all T_s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ....model import CompliantSpheres
from ....model.conductivity import (
    DEFAULT_CONDUCTIVITY,
    conduction_length,
    conductivity,
    conductivity_coefficient,
)
from ....model.correlation_length import correlation_bracket, correlation_factor, correlation_length
from ....model.errors import out_of_range
from ....model.network_onset import network_compaction
from ....model.radial_distribution import radial_distribution, radial_distribution_prime
from ....model.stresses import (
    SQRT_PI,
    collisional_stresses,
    dissipation_rate,
    jammed_stresses,
    network_stresses,
)
from .reference import ChuteProfile

WALL_DISSIPATION = math.sqrt(2.0 / math.pi)  # D = (2/π)^½ (1 − e_b) p T^½ (Jenkins 1992)
SURFACE_PHI = 1e-4  # φ where the shooting starts, on the surface's asymptote φ ∝ z
TEMPERATURE_RANGE = (1e-7, 1e2)  # T_s/(g σ) scanned for h_stop
MAX_DEPTH = 60.0  # deepest layer (in σ) a trajectory is followed to
STEP = 0.02  # largest RK4 step in z/σ (λ ≈ 1–2 σ: a relative error ~ (step/λ)⁴)
CHANGE_PER_STEP = 0.05  # largest relative change of φ, φc − φ and T in one step
MIN_STEP = 1e-9  # in z/σ
JAM_TOLERANCE = 1e-6  # a trajectory within this of φc has jammed
MAX_STEPS_PER_SIGMA = 400  # a cap on the steps per σ of depth


@dataclass(frozen=True)
class TemperatureState:
    """The model's fluxes and rates at given (φ, T, u') (SI), and ∂p/∂φ, ∂p/∂T at fixed u'."""

    p: np.ndarray
    s: np.ndarray
    production: np.ndarray  # s_coll u' (the elastic stresses do no work)
    p_collisional: np.ndarray  # p_coll (its work −p_coll ∇·u is the rest of the production)
    Gamma: np.ndarray
    kappa: np.ndarray
    L: np.ndarray
    frequency: np.ndarray
    p_phi: np.ndarray
    p_T: np.ndarray
    jammed: np.ndarray


@dataclass(frozen=True)
class ConductionProfile(ChuteProfile):
    """ChuteProfile of the conduction solution, with its flux, rates and surface temperature."""

    q: np.ndarray | None = None  # upward flux of fluctuation energy (W/m²)
    kappa: np.ndarray | None = None  # κ (kg/(m s))
    production: np.ndarray | None = None  # s_coll u' (W/m³)
    Gamma: np.ndarray | None = None  # Γ (W/m³)
    surface_temperature: float = 0.0  # T_s (m²/s²)


def evaluate_at_temperature(
    model: CompliantSpheres,
    phi: np.ndarray | float,
    T: np.ndarray | float,
    shear_rate: np.ndarray | float,
    conductivity_model: str = DEFAULT_CONDUCTIVITY,
) -> TemperatureState:
    """p, s, s_coll u', Γ, κ, L, f at a GIVEN T (no local T solve), with the model's own closures."""
    phi, T, rate = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (phi, T, shear_rate)))
    bad = ~((phi >= 0.0) & (phi < 1.0))
    if bad.any():
        raise out_of_range("phi", float(phi[bad].flat[0]), "0 <= phi < 1")
    bad = ~((T >= 0.0) & (T < math.inf))
    if bad.any():
        raise out_of_range("T", float(T[bad].flat[0]), "finite and >= 0")
    fx, lim, cl, sigma = model.effects, model.limiters, model.closures, model.material.sigma
    x = np.sqrt(T)
    # the same B, F, L as CompliantSpheres.evaluate (MODEL.md "Correlation length")
    bracket = correlation_bracket(
        phi,
        model.epsilon,
        fx.correlation,
        lim.rcp_gap,
        cl.correlation,
        cl.constants,
        model.phic,
        model.softening_per_shear_rate * rate,
    )
    factor = correlation_factor(model.temperature_coefficient, bracket)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(x > 0.0, sigma * rate / x, 1.0 / np.sqrt(model.temperature_coefficient * bracket))
    length = correlation_length(sigma, factor, ratio) if fx.correlation else np.full_like(x, sigma)
    jammed = (phi >= model.phic) & fx.compliance
    inadmissible = (phi >= model.phic) & ~fx.compliance  # rigid spheres at φc: outside the theory
    phi_safe = np.where(jammed | inadmissible, 0.0, phi)
    g0 = radial_distribution(phi_safe, model.phic, cl.radial, model.radial_constants)
    g0_prime = radial_distribution_prime(phi_safe, model.phic, cl.radial, model.radial_constants)
    out = collisional_stresses(model.stress, phi, rate, x, g0, g0_prime)
    tau = model.contact_duration
    omega = 24.0 * x * phi * g0 / (SQRT_PI * sigma)
    pressure_scale = model.stress.rho_p * (1.0 + model.epsilon) * SQRT_PI / 12.0 * sigma
    with np.errstate(divide="ignore", invalid="ignore"):
        # ∂p/∂T at fixed φ: p = ρp φ a σ x f(ω), ω ∝ x, so ∂p/∂x = ρp φ a σ f [1 + 1/(1 + ωτc)]
        p_T = pressure_scale * phi * out.collision_frequency * (1.0 + 1.0 / (1.0 + omega * tau)) / (2.0 * x)
    if np.any(jammed):
        jam = jammed_stresses(model.stress, phi, rate, x)
        for name in ("p", "s", "collision_frequency", "p_prime"):
            setattr(out, name, np.where(jammed, getattr(jam, name), getattr(out, name)))
        with np.errstate(divide="ignore"):
            p_T = np.where(jammed, pressure_scale * model.phic / (tau * 2.0 * x), p_T)
    production = out.s * rate  # the collisional s, before the network's (which does no work)
    p_collisional = out.p
    compaction = network_compaction(phi - model.phic, jammed, cl.onset, cl.constants.network_onset_width)
    out = network_stresses(model.stress, out, phi, rate, x, ratio, compaction, model.network_ratio)
    phi_share = np.where(jammed, model.phic, phi)
    gamma = dissipation_rate(model.stress, phi_share, length, T, out.collision_frequency)
    m = conductivity_coefficient(model.material.e, conductivity_model)
    kappa = conductivity(m, model.material.rho_p, sigma, phi_share, out.collision_frequency)

    any_inadmissible = bool(inadmissible.any())

    def admissible(values: np.ndarray) -> np.ndarray:
        """NaN where rigid spheres reach φc."""
        return np.where(inadmissible, np.nan, values) if any_inadmissible else values

    return TemperatureState(
        p=admissible(out.p),
        s=admissible(out.s),
        production=admissible(production),
        p_collisional=admissible(p_collisional),
        Gamma=admissible(gamma),
        kappa=admissible(kappa),
        L=admissible(length),
        frequency=admissible(out.collision_frequency),
        p_phi=admissible(out.p_prime),
        p_T=admissible(p_T),
        jammed=jammed,
    )


def check_angle(model: CompliantSpheres, theta: float) -> float:
    """r = σu'/T^½ = tanθ/c_η of a steady layer at θ (radians), or the ValueError naming θ's range."""
    densest = 0.64 - 2.0 * model.limiters.rcp_gap
    if model.network_ratio is not None:  # the network's own μ_el above φc: the range ends below φc
        densest = min(densest, model.phic * (1.0 - 1e-12))
    low, high = (float(model.evaluate(phi, 1.0).ratio) for phi in (densest, 0.49))
    if not (isinstance(theta, int | float) and math.isfinite(theta) and low < math.tan(theta) < high):
        raise out_of_range(
            "theta",
            theta,
            f"{math.atan(low):.6g} < theta < {math.atan(high):.6g} radians "
            "(s/p of the model between phi = 0.64 and 0.49: steady flow)",
        )
    return math.tan(theta) / model.stress.stress_ratio_factor


def local_volume_fraction(model: CompliantSpheres, theta: float) -> float:
    """φ where production = dissipation at r = tanθ/c_η (κ's term dropped): the local model's φ*."""
    ratio = check_angle(model, theta)

    def net(phi: float) -> float:
        """(s_coll u' − Γ)/(s_coll u') at T = 1, u' = r/σ (f and T cancel)."""
        state = evaluate_at_temperature(model, phi, 1.0, ratio / model.material.sigma)
        return float((state.production - state.Gamma) / state.production)

    top = 0.64 - 2.0 * model.limiters.rcp_gap  # as reference.steady_volume_fraction's bracket
    if not model.effects.compliance:
        top = min(top, model.phic - 2.0 * model.limiters.phic_gap)
    return brentq(net, 0.49, top, xtol=1e-15, rtol=1e-15, maxiter=500)


def _check_inputs(model: CompliantSpheres, depth: float | None, g: float, base_restitution: float | None):
    """ValueErrors naming depth, g or base_restitution and their ranges; returns e_b."""
    if depth is not None and not (math.isfinite(depth) and depth > 0.0):
        raise out_of_range("depth", depth, "> 0 (m)")
    if not (math.isfinite(g) and g > 0.0):
        raise out_of_range("g", g, "> 0 (m/s^2)")
    # A trajectory ends where φ reaches φc, so the network's own ratio μ_el (which makes s/p depend on
    # u' above φc) never enters with the sharp onset: below φc s/p = c_η σu'/T^½ in every closure set
    if model.network_ratio is not None and model.closures.onset != "sharp":
        raise out_of_range(
            "model.network",
            model.closures.network,
            "kinetic, or any network with the sharp onset (a smooth onset puts μ_el p_el below φc)",
        )
    e_b = model.epsilon if base_restitution is None else base_restitution
    if not (math.isfinite(e_b) and -1.0 < e_b <= 1.0):
        raise out_of_range("base_restitution", base_restitution, "-1 < base_restitution <= 1")
    return e_b


@dataclass(frozen=True)
class _Chute:
    """One (model, θ, g, e_b); the shooting's variables are z/σ, T/(gσ) and q/(ρp(gσ)^{3/2})."""

    model: CompliantSpheres
    theta: float
    g: float
    base_restitution: float
    conductivity_model: str

    @property
    def ratio(self) -> float:
        """r = tanθ/c_η."""
        return math.tan(self.theta) / self.model.stress.stress_ratio_factor

    @property
    def flux_scale(self) -> float:
        """ρp (g σ)^{3/2}, the unit of q."""
        return self.model.material.rho_p * (self.g * self.model.material.sigma) ** 1.5

    @property
    def jam_limit(self) -> float:
        """φ where a trajectory ends: φc (rigid spheres: φc − phic_gap, where the model stops)."""
        gap = 0.0 if self.model.effects.compliance else self.model.limiters.phic_gap
        return self.model.phic - gap

    def state(self, phi, tau) -> TemperatureState:
        """The model at (φ, T = τ g σ, u' = r T^½/σ)."""
        sigma = self.model.material.sigma
        T = np.asarray(tau) * self.g * sigma
        return evaluate_at_temperature(
            self.model, phi, T, self.ratio * np.sqrt(T) / sigma, self.conductivity_model
        )

    def base_miss(self, phi, tau, flux) -> np.ndarray:
        """(q + D)/(ρp(gσ)^{3/2}), D = (2/π)^½ (1 − e_b) p T^½: zero where the base's condition holds."""
        T = np.asarray(tau) * self.g * self.model.material.sigma
        p = self.state(phi, tau).p
        return flux + WALL_DISSIPATION * (1.0 - self.base_restitution) * p * np.sqrt(T) / self.flux_scale

    def rhs(self, y: np.ndarray) -> np.ndarray:
        """d(φ, τ, Q)/dζ downward, per column: the weight, q = κ dT/dz and dq/dz = Γ − s_coll u'."""
        phi, tau, flux = y
        sigma, g = self.model.material.sigma, self.g
        st = self.state(np.clip(phi, 0.0, self.jam_limit), np.maximum(tau, 1e-300))
        rho = self.model.material.rho_p
        with np.errstate(divide="ignore", invalid="ignore"):  # φ = 0: a column that has ended (frozen)
            dT_dz = flux * self.flux_scale / st.kappa
            dphi_dz = (rho * phi * g * math.cos(self.theta) - st.p_T * dT_dz) / st.p_phi
        dq_dz = st.Gamma - st.production
        return np.array([sigma * dphi_dz, dT_dz / g, sigma * dq_dz / self.flux_scale])

    def start(self, tau_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """ζ0 and (φ, τ, Q) on the surface's asymptote: p ≈ c φ², φ = ρp g cosθ z/(2c), q = O(z³)."""
        tau_s = np.asarray(tau_s, dtype=float)
        c = self.state(SURFACE_PHI, tau_s).p / SURFACE_PHI**2
        slope = self.model.material.rho_p * self.g * math.cos(self.theta) / (2.0 * c)  # dφ/dz
        y0 = np.array([np.full_like(tau_s, SURFACE_PHI), tau_s, np.zeros_like(tau_s)])
        return SURFACE_PHI / slope / self.model.material.sigma, y0

    def shoot(self, tau_s, max_depth: float = MAX_DEPTH, step: float = STEP) -> Trajectories:
        """Trajectories from the surface at T_s = τ_s g σ (one per entry) down to max_depth σ (RK4).

        Each column starts at its own ζ0 (the surface asymptote) and takes its own steps (at most
        `step`); it ends (is frozen) where φ reaches φc ("jam"), T → 0 ("cold"), or where it runs
        away into a hot dilute layer, φ back below the surface's value or T > 1e8 g σ ("dilute").
        """
        tau_s = np.atleast_1d(np.asarray(tau_s, dtype=float))
        zeta0, y = self.start(tau_s)
        count = math.ceil(MAX_STEPS_PER_SIGMA * max_depth)
        zetas, rows = [zeta0.copy()], [y.copy()]
        alive = np.ones(tau_s.size, dtype=bool)
        ended = np.full(tau_s.size, "depth", dtype=object)
        z = zeta0.copy()
        for _ in range(count):
            # classical RK4 on every column, each with its own step: at most `step`, and at most a
            # CHANGE_PER_STEP relative change of φ (of φc − φ towards φc) and of T, so that the
            # surface's thin dilute skin (its thickness ∝ T_s) is resolved; ended columns stay put
            k1 = self.rhs(y)
            with np.errstate(divide="ignore", invalid="ignore"):
                room = np.minimum(np.maximum(y[0], 1e-3), self.jam_limit - y[0])
                h = np.minimum(step, CHANGE_PER_STEP * room / np.abs(k1[0]))
                h = np.minimum(h, CHANGE_PER_STEP * y[1] / np.abs(k1[1]))
            h = np.where(np.isfinite(h), np.maximum(h, MIN_STEP), MIN_STEP)
            h = np.minimum(h, np.maximum(max_depth - z, 0.0))
            k2 = self.rhs(y + 0.5 * h * k1)
            k3 = self.rhs(y + 0.5 * h * k2)
            k4 = self.rhs(y + h * k3)
            trial = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            jam = trial[0] >= self.jam_limit - JAM_TOLERANCE
            cold = trial[1] <= 1e-12
            dilute = ~np.isfinite(trial).all(axis=0) | (trial[0] < 0.5 * SURFACE_PHI) | (trial[1] > 1e8)
            stop = alive & (jam | cold | dilute)
            ended[stop & jam] = "jam"
            ended[stop & ~jam & cold] = "cold"
            ended[stop & ~jam & ~cold] = "dilute"
            alive &= ~stop & (z + h < max_depth)
            y = np.where(alive, trial, y)
            z = np.where(alive, z + h, z)
            zetas.append(z.copy())
            rows.append(y.copy())
            if not alive.any():
                break
        zeta, states = np.array(zetas), np.array(rows)
        return Trajectories(self, tau_s, zeta, states, ended)


@dataclass(frozen=True)
class Trajectories:
    """Shooting results: ζ[k, j], states[k, (φ, τ, Q), j] of surface temperature τ_s[j], how each ended."""

    chute: _Chute
    tau_s: np.ndarray
    zeta: np.ndarray
    states: np.ndarray
    ended: np.ndarray

    def depths(self) -> list[np.ndarray]:
        """Per trajectory, every depth (σ) where q + D = 0 (linear interpolation): a steady layer."""
        miss = self.chute.base_miss(self.states[:, 0], self.states[:, 1], self.states[:, 2])
        found = []
        for j in range(self.tau_s.size):
            b, z = miss[:, j], self.zeta[:, j]
            moving = np.concatenate([[True], np.diff(z) > 0.0])
            b, z = b[moving], z[moving]
            k = np.nonzero((np.sign(b[1:]) * np.sign(b[:-1]) < 0.0) & (z[:-1] > z[0]))[0]
            found.append(z[k] - b[k] * (z[k + 1] - z[k]) / (b[k + 1] - b[k]))
        return found

    def first_depths(self) -> np.ndarray:
        """The shallowest layer of each trajectory (σ); +inf where it has none."""
        return np.array([d[0] if d.size else math.inf for d in self.depths()])


def _chute(model, theta, g, base_restitution, conductivity_model) -> _Chute:
    """Validated inputs as a _Chute."""
    check_angle(model, theta)
    e_b = _check_inputs(model, None, g, base_restitution)
    return _Chute(model, float(theta), float(g), float(e_b), conductivity_model)


def _zoom_minimum(chute: _Chute, lo: float, hi: float, samples: int, rounds: int, max_depth: float):
    """(log10 τ_s, depth) of the least first depth on [lo, hi], by rounds of finer grids around it."""
    best = (math.nan, math.inf)
    for _ in range(rounds):
        logs = np.linspace(lo, hi, samples)
        depths = chute.shoot(10.0**logs, max_depth).first_depths()
        if not np.any(np.isfinite(depths)):
            return best
        k = int(np.argmin(depths))
        if depths[k] < best[1]:
            best = (float(logs[k]), float(depths[k]))
        lo, hi = logs[max(k - 1, 0)], logs[min(k + 1, samples - 1)]
    return best


def h_stop(
    model: CompliantSpheres,
    theta: float,
    g: float = 9.81,
    base_restitution: float | None = None,
    conductivity_model: str = DEFAULT_CONDUCTIVITY,
    samples: int = 25,
    max_depth: float = MAX_DEPTH,
    rounds: int = 4,
) -> float:
    """The thinnest layer (m) in steady flow at θ (radians): the least depth over all T_s.

    `samples` surface temperatures log-spaced over TEMPERATURE_RANGE, then `rounds` − 1 finer grids
    around the least depth found; layers deeper than max_depth σ are not followed.
    """
    chute = _chute(model, theta, g, base_restitution, conductivity_model)
    if not (isinstance(samples, int) and samples >= 5):
        raise out_of_range("samples", samples, "an integer >= 5")
    if not (isinstance(rounds, int) and rounds >= 1):
        raise out_of_range("rounds", rounds, "an integer >= 1")
    if not (math.isfinite(max_depth) and max_depth > 0.0):
        raise out_of_range("max_depth", max_depth, "> 0 (in sigma)")
    lo, hi = np.log10(TEMPERATURE_RANGE)
    _, depth = _zoom_minimum(chute, lo, hi, samples, rounds, max_depth)
    if not math.isfinite(depth):
        raise ValueError(f"theta = {theta!r}: no steady flowing layer thinner than {max_depth} sigma")
    return depth * model.material.sigma


def surface_temperatures(chute: _Chute, depth_sigma: float, samples: int = 17) -> list[float]:
    """Every T_s/(gσ) whose trajectory's shallowest layer has the given depth (σ), hottest last."""
    limit = depth_sigma + 2.0

    def miss(logs: np.ndarray) -> np.ndarray:
        """Shallowest depth minus the wanted one; none: −1e6 if the trajectory jammed, else +1e6."""
        run = chute.shoot(10.0 ** np.atleast_1d(logs), limit)
        depths = run.first_depths()
        none = np.where(run.ended == "jam", -1e6, 1e6)
        return np.where(np.isfinite(depths), depths - depth_sigma, none)

    logs = np.linspace(*np.log10(TEMPERATURE_RANGE), samples)
    values = miss(logs)
    roots = []
    # a change of sign next to a jammed trajectory (−1e6) is the edge of the branch, not a layer
    change = (values[:-1] * values[1:] < 0.0) & (np.minimum(values[:-1], values[1:]) > -1e5)
    for k in np.nonzero(change)[0]:
        root = brentq(lambda t: float(miss(t)[0]), logs[k], logs[k + 1], xtol=1e-12, rtol=1e-14)
        if abs(float(miss(root)[0])) < 1e-6 * max(depth_sigma, 1.0):  # not the edge of a jam
            roots.append(float(10.0**root))
    return sorted(roots)


class NoSteadyFlowError(ValueError):
    """The layer has no steady flowing solution (below h_stop): it comes to rest."""


def layer_at_rest(model: CompliantSpheres, theta: float, depth: float, g: float = 9.81, points: int = 401):
    """The steady state of a layer below h_stop: at rest (u = T = 0), its weight on the contact network,
    φ = φc + p/((π/8) E) with p = ρp φc g cosθ (h − y) (to first order in p/E), s = p tanθ.

    The check compares φ, u and T with it, not p: a static packed bed's p in the CFD is not its weight
    yet (issue 32: the solver's δφ times (π/8) E; here 24 Pa for a weight of 13 Pa)."""
    y = np.linspace(0.0, depth, points)
    pressure = model.material.rho_p * model.phic * g * math.cos(theta) * (depth - y)
    modulus = model.youngs_modulus
    phi = model.phic + (pressure / (math.pi / 8.0 * modulus) if modulus else 0.0 * y)
    zero = np.zeros_like(y)
    return ChuteProfile(
        y=y,
        phi=phi,
        shear_rate=zero,
        u=zero,
        T=zero,
        p=pressure,
        s=pressure * math.tan(theta),
        depth=depth,
        theta=theta,
        quantities=("phi", "u", "T"),
    )


def conduction_chute_profile(
    model: CompliantSpheres,
    theta: float,
    depth: float,
    g: float = 9.81,
    base_restitution: float | None = None,
    conductivity_model: str = DEFAULT_CONDUCTIVITY,
    samples: int = 17,
) -> ConductionProfile:
    """The steady layer of the given depth (m) with conduction (θ in radians); the hottest if several.

    Heights run from the base (y = 0) to the free surface (y = depth) on the shooting's grid (STEP σ);
    `samples` surface temperatures over TEMPERATURE_RANGE bracket the layers of that depth.
    """
    e_b = _check_inputs(model, depth, g, base_restitution)
    if not (isinstance(samples, int) and samples >= 5):
        raise out_of_range("samples", samples, "an integer >= 5")
    chute = _Chute(model, float(theta), float(g), float(e_b), conductivity_model)
    check_angle(model, theta)
    sigma = model.material.sigma
    roots = surface_temperatures(chute, depth / sigma, samples)
    if not roots:
        raise NoSteadyFlowError(
            f"depth = {depth!r} m has no steady flowing solution at theta = {theta!r} "
            f"(thinner than h_stop, or deeper than the shooting follows): the layer stops"
        )
    tau_s = max(roots)  # the most agitated layer: the branch continued from thick layers
    run = chute.shoot(tau_s, depth / sigma + 2.0)
    base = float(run.depths()[0][0])
    zeta, states = run.zeta[:, 0], run.states[:, :, 0]
    keep = np.concatenate([[True], np.diff(zeta) > 0.0]) & (zeta < base)
    zeta, states = zeta[keep], states[keep]
    # the base point by linear interpolation, as the crossing was found; the surface point φ = 0, q = 0
    k = zeta.size - 1
    share = (base - zeta[k]) / (run.zeta[k + 1, 0] - zeta[k])
    at_base = states[k] + share * (run.states[k + 1, :, 0] - states[k])
    zeta = np.concatenate([[0.0], zeta, [base]])
    states = np.concatenate([[[0.0, tau_s, 0.0]], states, [at_base]])
    phi, tau, flux = states.T
    st = chute.state(phi, tau)
    T = tau * g * sigma
    rate = chute.ratio * np.sqrt(T) / sigma
    y = (base - zeta[::-1]) * sigma  # from the base up
    rate_up = rate[::-1]
    u = np.concatenate([[0.0], np.cumsum(0.5 * (rate_up[1:] + rate_up[:-1]) * np.diff(y))])
    return ConductionProfile(
        y=y,
        phi=phi[::-1],
        shear_rate=rate_up,
        u=u,
        T=T[::-1],
        p=st.p[::-1],
        s=st.s[::-1],
        depth=base * sigma,
        theta=float(theta),
        q=(flux * chute.flux_scale)[::-1],
        kappa=st.kappa[::-1],
        production=st.production[::-1],
        Gamma=st.Gamma[::-1],
        surface_temperature=tau_s * g * sigma,
    )


def depth_averaged_velocity(profile: ChuteProfile) -> float:
    """ū = (1/h) ∫ u dy (trapezoidal)."""
    return float(np.trapezoid(profile.u, profile.y) / profile.depth)


def froude_number(profile: ChuteProfile, g: float = 9.81) -> float:
    """ū/√(g h), the flow rule's left side."""
    return depth_averaged_velocity(profile) / math.sqrt(g * profile.depth)


def local_conduction_length(
    model: CompliantSpheres, theta: float, conductivity_model: str = DEFAULT_CONDUCTIVITY
) -> float:
    """λ = (M σ L/(3(1−ε²)))^½ of the local steady state at θ (m), L = B(φ*) σ."""
    phi = local_volume_fraction(model, theta)
    state = model.evaluate(phi, 1.0)
    m = conductivity_coefficient(model.material.e, conductivity_model)
    return float(conduction_length(m, model.epsilon, model.material.sigma, state.L))
