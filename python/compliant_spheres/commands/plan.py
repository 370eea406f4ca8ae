"""`compliant-spheres plan`: the smallest set of effects a scene needs (model/planner.py)."""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path


def register(commands: argparse._SubParsersAction) -> None:
    """`plan`: choose the effects of a scene from its [plan] ranges and tolerance."""
    parser = commands.add_parser(
        "plan",
        help="choose the smallest set of effects within a scene's tolerance (its [plan] table)",
        description=(
            "Evaluate every admissible effects set with the Python reference on a grid over the "
            "scene's [plan] ranges of phi, u' (and div u); print, per effect, the max relative error "
            "of p, s, T if it is dropped, whether it is kept and why, and the chosen set. With --case, "
            "write the scene's case with only the kept effects. (A scene with [model] effects = "
            '"plan" gets the same set whenever it is loaded, e.g. by generate and run.) With '
            "pressure = [lo, hi] in [plan], also the softest numerical Young's modulus whose phi, s/p and "
            "T at equal p and u' stay within the tolerance, and the time step it buys (a scene with "
            '[model] stiffness = "plan" runs at it). With length = h in [plan] (m: the smallest distance '
            "of the flow to walls or free surface, e.g. a chute's depth), also whether conduction of "
            "fluctuation energy is needed: the conduction length lambda against h, the estimated error of "
            "leaving it out against the tolerance on T (the CFD model here is local: it has no conduction)."
        ),
    )
    parser.add_argument("scene", type=Path, help="scene file (TOML) with a [plan] table")
    parser.add_argument(
        "--case", type=Path, help="also write the case with the kept effects into this folder"
    )
    parser.add_argument(
        "--overwrite", action="store_true", help="replace a case compliant-spheres wrote in CASE before"
    )
    parser.add_argument("--json", action="store_true", help="print the plan as JSON instead of a table")
    parser.set_defaults(handler=handle)


def handle(args: argparse.Namespace) -> int:
    """Handle `plan`."""
    from ..model import Effects, Limiters
    from ..model.planner import format_plan, plan_effects
    from ..scenes import load_scene

    scene = load_scene(args.scene)
    if scene.plan is None:
        raise ValueError(f"{args.scene}: no [plan] table (phi, shear_rate, tolerance) to plan from")
    options = scene.model
    plan = plan_effects(
        scene.grains,  # the effects are planned at the grains' own stiffness, as loading does
        scene.plan,
        options.selected_closures(),
        Limiters(rcp_gap=options.rcp_gap, phic_gap=options.phic_gap),
    )
    # the effects the scene runs: its own set, or the planner's when it asks for it
    runs = Effects.parse(options.effects) if scene.model.effects != "plan" else plan.effects
    stiffness = plan_stiffness(scene, runs)
    if args.json:
        print(json.dumps({**plan_to_json(plan), **stiffness_to_json(stiffness)}, indent=2))
    else:
        print(format_plan(plan))
        if stiffness is not None:
            print(stiffness.summary())
    if args.case is not None:
        from ..harness.pipeline import prepare_case

        planned = replace(scene, model=replace(options, effects=plan.effects.spelling()))
        print(
            f"case with effects {plan.effects.spelling()}: {prepare_case(planned, args.case, args.overwrite)}"
        )
    return 0


def plan_stiffness(scene, effects):
    """The stiffness choice when [plan] gives a pressure range and the effects need a stiffness."""
    from ..scenes.load import choose_stiffness

    if scene.plan.pressure is None or not effects.compliance or not scene.material.has_stiffness:
        return None
    return choose_stiffness(scene, effects)


def stiffness_to_json(choice) -> dict:
    """The stiffness choice as plain data (nothing without a choice)."""
    if choice is None:
        return {}
    return {
        "stiffness": {
            "youngs_modulus": choice.youngs_modulus,
            "material_youngs_modulus": choice.material_youngs_modulus,
            "errors": choice.errors,
            "wave_speed": choice.wave_speed,
            "crossing_time_per_mm": choice.crossing_time(),
            "time_step_gain": choice.speedup,
        }
    }


def plan_to_json(plan) -> dict:
    """The plan as plain data (inf errors as the string "inf")."""

    def number(value: float) -> float | str:
        """JSON has no infinity."""
        return value if value != float("inf") else "inf"

    return {
        "effects": plan.effects.spelling(),
        "errors": {q: number(v) for q, v in plan.chosen.errors.items()},
        "tolerance": plan.spec.tolerance,
        "decisions": [
            {
                "effect": row.effect,
                "errors_if_dropped": {q: number(v) for q, v in row.alone.errors.items()},
                "kept": row.kept,
                "why": row.why,
            }
            for row in plan.decisions
        ],
        "subsets_tried": plan.subsets_tried,
        "states": plan.states,
        "conduction": conduction_to_json(plan.conduction),
    }


def conduction_to_json(verdict) -> dict | None:
    """Conduction's verdict as plain data (None: no [plan] length, not judged)."""
    from ..model.planner import CONDUCTION_QUANTITY, cfd_note

    if verdict is None:
        return None
    return {
        "needed": verdict.needed,
        "conduction_length": verdict.conduction_length,
        "conduction_length_sigma": verdict.conduction_length / verdict.sigma,
        "phi": verdict.phi,
        "shear_rate": verdict.shear_rate,
        "length": verdict.length,
        "length_sigma": verdict.length / verdict.sigma,
        "length_origin": verdict.length_origin,
        "error": verdict.error,
        "tolerance": verdict.tolerance,
        "quantity": CONDUCTION_QUANTITY,
        "why": verdict.why,
        "cfd": cfd_note(verdict),
    }
