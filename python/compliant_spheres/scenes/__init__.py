"""Scenes: what the user wants to simulate (a TOML file), validated, and the kinds of scene.

from compliant_spheres.scenes import load_scene, scene_kind
scene = load_scene("tutorials/homogeneousShear/scene.toml")
scene_kind(scene.kind).write_case(scene, case)   # the pipeline does this (harness.pipeline)
"""

from .kind import KindReport, SceneKind
from .load import load_scene, scene_from_dict
from .registry import SCENE_KINDS, register, scene_kind
from .schema import Scene

__all__ = [
    "SCENE_KINDS",
    "KindReport",
    "Scene",
    "SceneKind",
    "load_scene",
    "register",
    "scene_from_dict",
    "scene_kind",
]
