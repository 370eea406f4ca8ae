"""docs/reference.md, written from the code's own tables (`compliant-spheres reference`).

The OpenFOAM keywords come from openfoam/keywords.py (checked against the C++ readers by
tests/unit/test_reference_page.py), the closure names from the model's closure tables, the
scene sections and keys from the scene dataclasses: their fields, defaults, and the comments
written beside (or above) each field, which are the keys' meanings.
"""

from __future__ import annotations

import ast
import dataclasses
import inspect
import io
import textwrap
import tokenize
from collections.abc import Callable, Iterator
from dataclasses import MISSING, dataclass
from typing import Any

from .dem.settings import DemSettings
from .model import (
    CORRELATION_LENGTHS,
    EFFECT_NAMES,
    NETWORK_ONSETS,
    NETWORK_STRESS_RATIOS,
    PHIC_CLOSURES,
    PRESETS,
    RADIAL_DISTRIBUTIONS,
    RESTITUTION_CLOSURES,
)
from .model import effects as effect_table
from .model.closure_constants import CONSTANT_NAMES
from .model.conductivity import CONDUCTIVITIES
from .model.planner import PLAN_KEYS, PlanSpec
from .openfoam.keywords import DICTIONARIES, Dictionary
from .scenes.kinds.column_collapse.case import PACKINGS as COLLAPSE_PACKINGS
from .scenes.kinds.fluidised_bed.flow import PARTICLE_MODELS
from .scenes.kinds.silo_discharge.case import WALLS as SILO_WALLS
from .scenes.kinds.wall_slip import BASES
from .scenes.registry import SCENE_KINDS
from .scenes.rheologies import RHEOLOGIES
from .scenes.schema import (
    AGENTS,
    DECOMPOSITIONS,
    GAS_ENERGIES,
    MATERIAL_KEYS,
    MAX_CELLS,
    MAX_COURANT,
    MAX_OUTER_CORRECTORS,
    MOMENTUM_FORMS,
    PRESSURE_FLUXES,
    SECTIONS,
    STIFFNESS_CHOICES,
    ModelOptions,
)

DEFAULT_OUTPUT = "docs/reference.md"
COMMAND = "compliant-spheres reference"


@dataclass(frozen=True)
class Key:
    """One key of a scene section: its default, what it admits (where a table says), its meaning."""

    name: str
    default: str
    admissible: str
    meaning: str


# [material] is not a dataclass of the scene (model/material.py's Material has no comments and
# kappa_star is the loader's): its keys here, checked against schema.MATERIAL_KEYS when written.
MATERIAL: tuple[Key, ...] = (
    Key("sigma", "required", "> 0", "sphere diameter σ, m"),
    Key("rho_p", "required", "> 0", "material density ρp, kg/m³"),
    Key("e", "required", "0 < e < 1", "normal coefficient of restitution"),
    Key("mu", "required", ">= 0", "coefficient of sliding friction μ"),
    Key("beta0", "0.0", "-1 <= beta0 <= 1", "tangential restitution β0"),
    Key("kn", "unset", "> 0", "contact stiffness, N/m (one of kn, youngs_modulus, kappa_star)"),
    Key("youngs_modulus", "unset", "> 0", "Young's modulus E = 4 kn/(π σ), Pa"),
    Key(
        "kappa_star",
        "unset",
        "> 0",
        "κ* = kn/(ρp σ³ u'²) at the [flow]'s shear rate, turned into kn by the loader",
    ),
    Key(
        "phic",
        "unset: φc(μ) of the criticalVolumeFraction closure",
        "0.49 < phic < 0.64",
        "critical volume fraction φc",
    ),
)

# Meanings of fields that carry no comment in their dataclass (section.key)
MEANINGS: dict[str, str] = {
    "scene.name": "the case's folder name: letters, digits, `_ . + -`, at most 100 characters",
    "scene.kind": "the scene kind (the sections below)",
    "model.effects": "the effects of the theory: `all`, `none`, names joined by `+`, or `plan` "
    "(the planner's smallest set within [plan]'s tolerance)",
    "model.restitution": 'the effective restitution closure: "" = the preset\'s, else a name of its table',
    "model.correlation": 'the correlation length closure: "" = the preset\'s, else a name of its table',
    "model.critical": 'the φc(μ) closure: "" = the preset\'s, else a name of its table',
    "model.network": 'the network stress ratio closure: "" = the preset\'s, else a name of its table',
    "model.onset": 'the network onset closure: "" = the preset\'s, else a name of its table',
    "model.nu_max": "cap on the kinematic viscosity ν, m²/s (the C++ nuMax)",
    "model.rcp_gap": "δ below random close packing 0.64 at which B is limited (rcpGap)",
    "model.phic_gap": "gap below φc at which rigid spheres' g0 is limited (phicGap)",
    "model.tolerance": "relative tolerance of the per-cell T solve",
    "model.max_iterations": "iteration cap of the per-cell T solve",
    "mesh.cells_across": "cells across the gap (the kind's smallest dimension)",
    "mesh.cells_along": "cells along the flow (x)",
    "parallel.ranks": "MPI ranks (1: serial), at most cells_across",
    "plan.phi": "[lo, hi]: the range of φ the flow visits",
    "plan.shear_rate": "[lo, hi]: the range of u' (1/s), 0 < lo",
    "plan.div_u": "[lo, hi]: the range of ∇·u (1/s)",
    "plan.tolerance": "the tolerated relative error of p, s and T: one number, or a table {p, s, T}",
    "plan.points": "grid points per range (2..200)",
    "homogeneousShear.phi": "the uniform volume fraction φ",
    "settlingColumn.phi0": "the initial volume fraction, uniform (0 < phi0 < 0.49)",
}

# What a key admits, where the code has a table of it (section.key)
ADMISSIBLE: dict[str, Callable[[], str]] = {
    "scene.kind": lambda: ", ".join(SCENE_KINDS),
    "model.effects": lambda: (
        "`+`-joined names of "
        + ", ".join(EFFECT_NAMES)
        + "; all; none; plan"
        + "".join(
            f"; {name} on top (e.g. all+{name})" for name in getattr(effect_table, "TRANSPORT_EFFECTS", ())
        )
    ),
    "model.closures": lambda: '"" (default), ' + ", ".join(PRESETS),
    "model.radial": lambda: '"" (the preset\'s), ' + ", ".join(RADIAL_DISTRIBUTIONS),
    "model.restitution": lambda: '"" (the preset\'s), ' + ", ".join(RESTITUTION_CLOSURES),
    "model.correlation": lambda: '"" (the preset\'s), ' + ", ".join(CORRELATION_LENGTHS),
    "model.critical": lambda: '"" (the preset\'s), ' + ", ".join(PHIC_CLOSURES),
    "model.network": lambda: '"" (the preset\'s), ' + ", ".join(NETWORK_STRESS_RATIOS),
    "model.onset": lambda: '"" (the preset\'s), ' + ", ".join(NETWORK_ONSETS),
    "model.full_pressure_gradient": lambda: "on, off",
    "model.pressure_flux": lambda: ", ".join(PRESSURE_FLUXES),
    "model.stiffness": lambda: ", ".join(STIFFNESS_CHOICES[:2]) + " (planned: written by the loader)",
    "model.rheology": lambda: ", ".join(RHEOLOGIES),
    "fluid.energy": lambda: "unset, " + ", ".join(GAS_ENERGIES),
    "mesh.cells_across": lambda: f"2..{MAX_CELLS} (cells_across × cells_along <= {MAX_CELLS})",
    "mesh.cells_along": lambda: f"1..{MAX_CELLS}",
    "numerics.elastic_courant": lambda: "unset, or 0 < elastic_courant <= 1",
    "numerics.outer_correctors": lambda: f"unset, or an integer 1..{MAX_OUTER_CORRECTORS}",
    "numerics.max_courant": lambda: f"unset, or 0 < max_courant <= {MAX_COURANT:g}",
    "numerics.max_delta_t": lambda: "unset, or >= delta_t (with max_courant only)",
    "numerics.max_alpha_courant": lambda: "unset",
    "numerics.momentum": lambda: "unset, " + ", ".join(MOMENTUM_FORMS),
    "parallel.ranks": lambda: "1..cells_across",
    "parallel.method": lambda: "unset, " + ", ".join(DECOMPOSITIONS),
    "parallel.hosts": lambda: (
        "unset, or host[:slots],… with at least ranks slots (ranks >= 2); not with hostfile"
    ),
    "parallel.hostfile": lambda: (
        "unset, or an absolute path (ranks >= 2; the file must exist when the run starts); not with hosts"
    ),
    "parallel.agent": lambda: "unset, " + ", ".join(AGENTS) + " (with hosts or hostfile)",
    "parallel.network": lambda: (
        "unset, or subnets (CIDR) or interface names, comma-separated (with hosts or hostfile)"
    ),
    "fluidisedBed.particle_model": lambda: ", ".join(PARTICLE_MODELS),
    "inclinedChute.base": lambda: ", ".join(BASES),
    "columnCollapse.base": lambda: ", ".join(BASES) + " (noSlip only with model.rheology = muI)",
    "columnCollapse.packing": lambda: ", ".join(COLLAPSE_PACKINGS),
    "model.nu_min": lambda: "0 <= nu_min < nu_max (muI)",
    "siloDischarge.orifice": lambda: "> 0",
    "siloDischarge.width": lambda: "unset, or >= 1.5 orifice",
    "siloDischarge.fill_height": lambda: "unset, or > 0",
    "siloDischarge.phi0": lambda: "unset, or 0 < phi0 < 0.64",
    "siloDischarge.walls": lambda: ", ".join(SILO_WALLS),
    "siloDischarge.specularity": lambda: "0 < specularity <= 1",
    "siloDischarge.floor": lambda: ", ".join(SILO_WALLS[:2]),
    "siloDischarge.collector_depth": lambda: "unset, or > 0",
    "siloDischarge.headroom": lambda: "0 <= headroom <= 10",
    "siloDischarge.fill_time": lambda: (
        "> 0, < numerics.end_time, a whole number of delta_t and of numerics.write_interval"
    ),
    "siloDischarge.g": lambda: "> 0",
}

CLOSURE_FAMILIES: tuple[tuple[str, str, str, dict[str, Any]], ...] = (
    ("radialDistribution", "radial", "g0(φ), the radial distribution at contact", RADIAL_DISTRIBUTIONS),
    ("effectiveRestitution", "restitution", "ε(e, μ, β0)", RESTITUTION_CLOSURES),
    ("correlationLength", "correlation", "the correlation length's bracket B", CORRELATION_LENGTHS),
    ("criticalVolumeFraction", "critical", "φc(μ)", PHIC_CLOSURES),
    ("networkStressRatio", "network", "the contact network's stress ratio", NETWORK_STRESS_RATIOS),
    ("networkOnset", "onset", "the contact network's onset at φc", NETWORK_ONSETS),
    ("conductivity", "conductivity", "κ = (M/6) ρp φ σ² f, with conduction", CONDUCTIVITIES),
)


def cell(text: object) -> str:
    """Text fit for one cell of a markdown table (pipes escaped, one line)."""
    return " ".join(str(text).split()).replace("|", "\\|") or "—"


def table(header: tuple[str, ...], rows: Iterator[tuple[object, ...]] | list[tuple[object, ...]]) -> str:
    """A markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell(value) for value in row) + " |" for row in rows]
    return "\n".join(lines)


def field_comments(cls: type) -> dict[str, str]:
    """The comment of each field of a dataclass: the comment lines right above it and the one
    beside it, joined (an empty string where there is none)."""
    source = textwrap.dedent(inspect.getsource(cls))
    comments: dict[int, str] = {}  # every comment, by line
    alone: set[int] = set()  # the lines that hold only a comment
    for token in tokenize.generate_tokens(io.StringIO(source).readline):
        if token.type == tokenize.COMMENT:
            comments[token.start[0]] = token.string.lstrip("#").strip()
            if token.line.strip().startswith("#"):
                alone.add(token.start[0])
    body = ast.parse(source).body[0]
    assert isinstance(body, ast.ClassDef)
    found: dict[str, str] = {}
    for node in body.body:
        if not (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)):
            continue
        above: list[str] = []
        line = node.lineno - 1
        while line in alone:
            above.insert(0, comments[line])
            line -= 1
        beside = [
            comments[n] for n in range(node.lineno, (node.end_lineno or node.lineno) + 1) if n in comments
        ]
        found[node.target.id] = " ".join(above + beside)
    return found


def toml_value(value: Any) -> str:
    """A default as a scene file spells it (None: unset)."""
    if value is None:
        return "unset"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, tuple | list):
        return "[" + ", ".join(toml_value(item) for item in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{key} = {toml_value(item)}" for key, item in value.items()) + "}"
    return repr(value)


def dataclass_keys(section: str, cls: type) -> list[Key]:
    """The keys of a section that is a dataclass: fields, defaults, comments."""
    comments = field_comments(cls)
    keys = []
    for item in dataclasses.fields(cls):
        if not item.metadata.get("key", True):  # a field the table does not have (PlanSpec.length_origin)
            continue
        if item.default is not MISSING:
            default = toml_value(item.default)
        elif item.default_factory is not MISSING:
            default = toml_value(item.default_factory())
        else:
            default = "required"
        where = f"{section}.{item.name}"
        admissible = ADMISSIBLE[where]() if where in ADMISSIBLE else ""
        meaning = comments.get(item.name) or MEANINGS.get(where, "")
        keys.append(Key(item.name, default, admissible, meaning))
    return keys


def key_table(keys: list[Key] | tuple[Key, ...]) -> str:
    """The table of a section's keys."""
    return table(
        ("key", "default", "admissible", "meaning"),
        [(f"`{k.name}`", k.default, k.admissible, k.meaning) for k in keys],
    )


def summary(cls: type) -> str:
    """A class's docstring, its first paragraph on one line."""
    return " ".join((inspect.getdoc(cls) or "").split("\n\n")[0].split())


def dictionary_section(dictionary: Dictionary) -> str:
    """One OpenFOAM dictionary: where it goes, who reads it, its keywords."""
    rows = [(f"`{k.name}`", k.default, k.admissible, k.meaning) for k in dictionary.keywords]
    parts = [
        f"### `{dictionary.name}`",
        f"In {dictionary.where}; read by `{dictionary.source}`.",
        table(("keyword", "default", "admissible", "meaning"), rows),
    ]
    if dictionary.note:
        parts.append(dictionary.note)
    return "\n\n".join(parts)


def closure_sections() -> str:
    """Every closure table, one row per closure; the first row is the default."""
    parts = [
        "## Closure tables",
        "One table per family, in the C++ core (`src/compliantSpheres/closures/`) and in Python "
        "(`python/compliant_spheres/model/`), row for row; the first row is the family's default "
        "(the `default` preset's choice may differ: see Presets).",
    ]
    for keyword, scene_key, what, closures in CLOSURE_FAMILIES:
        in_scenes = scene_key in {item.name for item in dataclasses.fields(ModelOptions)}
        where = f"[model] `{scene_key}`" if in_scenes else "no scene key"
        parts.append(f"### `{keyword}` ({where}): {what}")
        parts.append(table(("name", "source"), [(f"`{name}`", c.source) for name, c in closures.items()]))
    families = ("radial", "restitution", "correlation", "critical", "network", "onset")
    parts.append("### Presets (`closures`, [model] `closures`)")
    parts.append(
        table(
            ("preset", *families, "source"),
            [(f"`{name}`", *(getattr(p, f) for f in families), p.source) for name, p in PRESETS.items()],
        )
    )
    parts.append("Their closure constants:")
    parts.append(
        table(
            ("constant", *(f"`{name}`" for name in PRESETS)),
            [
                (f"`{constant}`", *(repr(getattr(p.constants, constant)) for p in PRESETS.values()))
                for constant in CONSTANT_NAMES
            ],
        )
    )
    return "\n\n".join(parts)


def scene_sections() -> str:
    """Every scene section and key, the [flow] of each kind."""
    if {key.name for key in MATERIAL} != set(MATERIAL_KEYS):
        raise RuntimeError("reference_page.MATERIAL and scenes.schema.MATERIAL_KEYS differ")
    plan_fields = {item.name for item in dataclasses.fields(PlanSpec) if item.metadata.get("key", True)}
    if plan_fields != set(PLAN_KEYS):
        raise RuntimeError("model.planner.PlanSpec's fields and PLAN_KEYS differ")
    scene_keys = [
        Key("name", "the file's name without .toml", "", MEANINGS["scene.name"]),
        Key("kind", '"homogeneousShear"', ADMISSIBLE["scene.kind"](), MEANINGS["scene.kind"]),
    ]
    parts = [
        "## Scene files",
        "A scene is a TOML file of these sections. An unknown section or key, or a value out of range, "
        "is an error naming it before any case is written.",
        "### [scene]",
        key_table(scene_keys),
        "### [material]",
        key_table(MATERIAL),
    ]
    for name, cls in SECTIONS.items():
        parts += [f"### [{name}]", summary(cls), key_table(dataclass_keys(name, cls))]
    parts += [
        "### [plan]",
        summary(PlanSpec) + " Optional; phi, shear_rate and tolerance are required in it.",
        key_table(dataclass_keys("plan", PlanSpec)),
        "### [dem] (the `dem` command only)",
        summary(DemSettings),
        key_table(dataclass_keys("dem", DemSettings)),
        "## [flow], per scene kind",
    ]
    for name, kind in SCENE_KINDS.items():
        accepted = [r for r, row in RHEOLOGIES.items() if row.kinds is None or name in row.kinds]
        facts = [
            f"check: {'exact, every run' if kind.exact else 'against its reference'}, "
            f"default tolerance {kind.default_tolerance!r}"
            if kind.check is not None
            else "no check",
            "rheologies: " + ", ".join(accepted),
        ]
        parts += [
            f"### `{name}`",
            summary(kind.flow) + f" ({'; '.join(facts)}.)",
            key_table(dataclass_keys(name, kind.flow)),
        ]
    return "\n\n".join(parts)


def render() -> str:
    """The whole page."""
    parts = [
        "# Reference",
        f"<!-- Generated by `{COMMAND}` from the code's tables; do not edit. "
        "tests/unit/test_reference_page.py fails when it and the code differ. -->",
        "Every keyword of the OpenFOAM dictionaries the library reads, every closure, and every "
        "section and key of a scene file, with defaults, admissible ranges and meanings, written by "
        f"`{COMMAND}` (`--check` says whether this page is current). How to read the fields the "
        "runs write: [fluidfoam.md](fluidfoam.md).",
        "## OpenFOAM dictionaries",
        "A missing or out-of-range keyword stops the run with a `FOAM FATAL IO ERROR` naming it, its "
        "value and its admissible range.",
        *(dictionary_section(dictionary) for dictionary in DICTIONARIES),
        closure_sections(),
        scene_sections(),
    ]
    return "\n\n".join(parts) + "\n"
