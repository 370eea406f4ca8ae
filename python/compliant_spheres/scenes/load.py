"""Reading a scene: a TOML file (or its parsed table) validated into a Scene of a registered kind."""

from __future__ import annotations

import math
import tomllib
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..model import Effects, Limiters
from ..model.planner import plan_effects, plan_from_table
from ..model.stiffness import StiffnessChoice, StiffnessPlanner, elastic_wave_speed
from ..openfoam.folders import check_name
from .kind import SceneKind
from .registry import SCENE_KINDS, scene_kind
from .rheologies import check_conduction, check_kind, check_planned
from .schema import MATERIAL_KEYS, SECTIONS, Scene, check_ranges, material_from_table, section


def scene_from_dict(raw: dict[str, Any], default_name: str = "scene") -> Scene:
    """Validate a parsed TOML document into a Scene (raises ValueError naming the key)."""
    known = {"scene", "material", "flow", "plan", *SECTIONS}
    for key in raw:
        if key not in known:
            raise ValueError(f"unknown section [{key}]; known: {', '.join(sorted(known))}")
    header = raw.get("scene", {})
    for key in header:
        if key not in ("name", "kind"):
            raise ValueError(f"unknown key scene.{key}; known: name, kind")
    kind = scene_kind(header.get("kind", "homogeneousShear"))
    parts = {name: section(raw, name, cls) for name, cls in SECTIONS.items()}
    parts["flow"] = section(raw, "flow", kind.flow)
    check_ranges(parts["fluid"], parts["mesh"], parts["numerics"], parts["parallel"])
    material = material_from_table(raw, parts["flow"].shear_rate)
    plan = plan_from_table(raw["plan"]) if "plan" in raw else None
    name = check_name(header.get("name", default_name))
    scene = _kind_plan_length(Scene(name=name, kind=kind.name, material=material, plan=plan, **parts), kind)
    try:
        for key in ("effects", "stiffness"):  # planners that do not plan for the rheology: named
            check_planned(scene.model.rheology, key, getattr(scene.model, key))
        scene = _resolve_planned_stiffness(_resolve_planned_effects(scene))
        Effects.parse(scene.model.effects)
        scene.reference()  # every model rule of MODEL.md, before any case is written
        check_kind(scene.model.rheology, scene.kind)  # the kinds that accept the rheology
        transporting = tuple(k.name for k in SCENE_KINDS.values() if k.conduction)
        check_conduction(scene.model.rheology, scene.model.effects, scene.kind, transporting)
        scene.rheology_model()  # its own rules (muI: the grains' stiffness, its constants)
    except ValueError as error:
        key = str(error).split(" ", 1)[0]
        if key.split(".", 1)[0] in ("model", "material", "plan"):  # named with its section already
            raise
        where = "material" if key in (*MATERIAL_KEYS, "epsilon") else "model"
        raise ValueError(f"{where}.{error}") from None
    scene = _resolve_elastic_time_step(scene, kind)
    check_ranges(scene.fluid, scene.mesh, scene.numerics, scene.parallel)  # the time step may be smaller now
    if kind.validate is not None:
        kind.validate(scene)
    return scene


def _kind_plan_length(scene: Scene, kind: SceneKind) -> Scene:
    """[plan] without a length takes the kind's flow length (SceneKind.flow_length), so that the
    planner judges conduction where the kind knows how thin its flow is (a silo's orifice)."""
    if scene.plan is None or scene.plan.length is not None or kind.flow_length is None:
        return scene
    length, what = kind.flow_length(scene)
    plan = replace(scene.plan, length=length, length_origin=f"the scene kind's length ({what})")
    return replace(scene, plan=plan)


def _resolve_planned_effects(scene: Scene) -> Scene:
    """`[model] effects = "plan"`: the planner's smallest set over the [plan] ranges (model/planner.py)."""
    if scene.model.effects != "plan":
        return scene
    if scene.plan is None:
        raise ValueError('model.effects = "plan" needs a [plan] table (phi, shear_rate, tolerance)')
    closures = scene.model.selected_closures()
    limiters = Limiters(rcp_gap=scene.model.rcp_gap, phic_gap=scene.model.phic_gap)
    chosen = plan_effects(scene.material, scene.plan, closures, limiters).effects
    return replace(scene, model=replace(scene.model, effects=chosen.spelling()))


def choose_stiffness(scene: Scene, effects: Effects) -> StiffnessChoice:
    """The stiffness planner's choice for the scene's grains (their own E) and these effects over its
    [plan] pressures and shear rates (model/stiffness.py); [plan] must give a pressure range."""
    options = scene.model
    planner = StiffnessPlanner(
        scene.grains,
        effects,
        options.selected_closures(),
        Limiters(rcp_gap=options.rcp_gap, phic_gap=options.phic_gap),
        scene.plan.pressure,
        scene.plan.shear_rate,
        scene.plan.points,
    )
    return planner.choose(scene.plan.tolerance)


def _resolve_planned_stiffness(scene: Scene) -> Scene:
    """`[model] stiffness = "plan"`: the softest Young's modulus within the [plan] tolerance at the
    [plan] pressures and shear rates (model/stiffness.py); the material's own E is kept in
    model.material_youngs_modulus and the scene runs, and is checked, at the chosen one."""
    if scene.model.stiffness != "plan":
        return scene
    if scene.plan is None or scene.plan.pressure is None:
        raise ValueError(
            'model.stiffness = "plan" needs a [plan] table with pressure = [lo, hi] (Pa), shear_rate and '
            "tolerance"
        )
    if not scene.material.has_stiffness:
        raise ValueError('youngs_modulus = None is out of range for stiffness = "plan"; admissible: > 0')
    if not Effects.parse(scene.model.effects).compliance:  # rigid spheres: no stiffness to choose
        return replace(scene, model=replace(scene.model, stiffness="planned"))
    chosen = choose_stiffness(scene, Effects.parse(scene.model.effects))
    material = replace(scene.material, kn=None, youngs_modulus=chosen.youngs_modulus)
    model = replace(scene.model, stiffness="planned", material_youngs_modulus=scene.material.young)
    return replace(scene, material=material, model=model)


def _resolve_elastic_time_step(scene: Scene, kind: SceneKind) -> Scene:
    """`[numerics] elastic_courant = C`: delta_t (with max_courant, the adaptive step's cap) at most C Δx/c,
    c = ((π/8) E/ρp)^½ (model/stiffness.py)."""
    courant = scene.numerics.elastic_courant
    if courant is None:
        return scene
    if kind.cell_size is None:
        raise ValueError(
            f"numerics.elastic_courant is out of range for scene.kind = {kind.name!r}; admissible: none"
        )
    if not scene.material.has_stiffness:
        raise ValueError(
            "youngs_modulus = None is out of range for numerics.elastic_courant; admissible: > 0"
        )
    if not Effects.parse(scene.model.effects).compliance:  # rigid spheres: no elastic wave to follow
        return replace(scene, numerics=replace(scene.numerics, elastic_courant=None))
    crossing = kind.cell_size(scene) / elastic_wave_speed(scene.material.young, scene.material.rho_p)
    numerics = scene.numerics
    if numerics.adaptive:  # the elastic limit caps the adaptive step (maxDeltaT) and the first step
        cap = min(numerics.largest_step, courant * crossing)
        first = min(numerics.delta_t, cap)
        adaptive = replace(numerics, delta_t=first, max_delta_t=cap, elastic_courant=None)
        return replace(scene, numerics=adaptive)
    largest = min(scene.numerics.delta_t, courant * crossing)
    # a whole number of steps per written interval, so that written times and the end time are hit
    interval = scene.numerics.write_interval or scene.numerics.end_time
    delta_t = interval / math.ceil(interval / largest * (1 - 1e-12))
    return replace(scene, numerics=replace(scene.numerics, delta_t=delta_t, elastic_courant=None))


def load_scene(path: Path) -> Scene:
    """Read and validate a scene file."""
    path = Path(path)
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{path}: not valid TOML: {error}") from None
    try:
        return scene_from_dict(raw, default_name=path.stem)
    except ValueError as error:
        raise ValueError(f"{path}: {error}") from None
