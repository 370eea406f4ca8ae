"""Reading a scene: a TOML file (or its parsed table) validated into a Scene of a registered kind."""

from __future__ import annotations

import tomllib
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..model import Closures, Effects, Limiters
from ..model.planner import plan_effects, plan_from_table
from ..openfoam.folders import check_name
from .registry import scene_kind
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
    scene = Scene(name=name, kind=kind.name, material=material, plan=plan, **parts)
    try:
        scene = _resolve_planned_effects(scene)
        Effects.parse(scene.model.effects)
        scene.reference()  # every model rule of MODEL.md, before any case is written
    except ValueError as error:
        key = str(error).split(" ", 1)[0]
        where = "material" if key in (*MATERIAL_KEYS, "epsilon") else "model"
        raise ValueError(f"{where}.{error}") from None
    if kind.validate is not None:
        kind.validate(scene)
    return scene


def _resolve_planned_effects(scene: Scene) -> Scene:
    """`[model] effects = "plan"`: the planner's smallest set over the [plan] ranges (model/planner.py)."""
    if scene.model.effects != "plan":
        return scene
    if scene.plan is None:
        raise ValueError('model.effects = "plan" needs a [plan] table (phi, shear_rate, tolerance)')
    closures = Closures(scene.model.radial, scene.model.restitution)
    limiters = Limiters(rcp_gap=scene.model.rcp_gap, phic_gap=scene.model.phic_gap)
    chosen = plan_effects(scene.material, scene.plan, closures, limiters).effects
    return replace(scene, model=replace(scene.model, effects=chosen.spelling()))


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
