"""The scene kind `siloDischarge`: a 2-D flat-bottomed silo emptying through a slot in its floor.

x: horizontal, from the silo's left wall (x = 0) to its right wall (x = width); y: up, from the
silo's floor (y = 0) to its open top (the atmosphere); z: one cell, empty (a plane silo: a slot
orifice, the quasi-2-D silos of Janda, Zuriguel & Maza 2012 and Staron, Lagrée & Popinet 2012).
The orifice, of width D, is centred in the floor. Below it, a collection region as wide as the
silo and `collector_depth` deep, open to the atmosphere at its bottom: the jet falls through it
and leaves the domain.

At t = 0 the fill stands at rest on the closed floor, in the reference's static bed under its
own weight (static_bed.integrate_down: dp/dy = −(ρp − ρf) φ g, the contact network's
p_el = (π/8) E (φ − φc)), or uniform at `phi0`. The orifice is a pair of baffles (patches
`orificeFill`, the floor's, and `orificeJet`, the collector's ceiling's) until `fill_time`, when
the run stitches them into internal faces (OpenFOAM's stitchMesh -perfect; run.py): the orifice
opens. So the fill's base pressure and wall stresses before opening are those the solver holds.

Cells are squares of D/cells_across (`[mesh] cells_across` counts the cells across the orifice;
`cells_along` is not used); the walls beside the orifice are whole numbers of cells wide.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PyFoam.Basics.DataStructures import Field

from ....model import Effects
from ....openfoam.foam_files import dimensions, uniform, write_dictionary, write_field
from ...case_files import write_common
from ...schema import MAX_CELLS
from ..periodic_column import GAS_PRESSURE, GAS_TEMPERATURE
from ..static_bed import fluid_density, integrate_down
from ..wall_slip import WALL_SLIP_ALPHA_MAX, johnson_jackson_entry

if TYPE_CHECKING:
    from ...schema import Scene

WALLS = ("slip", "noSlip", "JohnsonJackson")  # frictionless | rough | Johnson & Jackson's slip
SILO_WALLS = ("leftWall", "rightWall")
FLOOR = ("floor", "orificeFill")  # the silo's floor beside the orifice, and the orifice's fill side
COLLECTOR_WALLS = ("collectorCeiling", "orificeJet", "collectorWalls")
ATMOSPHERE = ("top", "outlet")  # the silo's open top and the collector's open bottom
PATCHES = (*SILO_WALLS, *FLOOR, *COLLECTOR_WALLS, *ATMOSPHERE)


@dataclass(frozen=True)
class SiloDischarge:
    """The [flow] of siloDischarge: the silo (width, fill, orifice), its walls, the opening."""

    orifice: float = 0.02  # m, D: the slot's width
    width: float | None = None  # m, the silo's width; default 6 D
    fill_height: float | None = None  # m, the fill's initial height; default 6 D
    phi0: float | None = None  # the fill's uniform initial φ; None: the reference's static bed
    walls: str = "slip"  # the silo's side walls: slip (frictionless) | noSlip (rough) | JohnsonJackson
    specularity: float = 0.5  # JohnsonJacksonParticleSlip's coefficient (walls = JohnsonJackson)
    floor: str = "noSlip"  # the silo's floor: noSlip (rough) | slip
    collector_depth: float | None = None  # m, the collection region's depth; default 3 D
    # the room above the fill, a fraction of fill_height; 0: the fill reaches the open top, since at a
    headroom: float = 0.0  # stiff E an empty row above a jammed top leaks grains (docs/hard-cases.md §8)
    fill_time: float = 0.05  # s, how long the fill stands on the closed orifice before it opens
    g: float = 9.81  # m/s², pointing down (−y)

    def __post_init__(self) -> None:
        """The admissible ranges."""
        for key in ("orifice", "fill_time", "g"):
            value = getattr(self, key)
            if not value > 0.0:
                raise ValueError(f"flow.{key} = {value!r} is out of range; admissible: > 0")
        if self.width is not None and not self.width >= 1.5 * self.orifice:
            raise ValueError(
                f"flow.width = {self.width!r} is out of range; admissible: >= 1.5 orifice = "
                f"{1.5 * self.orifice!r}"
            )
        for key in ("fill_height", "collector_depth"):
            value = getattr(self, key)
            if value is not None and not value > 0.0:
                raise ValueError(f"flow.{key} = {value!r} is out of range; admissible: > 0")
        if not 0.0 <= self.headroom <= 10.0:
            raise ValueError(
                f"flow.headroom = {self.headroom!r} is out of range; admissible: 0 <= headroom <= 10"
            )
        if self.phi0 is not None and not 0.0 < self.phi0 < 0.64:
            raise ValueError(f"flow.phi0 = {self.phi0!r} is out of range; admissible: 0 < phi0 < 0.64")
        if self.walls not in WALLS:
            raise ValueError(f"flow.walls = {self.walls!r} is out of range; admissible: {', '.join(WALLS)}")
        if self.floor not in WALLS[:2]:
            raise ValueError(f"flow.floor = {self.floor!r} is out of range; admissible: noSlip, slip")
        if not 0.0 < self.specularity <= 1.0:
            raise ValueError(
                f"flow.specularity = {self.specularity!r} is out of range; admissible: 0 < specularity <= 1"
            )

    @property
    def silo_width(self) -> float:
        """The silo's width: given, or 6 D."""
        return self.width if self.width is not None else 6.0 * self.orifice

    @property
    def fill(self) -> float:
        """The fill's initial height: given, or 6 D."""
        return self.fill_height if self.fill_height is not None else 6.0 * self.orifice

    @property
    def collector(self) -> float:
        """The collection region's depth: given, or 3 D."""
        return self.collector_depth if self.collector_depth is not None else 3.0 * self.orifice

    @property
    def shear_rate(self) -> float:
        """A characteristic rate, (g/D)^½ (what `kappa_star` in [material] refers to)."""
        return math.sqrt(self.g / self.orifice)


@dataclass(frozen=True)
class SiloMesh:
    """The square cells of a silo: their size and counts (silo above the floor, collector below)."""

    cell: float  # m
    side: int  # cells across the floor on each side of the orifice
    orifice: int  # cells across the orifice
    silo_rows: int  # rows above the floor
    collector_rows: int  # rows below it

    @property
    def nx(self) -> int:
        """Cells across the silo."""
        return 2 * self.side + self.orifice

    @property
    def width(self) -> float:
        """The silo's width as meshed (whole cells)."""
        return self.nx * self.cell

    @property
    def cells(self) -> int:
        """Every cell of the case."""
        return self.nx * (self.silo_rows + self.collector_rows)

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """x and y of every cell centre in blockMesh's order (by block: see block_mesh_dict)."""
        xs, ys = [], []
        for rows, y0 in ((self.collector_rows, -self.collector_rows * self.cell), (self.silo_rows, 0.0)):
            spans = ((0, self.side), (self.side, self.orifice), (self.side + self.orifice, self.side))
            for first, count in spans:
                x = (first + np.arange(count) + 0.5) * self.cell
                y = y0 + (np.arange(rows) + 0.5) * self.cell
                xs.append(np.tile(x, rows))
                ys.append(np.repeat(y, count))
        return np.concatenate(xs), np.concatenate(ys)


def silo_mesh(scene: Scene) -> SiloMesh:
    """Square cells of D/cells_across: the walls beside the orifice and the rows rounded to whole cells."""
    flow = scene.flow
    orifice = scene.mesh.cells_across
    cell = flow.orifice / orifice
    side = max(1, round((flow.silo_width - flow.orifice) / (2.0 * cell)))
    rows = math.ceil(flow.fill * (1.0 + flow.headroom) / cell - 1e-9)
    collector = max(2, math.ceil(flow.collector / cell - 1e-9))
    return SiloMesh(cell, side, orifice, rows, collector)


def block_mesh_dict(mesh: SiloMesh) -> dict:
    """system/blockMeshDict: three blocks across the silo and three across the collector, the floor
    (y = 0) twice, once for each (its vertices apart, so no face is shared: the orifice is a baffle)."""
    xs = [0.0, mesh.side * mesh.cell, (mesh.side + mesh.orifice) * mesh.cell, mesh.width]
    levels = [-mesh.collector_rows * mesh.cell, 0.0, 0.0, mesh.silo_rows * mesh.cell]
    depth = mesh.cell
    vertices = [f"({x!r} {y!r} {z!r})" for z in (0.0, depth) for y in levels for x in xs]

    def v(i: int, j: int, k: int) -> int:
        """The vertex at x index i, level j (0 bottom, 1 collector top, 2 silo floor, 3 top), z k."""
        return k * 16 + j * 4 + i

    def hexahedron(i: int, j: int) -> list[int]:
        """The 8 vertices of the block between x indices i, i+1 and levels j, j+1."""
        return [
            v(i, j, 0),
            v(i + 1, j, 0),
            v(i + 1, j + 1, 0),
            v(i, j + 1, 0),
            v(i, j, 1),
            v(i + 1, j, 1),
            v(i + 1, j + 1, 1),
            v(i, j + 1, 1),
        ]

    counts = (mesh.side, mesh.orifice, mesh.side)
    blocks = []
    for j, rows in ((0, mesh.collector_rows), (2, mesh.silo_rows)):
        for i, nx in enumerate(counts):
            corners = " ".join(str(n) for n in hexahedron(i, j))
            blocks.append(f"hex ({corners}) ({nx} {rows} 1) simpleGrading (1 1 1)")

    def face(a: tuple[int, int], b: tuple[int, int]) -> str:
        """The face between the points a and b (x index, level) of the front plane, through z."""
        return f"({v(*a, 0)} {v(*b, 0)} {v(*b, 1)} {v(*a, 1)})"

    def wall(faces: list[str]) -> dict:
        return {"type": "wall", "faces": faces}

    boundary = [
        "leftWall",
        wall([face((0, 2), (0, 3))]),
        "rightWall",
        wall([face((3, 3), (3, 2))]),
        "floor",
        wall([face((1, 2), (0, 2)), face((3, 2), (2, 2))]),
        "orificeFill",
        wall([face((2, 2), (1, 2))]),
        "collectorCeiling",
        wall([face((0, 1), (1, 1)), face((2, 1), (3, 1))]),
        "orificeJet",
        wall([face((1, 1), (2, 1))]),
        "collectorWalls",
        wall([face((0, 1), (0, 0)), face((3, 0), (3, 1))]),
        "top",
        {"type": "patch", "faces": [face((i + 1, 3), (i, 3)) for i in range(3)]},
        "outlet",
        {"type": "patch", "faces": [face((i, 0), (i + 1, 0)) for i in range(3)]},
        "frontAndBack",
        {
            "type": "empty",
            "faces": [
                f"({' '.join(str(n) for n in reversed(hexahedron(i, j)[:4]))})"
                for j in (0, 2)
                for i in range(3)
            ]
            + [f"({' '.join(str(n) for n in hexahedron(i, j)[4:])})" for j in (0, 2) for i in range(3)],
        },
    ]
    return {
        "convertToMeters": 1,
        "vertices": vertices,
        "blocks": blocks,
        "edges": [],
        "boundary": boundary,
        "mergePatchPairs": [],
    }


def initial_alpha(scene: Scene, mesh: SiloMesh) -> np.ndarray:
    """The fill: the reference's static bed below fill_height (or φ0 uniform), each cell its covered
    share (the fill's top need not lie on a face); the collector and the headroom empty."""
    _, y = mesh.centres()
    top = scene.flow.fill
    covered = np.clip((top - (y - 0.5 * mesh.cell)) / mesh.cell, 0.0, 1.0) * (y > 0.0)
    if scene.flow.phi0 is not None:
        return scene.flow.phi0 * covered
    phi, _ = integrate_down(scene, top, np.clip(y, 0.0, top))
    onset = float(scene.reference().network_onset_phi)  # the static bed's φ at its free top
    return covered * np.where(y <= top, phi, onset)


def boundary(entries: dict[str, dict]) -> dict:
    """A boundaryField with the given patch entries and the empty front and back."""
    return {**entries, "frontAndBack": {"type": "empty"}}


def wall_velocity(kind: str, specularity: float) -> dict:
    """A particle wall: frictionless (slip), rough (noSlip) or Johnson & Jackson's slip."""
    if kind == "JohnsonJackson":
        return johnson_jackson_entry(specularity)
    return {"type": kind}


def particle_velocity_boundary(flow: SiloDischarge) -> dict:
    """The side walls and floor as the scene says, the closed orifice's baffles as the floor, smooth
    collector walls; the atmosphere lets grains out and none in (inletOutlet with inflow 0)."""
    entries = {wall: wall_velocity(flow.walls, flow.specularity) for wall in SILO_WALLS}
    entries |= {patch: {"type": flow.floor} for patch in FLOOR}
    entries |= {patch: {"type": "slip"} for patch in COLLECTOR_WALLS}
    at_rest = uniform((0, 0, 0))
    outflow = {"type": "inletOutlet", "phi": "phi.particles", "inletValue": at_rest, "value": at_rest}
    entries |= {patch: dict(outflow) for patch in ATMOSPHERE}
    return boundary(entries)


def atmosphere_pressures(scene: Scene, mesh: SiloMesh) -> dict[str, float]:
    """The static pressure of each open patch: GAS_PRESSURE at the top, the fluid's hydrostatic
    column more at the outlet (else the fluid would flow down the silo by itself)."""
    drop = fluid_density(scene) * scene.flow.g * (mesh.silo_rows + mesh.collector_rows) * mesh.cell
    return {"top": GAS_PRESSURE, "outlet": GAS_PRESSURE + drop}


def initial_pressure(scene: Scene, mesh: SiloMesh) -> np.ndarray:
    """The fluid's hydrostatic pressure in every cell, GAS_PRESSURE at the open top: a uniform start
    sets the fluid flowing down into the fill by its own weight, and across a jammed top that flow
    lifts grains out of it (the α equation's relative flux upwinds the grains from below)."""
    _, y = mesh.centres()
    return GAS_PRESSURE + fluid_density(scene) * scene.flow.g * (mesh.silo_rows * mesh.cell - y)


def write_fields(scene: Scene, case: Path, mesh: SiloMesh) -> None:
    """0/: the fill at rest in still fluid; the open patches at the atmosphere's pressure."""
    walls = (*SILO_WALLS, *FLOOR, *COLLECTOR_WALLS)
    alpha = initial_alpha(scene, mesh)
    velocity = dimensions(length=1, time=-1)
    at_rest = uniform((0, 0, 0))
    fluid = scene.fluid.phase
    write_field(case, "U.particles", "vector", velocity, at_rest, particle_velocity_boundary(scene.flow))
    fluid_u = {wall: {"type": "noSlip"} for wall in walls}
    fluid_u |= {
        patch: {"type": "pressureInletOutletVelocity", "phi": f"phi.{fluid}", "value": at_rest}
        for patch in ATMOSPHERE
    }
    write_field(case, f"U.{fluid}", "vector", velocity, at_rest, boundary(fluid_u))
    particles_alpha = {patch: {"type": "zeroGradient"} for patch in walls}
    particles_alpha |= {
        patch: {"type": "inletOutlet", "phi": "phi.particles", "inletValue": uniform(0), "value": uniform(0)}
        for patch in ATMOSPHERE
    }
    fluid_alpha = {patch: {"type": "zeroGradient"} for patch in walls}
    fluid_alpha |= {
        patch: {"type": "inletOutlet", "phi": f"phi.{fluid}", "inletValue": uniform(1), "value": uniform(1)}
        for patch in ATMOSPHERE
    }
    for name, values, entries in (
        ("alpha.particles", alpha, particles_alpha),
        (f"alpha.{fluid}", 1.0 - alpha, fluid_alpha),
    ):
        field = Field([float(v) for v in values], name="List<scalar>")
        write_field(case, name, "scalar", dimensions(), field, boundary(entries))
    temperature = dimensions(temperature=1)
    zero_gradient = boundary({patch: {"type": "zeroGradient"} for patch in PATCHES})
    write_field(case, "T.particles", "scalar", temperature, uniform(GAS_TEMPERATURE), zero_gradient)
    outflow_t = {"type": "inletOutlet", "phi": f"phi.{fluid}", "inletValue": uniform(GAS_TEMPERATURE)}
    fluid_t = {wall: {"type": "zeroGradient"} for wall in walls} | {p: dict(outflow_t) for p in ATMOSPHERE}
    write_field(case, f"T.{fluid}", "scalar", temperature, uniform(GAS_TEMPERATURE), boundary(fluid_t))
    pressure = dimensions(mass=1, length=-1, time=-2)
    gas = uniform(GAS_PRESSURE)
    calculated = boundary({patch: {"type": "calculated", "value": gas} for patch in PATCHES})
    hydrostatic = Field([float(v) for v in initial_pressure(scene, mesh)], name="List<scalar>")
    write_field(case, "p", "scalar", pressure, hydrostatic, calculated)
    p_rgh = {wall: {"type": "fixedFluxPressure", "value": gas} for wall in walls}
    for patch, value in atmosphere_pressures(scene, mesh).items():
        p_rgh[patch] = {"type": "prghPressure", "p": uniform(value), "value": uniform(value)}
    write_field(case, "p_rgh", "scalar", pressure, gas, boundary(p_rgh))
    zero = boundary({patch: {"type": "calculated", "value": uniform(0)} for patch in PATCHES})
    write_field(case, "nut.particles", "scalar", dimensions(length=2, time=-1), uniform(0), zero)
    write_field(case, "alphat.particles", "scalar", dimensions(mass=1, length=-1, time=-1), uniform(0), zero)


def write_granular_temperature(case: Path) -> None:
    """0/Theta.particles for the conduction effect: T = 0 in the fill at rest, no flux through any
    patch (the walls adiabatic: a smooth wall neither feeds nor drains T; the open patches pass
    only what the grains carry out)."""
    adiabatic = boundary({patch: {"type": "zeroGradient"} for patch in PATCHES})
    write_field(case, "Theta.particles", "scalar", dimensions(length=2, time=-2), uniform(0), adiabatic)


def write_case(scene: Scene, case: Path) -> None:
    """blockMeshDict, the 0/ fields and the common files; gravity (0, −g, 0); the
    controlDict ends at fill_time (run.py opens the orifice there and carries on to end_time)."""
    mesh = silo_mesh(scene)
    write_dictionary(case / "system" / "blockMeshDict", block_mesh_dict(mesh))
    write_fields(scene, case, mesh)
    if Effects.parse(scene.model.effects).conduction:
        write_granular_temperature(case)
    slip = WALL_SLIP_ALPHA_MAX if scene.flow.walls == "JohnsonJackson" else None
    write_common(scene, case, gravity=(0.0, -scene.flow.g, 0.0), wall_slip_alpha_max=slip)


def validate(scene: Scene) -> None:
    """Across sections: the cell count, fill_time within the run, serial runs only (the opening
    stitches the mesh, which a decomposed case would have to reconstruct first)."""
    mesh = silo_mesh(scene)
    if mesh.cells > MAX_CELLS:
        raise ValueError(
            f"mesh.cells_across = {scene.mesh.cells_across} is out of range: the silo would have "
            f"{mesh.cells} cells; admissible: <= {MAX_CELLS}"
        )
    if not scene.flow.fill_time < scene.numerics.end_time:
        raise ValueError(
            f"flow.fill_time = {scene.flow.fill_time!r} is out of range; admissible: < numerics.end_time "
            f"= {scene.numerics.end_time!r}"
        )
    steps = scene.flow.fill_time / scene.numerics.delta_t
    if not scene.numerics.adaptive and abs(steps - round(steps)) > 1e-9 * steps:
        raise ValueError(
            f"flow.fill_time = {scene.flow.fill_time!r} is out of range: {steps:.6g} steps of "
            "numerics.delta_t; admissible: a whole number of steps (the orifice opens on a written time)"
        )
    interval = scene.numerics.write_interval or scene.numerics.end_time
    writes = scene.flow.fill_time / interval
    if round(writes) < 1 or abs(writes - round(writes)) > 1e-9 * writes:
        raise ValueError(
            f"flow.fill_time = {scene.flow.fill_time!r} is out of range: {writes:.6g} write intervals; "
            "admissible: a whole number of numerics.write_interval (the fill ends on a written time, and "
            "OpenFOAM counts the discharge's written times from there)"
        )
    if scene.parallel.ranks != 1:
        raise ValueError(
            f"parallel.ranks = {scene.parallel.ranks} is out of range for siloDischarge; admissible: 1 "
            "(the orifice opens by stitching the serial mesh)"
        )
