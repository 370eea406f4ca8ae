"""The scene schema: the sections every scene has, their validation, and the Scene itself.

Every key is known (an unknown one is an error naming it) and every value is checked before any
case is written. The [flow] section is the scene kind's (scenes/kinds/); load.py puts them together.
"""

from __future__ import annotations

import ipaddress
import math
import re
from dataclasses import dataclass, field, fields, replace
from typing import Any

from ..model import (
    Closures,
    CompliantSpheres,
    Limiters,
    Material,
    SolveControls,
)
from ..model.planner import PlanSpec
from ..model.presets import PRESETS
from .rheologies import DEFAULT_RHEOLOGY, rheology


@dataclass(frozen=True)
class Fluid:
    """The interstitial fluid: air as a perfect gas (1e5 Pa, 300 K: ρ ≈ 1.16 kg/m³), or, with
    `density`, a liquid (OpenFOAM's perfectFluid, ρ = ρ0 + p/(R T)).

    A compressible fluid is what makes twoPhaseEulerFoam's pressure equation regular in a
    closed box: its pEqn sets no reference level, the fluid's ψ ∂p/∂t term does (a rhoConst
    air makes the closed box's pressure diverge, measured; docs/hard-cases.md section 5a).
    """

    mu: float | None = None  # dynamic viscosity, Pa s; default: air's 1.84e-5 (a liquid must give it)
    molecular_weight: float = 28.9  # kg/kmol (the gas's; a liquid's does not enter its density)
    # The density of a liquid at the cases' 1e5 Pa and 300 K, kg/m³; None: the perfect gas above
    density: float | None = None
    # The fluid's energy variable; None: "sensibleEnthalpy". twoPhaseEulerFoam v1912 writes phase
    # 2's pressure work in the internal-energy form with p ∂α1/∂t for p ∂α2/∂t (EEqns.H, E2Eqn):
    # with Debian's examples' "sensibleInternalEnergy" the air heats by 20–30 K where α changes fast
    # (docs/hard-cases.md section 5a); the enthalpy form's −α2 ∂p/∂t is right.
    energy: str | None = None

    @property
    def phase(self) -> str:
        """The fluid phase's name in the case (its fields are alpha.<phase>, U.<phase>, ...)."""
        return "air" if self.density is None else "liquid"

    @property
    def viscosity(self) -> float:
        """μ [Pa s]: the scene's, else air's."""
        return AIR_VISCOSITY if self.mu is None else self.mu

    @property
    def heat_capacity(self) -> float:
        """Cp [J/(kg K)]: air's or water's (the runs are isothermal; it sets only the energy scale)."""
        return 1007.0 if self.density is None else 4195.0


AIR_VISCOSITY = 1.84e-5  # Pa s, at 300 K


@dataclass(frozen=True)
class Mesh:
    """Cells across the gap and along the (periodic) flow direction."""

    cells_across: int = 20
    cells_along: int = 4


@dataclass(frozen=True)
class Numerics:
    """Time step, end time and output of the run."""

    delta_t: float = 1e-4  # s
    # When set, loading caps delta_t at elastic_courant × Δx/c, the time the contact network's
    # elastic wave c = ((π/8) E/ρp)^½ takes to cross the smallest cell (model/stiffness.py)
    elastic_courant: float | None = None
    # PIMPLE outer correctors per time step, the particle model (T, p, pPrime, ν) re-evaluated in each
    # (OpenFOAM's turbOnFinalIterOnly false), so that the particle pressure the α equation diffuses
    # with is that of the step's own α, not the last step's. None: twoPhaseEulerFoam's usual 3 outer
    # correctors with the model corrected after the last only. Stiff grains in packed beds need it
    # (docs/hard-cases.md section 5: glass at its own E, Δt = 315 elastic crossing times).
    outer_correctors: int | None = None
    end_time: float = 0.01  # s
    write_interval: float | None = None  # s; default: end_time
    # When set, an adaptive time step (OpenFOAM's adjustTimeStep yes; maxCo): twoPhaseEulerFoam keeps
    # the larger of the mixture's and the relative velocity's Courant numbers at most max_courant,
    # delta_t is the first step, and written times stay exact (writeControl adjustableRunTime)
    max_courant: float | None = None
    # The adaptive step's cap (maxDeltaT), s; None: delta_t, so that by default the step only shrinks
    # below the one the scene would run at fixed. A larger cap is the user's, measured: at a collapse's
    # release nothing moves yet and the step would grow unchecked (docs/hard-cases.md section 6)
    max_delta_t: float | None = None
    # OpenFOAM's maxAlphaCo: refused by name, twoPhaseEulerFoam v1912 reads no α Courant number
    max_alpha_courant: float | None = None
    # Where twoPhaseEulerFoam balances the phases' momentum: "cell" (its pU; unset means it) or "face"
    # (PIMPLE faceMomentum yes, its pUf). In the cell form the face coefficient of the particle
    # pressure is interpolate(rAU × pPrime) while gravity's is interpolate(α rAU); where the viscosity
    # cap or the slope jumps between two cells (a jammed bed's top) they differ, and a bed at rest holds
    # 1.6–2.6 times its weight. The face form takes one rAU per face for both: the plug under a sheared
    # liquid at the planner's E carries its weight to 2–3 %. Not the default: it changes a collapse's
    # run-out by −4.6 %, a chute's T by 1 % and a silo's W by −28 % (docs/hard-cases.md section 8)
    momentum: str | None = None

    @property
    def adaptive(self) -> bool:
        """Whether the run adjusts its time step (max_courant given)."""
        return self.max_courant is not None

    @property
    def largest_step(self) -> float:
        """The adaptive step's cap, s: max_delta_t, else delta_t."""
        return self.max_delta_t if self.max_delta_t is not None else self.delta_t


@dataclass(frozen=True)
class Parallel:
    """MPI ranks (1: serial), how the mesh is split among them, and, across hosts, where they run."""

    ranks: int = 1
    # decomposePar's method, unset: simple, the split n = (nx ny nz) of the mesh with the fewest faces
    # between ranks. Debian's v1912 has scotch, metis and kahip only as stubs (its libscotchDecomp.so is
    # the dummy that stops decomposePar), so only the geometric methods built into OpenFOAM are offered
    method: str | None = None
    # the hosts the ranks run on, host[:slots] comma-separated, e.g. "nodeA:1,nodeB:1" (mpirun --host)
    hosts: str | None = None
    hostfile: str | None = None  # an OpenMPI hostfile, its absolute path (mpirun --hostfile)
    # how mpirun starts the ranks on other hosts: unset or "ssh", OpenMPI's own (ssh); "netns": the hosts
    # are Linux network namespaces of this machine (tools/netns-launch; the multi-host test)
    agent: str | None = None
    # the networks the ranks' and daemons' TCP traffic takes (OpenMPI's btl_tcp_if_include and
    # oob_tcp_if_include, with the TCP transport only): subnets such as "10.77.0.0/24" or interface names,
    # comma-separated; unset: OpenMPI chooses its transport and networks
    network: str | None = None

    @property
    def decomposition(self) -> str:
        """The decomposePar method: the scene's, else simple."""
        return self.method or "simple"


DECOMPOSITIONS = ("simple", "hierarchical")
AGENTS = ("ssh", "netns")
HOST_ENTRY = re.compile(r"^([A-Za-z0-9][A-Za-z0-9_.-]{0,62})(?::([0-9]{1,4}))?$")
INTERFACE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.@-]{0,14}$")  # Linux: at most 15 characters


def host_slots(hosts: str) -> list[tuple[str, int]]:
    """The (host, slots) of a host list "a:1,b:2" (slots 1 where not given, as mpirun counts them)."""
    entries = []
    for entry in hosts.split(","):
        match = HOST_ENTRY.match(entry.strip())
        if match is None or (match.group(2) is not None and int(match.group(2)) < 1):
            raise ValueError(
                f"parallel.hosts = {hosts!r} is out of range at {entry.strip()!r}; admissible: host[:slots], "
                "comma-separated (a host name of letters, digits, _ . -; slots an integer >= 1)"
            )
        entries.append((match.group(1), int(match.group(2) or 1)))
    return entries


def check_network(network: str) -> None:
    """parallel.network: subnets (CIDR) or interface names, comma-separated."""
    for item in network.split(","):
        item = item.strip()
        try:
            ipaddress.ip_network(item, strict=False)
            continue
        except ValueError:
            pass
        if not INTERFACE.match(item) or item.replace(".", "").isdigit():
            raise ValueError(
                f"parallel.network = {network!r} is out of range at {item!r}; admissible: subnets such as "
                "10.77.0.0/24 or interface names (<= 15 characters), comma-separated"
            )


def check_parallel(parallel: Parallel, mesh: Mesh) -> None:
    """The ranks, the decomposition method and, across hosts, the host list or hostfile, agent, network."""
    if not 1 <= parallel.ranks <= mesh.cells_across:
        raise ValueError(f"parallel.ranks = {parallel.ranks} is out of range; admissible: 1..cells_across")
    if parallel.method is not None and parallel.method not in DECOMPOSITIONS:
        raise ValueError(
            f"parallel.method = {parallel.method!r} is out of range; admissible: {', '.join(DECOMPOSITIONS)} "
            "(Debian's OpenFOAM v1912 has scotch, metis and kahip only as stubs)"
        )
    if parallel.hosts is not None and parallel.hostfile is not None:
        raise ValueError("parallel.hosts and parallel.hostfile exclude each other; admissible: one of them")
    across = parallel.hosts is not None or parallel.hostfile is not None
    if across and parallel.ranks < 2:
        raise ValueError(
            f"parallel.ranks = {parallel.ranks} is out of range with parallel.hosts or hostfile; "
            "admissible: 2..cells_across"
        )
    if parallel.hosts is not None:
        slots = sum(count for _, count in host_slots(parallel.hosts))
        if slots < parallel.ranks:
            raise ValueError(
                f"parallel.hosts = {parallel.hosts!r} is out of range: {slots} slot(s) for parallel.ranks = "
                f"{parallel.ranks}; admissible: at least as many slots as ranks"
            )
    # absolute, as mpirun runs in the case folder; whether it exists is the run's question (run.py), so
    # that a case's scene.toml still loads (`check`) where the cluster's hostfile is not
    if parallel.hostfile is not None and not parallel.hostfile.startswith("/"):
        raise ValueError(
            f"parallel.hostfile = {parallel.hostfile!r} is out of range; admissible: an absolute path "
            "(mpirun reads it from the case folder)"
        )
    for key in ("agent", "network"):
        if getattr(parallel, key) is not None and not across:
            raise ValueError(
                f"parallel.{key} = {getattr(parallel, key)!r} needs parallel.hosts or parallel.hostfile; "
                "admissible: unset for ranks on this machine"
            )
    if parallel.agent is not None and parallel.agent not in AGENTS:
        raise ValueError(
            f"parallel.agent = {parallel.agent!r} is out of range; admissible: {', '.join(AGENTS)}"
        )
    if parallel.network is not None:
        check_network(parallel.network)


STIFFNESS_CHOICES = ("material", "plan", "planned")
GAS_ENERGIES = ("sensibleEnthalpy", "sensibleInternalEnergy")  # the first is the default
PRESSURE_FLUXES = ("tangent", "secant")


@dataclass(frozen=True)
class ModelOptions:
    """Effects, closures, limiters and T-solve controls of the particle model."""

    effects: str = "all"
    closures: str = ""  # a preset (model/presets.py): "" = default (MODEL.md's closures), or calibrated
    radial: str = ""  # each family: "" = the preset's closure, else a name of its table
    restitution: str = ""
    correlation: str = ""
    critical: str = ""
    network: str = ""
    onset: str = ""
    nu_max: float = 1e3
    rcp_gap: float = 1e-4
    phic_gap: float = 1e-3
    tolerance: float = 1e-14
    max_iterations: int = 100
    full_pressure_gradient: str = "off"  # "on": the model adds grad(p) - pPrime grad(alpha)
    # "secant": the solver's particle-pressure flux uses the slope of p across each face, not pPrime
    # (compliantSpheresModel::correctFluxSlope; what a jammed free surface needs)
    pressure_flux: str = "secant"
    # "material": run at the material's E; "plan": at the softest E within [plan]'s tolerance
    # (model/stiffness.py), which loading turns into "planned" with the material's E kept here:
    stiffness: str = "material"
    material_youngs_modulus: float | None = None  # Pa, the grains' own E when stiffness is planned
    # The particle rheology (scenes/rheologies.py): "compliantSpheres" or "muI", whose constants follow
    # (Lagrée, Staron & Popinet 2011's by default; its pressure is the contact network's, its ν cap nu_max)
    rheology: str = DEFAULT_RHEOLOGY
    mu_s: float = 0.32  # μs, the static friction coefficient (muI)
    delta_mu: float = 0.28  # Δμ = μ(∞) − μs (muI)
    i0: float = 0.4  # I0 (muI)
    shear_rate_small: float = 0.0  # 1/s, added to u' in ν's denominator (muI; SedFOAM's Dsmall)
    nu_min: float = 0.0  # m²/s, the floor on ν wherever there are grains (muI; Lagrée et al.'s η_min/ρ)

    def __post_init__(self) -> None:
        """The switches checked here (the rest by the reference model)."""
        if self.closures and self.closures not in PRESETS:
            raise ValueError(
                f"model.closures = {self.closures!r} is out of range; admissible: " + " or ".join(PRESETS)
            )
        # radial and restitution by name, as before presets (the preset's where not given)
        preset = PRESETS[self.closures or "default"]
        if not self.radial:
            object.__setattr__(self, "radial", preset.radial)
        if not self.restitution:
            object.__setattr__(self, "restitution", preset.restitution)
        if self.full_pressure_gradient not in ("on", "off"):
            raise ValueError(
                f"model.full_pressure_gradient = {self.full_pressure_gradient!r} is out of range; "
                "admissible: on, off"
            )
        if self.pressure_flux not in PRESSURE_FLUXES:
            raise ValueError(
                f"model.pressure_flux = {self.pressure_flux!r} is out of range; admissible: "
                + ", ".join(PRESSURE_FLUXES)
            )
        rheology(self.rheology)  # a ValueError naming the admissible rheologies
        check_mu_i_constants(self)
        if self.stiffness not in STIFFNESS_CHOICES:
            raise ValueError(
                f"model.stiffness = {self.stiffness!r} is out of range; admissible: "
                + ", ".join(STIFFNESS_CHOICES)
            )

    def selected_closures(self) -> Closures:
        """The closures of [model]: the preset's, each family overridden where named."""
        return Closures.of_preset(
            self.closures,
            self.radial,
            self.restitution,
            self.correlation,
            self.critical,
            self.network,
            self.onset,
        )


def check_mu_i_constants(options: ModelOptions) -> None:
    """μs > 0, Δμ ≥ 0, I0 > 0, u'_small ≥ 0 and ν_min ≥ 0, finite (ValueError naming the key);
    ν_min < ν_max."""
    for key, lowest, strictly in (
        ("mu_s", 0.0, True),
        ("delta_mu", 0.0, False),
        ("i0", 0.0, True),
        ("shear_rate_small", 0.0, False),
        ("nu_min", 0.0, False),
    ):
        value = getattr(options, key)
        inside = (
            isinstance(value, (int, float))
            and math.isfinite(value)
            and (value > lowest if strictly else value >= lowest)
        )
        if not inside:
            raise ValueError(
                f"model.{key} = {value!r} is out of range; admissible: {'>' if strictly else '>='} {lowest:g}"
            )
    if options.nu_max > 0 and not options.nu_min < options.nu_max:  # (nu_max's own range: its check)
        raise ValueError(
            f"model.nu_min = {options.nu_min!r} is out of range; admissible: < nu_max = {options.nu_max!r}"
        )


@dataclass(frozen=True)
class Scene:
    """Everything a run needs, validated."""

    name: str
    kind: str
    material: Material
    model: ModelOptions = field(default_factory=ModelOptions)
    flow: Any = None  # the [flow] dataclass of the scene's kind (scenes/kinds/<kind>/)
    fluid: Fluid = field(default_factory=Fluid)
    mesh: Mesh = field(default_factory=Mesh)
    numerics: Numerics = field(default_factory=Numerics)
    parallel: Parallel = field(default_factory=Parallel)
    plan: PlanSpec | None = None  # [plan]: expected ranges + tolerance (model/planner.py)

    def reference(self, strict: bool = False) -> CompliantSpheres:
        """The Python reference model of this scene (CFD mode: rigid spheres limited, ν capped)."""
        limiters = Limiters(
            rcp_gap=self.model.rcp_gap,
            phic_gap=self.model.phic_gap,
            nu_max=self.model.nu_max,
            limit_rigid=True,
            strict=strict,
        )
        closures = self.model.selected_closures()
        controls = SolveControls(self.model.tolerance, self.model.max_iterations)
        return CompliantSpheres(self.material, self.model.effects, closures, limiters, controls)

    def rheology_model(self) -> Any:
        """The Python reference of the scene's rheology ([model] rheology; scenes/rheologies.py)."""
        return rheology(self.model.rheology).reference(self)

    @property
    def grains(self) -> Material:
        """The material at the grains' own stiffness (stiffness = "plan" runs at a softer one)."""
        if self.model.material_youngs_modulus is None:
            return self.material
        return replace(self.material, kn=None, youngs_modulus=self.model.material_youngs_modulus)

    @property
    def kappa_star(self) -> float | None:
        """κ* = kn/(ρp σ³ u'²) at the scene's characteristic shear rate (flow.shear_rate)."""
        if not self.material.has_stiffness:
            return None
        m = self.material
        return m.stiffness / (m.rho_p * m.sigma**3 * self.flow.shear_rate**2)


SECTIONS: dict[str, type] = {
    "model": ModelOptions,
    "fluid": Fluid,
    "mesh": Mesh,
    "numerics": Numerics,
    "parallel": Parallel,
}
MAX_CELLS = 1_000_000  # cells a scene may ask for (memory of this 24 GiB, 2-core machine)
MAX_STEPS = 10_000_000  # time steps a scene may ask for
MAX_WRITES = 10_000  # written time folders a scene may ask for
MATERIAL_KEYS = ("sigma", "rho_p", "e", "mu", "beta0", "kn", "youngs_modulus", "kappa_star", "phic")


def typed(section: str, key: str, value: Any, annotation: str) -> Any:
    """Check a value against a dataclass field's annotation (int, float, str, optional int or float)."""
    name = f"{section}.{key}"
    if annotation == "int | None" and value is None:
        return None
    if annotation in ("int", "int | None"):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{name} = {value!r} must be an integer")
        return value
    if annotation in ("float", "float | None"):
        if value is None and annotation == "float | None":
            return None
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise ValueError(f"{name} = {value!r} must be a finite number")
        return float(value)
    if not isinstance(value, str):
        raise ValueError(f"{name} = {value!r} must be a string")
    return value


def section(raw: dict[str, Any], name: str, cls: type) -> Any:
    """Build one section's dataclass, rejecting unknown keys and wrong types (public: [dem] uses it)."""
    values = raw.get(name, {})
    if not isinstance(values, dict):
        raise ValueError(f"[{name}] must be a table")
    known = {f.name: f for f in fields(cls)}
    for key in values:
        if key not in known:
            raise ValueError(f"unknown key {name}.{key}; known: {', '.join(known)}")
    checked = {key: typed(name, key, value, str(known[key].type)) for key, value in values.items()}
    return cls(**checked)


def positive(name: str, value: float | None, strictly: bool = True) -> None:
    """Raise unless value > 0 (or ≥ 0)."""
    if value is not None and not (value > 0 if strictly else value >= 0):
        raise ValueError(f"{name} = {value!r} is out of range; admissible: {'> 0' if strictly else '>= 0'}")


MAX_OUTER_CORRECTORS = 50


def check_outer_correctors(numerics: Numerics) -> None:
    """outer_correctors: None or an integer in 1..MAX_OUTER_CORRECTORS."""
    n = numerics.outer_correctors
    integer = isinstance(n, int) and not isinstance(n, bool)
    if n is not None and not (integer and 1 <= n <= MAX_OUTER_CORRECTORS):
        raise ValueError(
            f"numerics.outer_correctors = {n!r} is out of range; "
            f"admissible: an integer 1..{MAX_OUTER_CORRECTORS}"
        )


MAX_COURANT = 10.0  # OpenFOAM's PIMPLE runs above 1 with outer correctors; beyond 10 nothing here holds


MOMENTUM_FORMS = ("cell", "face")


def check_momentum(numerics: Numerics) -> None:
    """momentum: unset or one of MOMENTUM_FORMS."""
    if numerics.momentum is not None and numerics.momentum not in MOMENTUM_FORMS:
        raise ValueError(
            f"numerics.momentum = {numerics.momentum!r} is out of range; admissible: unset, "
            + ", ".join(f'"{form}"' for form in MOMENTUM_FORMS)
        )


def check_adaptive_step(numerics: Numerics) -> None:
    """max_courant in (0, MAX_COURANT]; max_delta_t > 0, only with max_courant; no max_alpha_courant."""
    if numerics.max_alpha_courant is not None:
        raise ValueError(
            f"numerics.max_alpha_courant = {numerics.max_alpha_courant!r} is out of range; admissible: unset "
            "(twoPhaseEulerFoam v1912 sets its step from maxCo, the larger of the mixture's and the "
            "relative velocity's Courant numbers, and maxDeltaT; it reads no maxAlphaCo: use max_courant)"
        )
    courant = numerics.max_courant
    if courant is not None and not 0.0 < courant <= MAX_COURANT:
        raise ValueError(
            f"numerics.max_courant = {courant!r} is out of range; "
            f"admissible: 0 < max_courant <= {MAX_COURANT:g}"
        )
    if numerics.max_delta_t is not None:
        if courant is None:
            raise ValueError(
                f"numerics.max_delta_t = {numerics.max_delta_t!r} needs numerics.max_courant (an adaptive "
                "step); admissible: unset with a fixed step"
            )
        positive("numerics.max_delta_t", numerics.max_delta_t)
        if numerics.max_delta_t < numerics.delta_t:
            raise ValueError(
                f"numerics.max_delta_t = {numerics.max_delta_t!r} is out of range; admissible: >= delta_t = "
                f"{numerics.delta_t!r} (the first step)"
            )


def check_whole_steps(numerics: Numerics) -> None:
    """A fixed step must fit a whole number of times into write_interval and end_time: else OpenFOAM
    writes and stops at the nearest step (0.3999 for 0.4 at 3e-4 s) and the run's end is never reached."""
    if numerics.adaptive or numerics.elastic_courant is not None:  # adjustableRunTime lands on them;
        return  # elastic_courant's step is rounded to whole steps per write by the loader
    for key in ("write_interval", "end_time"):
        span = getattr(numerics, key)
        if span is None:  # no write_interval: the end time is the one written time
            continue
        steps = span / numerics.delta_t
        if abs(steps - round(steps)) > 1e-6 * steps:
            raise ValueError(
                f"numerics.delta_t = {numerics.delta_t!r} is out of range: {key} = {span!r} is {steps:.6g} "
                "steps; admissible: a whole number of steps in write_interval and end_time (or an adaptive "
                "step, max_courant, which lands on the written times)"
            )


def check_ranges(fluid: Fluid, mesh: Mesh, numerics: Numerics, parallel: Parallel) -> None:
    """The fluid and numerical ranges (each kind's [flow] dataclass checks its own)."""
    positive("fluid.mu", fluid.mu)
    positive("fluid.density", fluid.density)
    if fluid.density is not None and fluid.mu is None:
        raise ValueError(
            "fluid.density (a liquid) needs fluid.mu, the liquid's viscosity in Pa s; admissible: > 0"
        )
    positive("fluid.molecular_weight", fluid.molecular_weight)
    if fluid.energy is not None and fluid.energy not in GAS_ENERGIES:
        raise ValueError(
            f"fluid.energy = {fluid.energy!r} is out of range; admissible: {', '.join(GAS_ENERGIES)}"
        )
    if not 2 <= mesh.cells_across <= MAX_CELLS:
        raise ValueError(
            f"mesh.cells_across = {mesh.cells_across} is out of range; admissible: 2..{MAX_CELLS}"
        )
    if not 1 <= mesh.cells_along <= MAX_CELLS:
        raise ValueError(f"mesh.cells_along = {mesh.cells_along} is out of range; admissible: 1..{MAX_CELLS}")
    cells = mesh.cells_across * mesh.cells_along
    if cells > MAX_CELLS:
        raise ValueError(
            f"mesh.cells_across × mesh.cells_along = {cells} is out of range; admissible: <= {MAX_CELLS} "
            "cells (what twoPhaseEulerFoam holds in this machine's memory, ~3 kB a cell, with room)"
        )
    positive("numerics.delta_t", numerics.delta_t)
    if numerics.elastic_courant is not None and not 0 < numerics.elastic_courant <= 1:
        raise ValueError(
            f"numerics.elastic_courant = {numerics.elastic_courant!r} is out of range; "
            "admissible: 0 < value <= 1"
        )
    check_outer_correctors(numerics)
    check_momentum(numerics)
    check_adaptive_step(numerics)
    positive("numerics.end_time", numerics.end_time)
    positive("numerics.write_interval", numerics.write_interval)
    if numerics.delta_t > numerics.end_time:
        raise ValueError(f"numerics.delta_t = {numerics.delta_t} is out of range; admissible: <= end_time")
    steps = numerics.end_time / numerics.delta_t
    if steps > MAX_STEPS:
        raise ValueError(
            f"numerics.delta_t = {numerics.delta_t!r} is out of range: end_time/delta_t = {steps:.3g} steps; "
            f"admissible: <= {MAX_STEPS:.0e} steps (days of CPU here even on a small mesh)"
        )
    writes = numerics.end_time / (numerics.write_interval or numerics.end_time)
    if writes > MAX_WRITES:
        raise ValueError(
            f"numerics.write_interval = {numerics.write_interval!r} is out of range: {writes:.3g} time "
            f"folders; admissible: <= {MAX_WRITES} written times"
        )
    check_whole_steps(numerics)
    check_parallel(parallel, mesh)


def material_from_table(raw: dict[str, Any], shear_rate: float) -> Material:
    """The [material] table; `kappa_star` is turned into kn at the scene's shear rate."""
    values = dict(raw.get("material", {}))
    for key in values:
        if key not in MATERIAL_KEYS:
            raise ValueError(f"unknown key material.{key}; known: {', '.join(MATERIAL_KEYS)}")
    for key, value in values.items():
        typed("material", key, value, "float")
    missing = [key for key in ("sigma", "rho_p", "e", "mu") if key not in values]
    if missing:
        raise ValueError(f"missing key(s) material.{', material.'.join(missing)}")
    kappa = values.pop("kappa_star", None)
    if kappa is not None:
        if "kn" in values or "youngs_modulus" in values:
            raise ValueError("material.kappa_star = … replaces kn and youngs_modulus; give only one")
        positive("material.kappa_star", kappa)
        if shear_rate <= 0:
            raise ValueError("material.kappa_star needs flow.wall_velocity > 0")
        values["kn"] = kappa * values["rho_p"] * values["sigma"] ** 3 * shear_rate**2
    try:
        return Material(**{key: float(value) for key, value in values.items()})
    except ValueError as error:
        raise ValueError(f"material.{error}") from None
