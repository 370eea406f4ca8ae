"""The geometry the 1-D scene kinds share: a column of square cells between two walls.

x: along the flow, periodic (a cyclic pair); y: across, from the bottom wall to the top;
z: one cell, empty. homogeneousShear, inclinedChute, settlingColumn and shearedBed are this
column with their own patch names, initial fields and gravity.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from PyFoam.Basics.DataStructures import Field

from ...openfoam.foam_files import dimensions, uniform, write_field

GAS_PRESSURE = 1e5  # Pa: the initial p and p_rgh of the fluid (the perfect-gas air or a liquid)
GAS_TEMPERATURE = 300.0  # K: both phases, uniform (the runs are isothermal)


@dataclass(frozen=True)
class ColumnPatches:
    """The names of the column's walls and of its periodic pair."""

    bottom: str = "bottom"
    top: str = "top"
    upstream: str = "inlet"
    downstream: str = "outlet"

    @property
    def walls(self) -> tuple[str, str]:
        """The two walls, bottom first."""
        return (self.bottom, self.top)


def block_mesh_dict(height: float, cells_across: int, cells_along: int, patches: ColumnPatches) -> dict:
    """system/blockMeshDict: cells_along × cells_across × 1 square cells, `height` across."""
    size = height / cells_across
    width = size * cells_along
    corners = [(0, 0), (width, 0), (width, height), (0, height)]
    return {
        "convertToMeters": 1,
        "vertices": [f"({x!r} {y!r} {z!r})" for z in (0, size) for x, y in corners],
        "blocks": [f"hex (0 1 2 3 4 5 6 7) ({cells_along} {cells_across} 1) simpleGrading (1 1 1)"],
        "edges": [],
        "boundary": [
            patches.bottom,
            {"type": "wall", "faces": ["(0 1 5 4)"]},
            patches.top,
            {"type": "wall", "faces": ["(3 7 6 2)"]},
            patches.upstream,
            {"type": "cyclic", "neighbourPatch": patches.downstream, "faces": ["(0 4 7 3)"]},
            patches.downstream,
            {"type": "cyclic", "neighbourPatch": patches.upstream, "faces": ["(1 2 6 5)"]},
            "frontAndBack",
            {"type": "empty", "faces": ["(0 3 2 1)", "(4 5 6 7)"]},
        ],
        "mergePatchPairs": [],
    }


def cell_centres_y(height: float, cells_across: int, cells_along: int) -> np.ndarray:
    """y of every cell centre in blockMesh's order (x fastest, then y)."""
    return np.repeat((np.arange(cells_across) + 0.5) * height / cells_across, cells_along)


def boundary(patches: ColumnPatches, walls: dict[str, Any]) -> dict[str, Any]:
    """A boundaryField: the given wall entries, cyclic along the flow, empty front and back."""
    return {
        **walls,
        patches.upstream: {"type": "cyclic"},
        patches.downstream: {"type": "cyclic"},
        "frontAndBack": {"type": "empty"},
    }


def on_walls(patches: ColumnPatches, entry: dict[str, Any]) -> dict[str, Any]:
    """The same entry on both walls."""
    return {wall: dict(entry) for wall in patches.walls}


def write_temperatures(case: Path, patches: ColumnPatches, fluid: str) -> None:
    """T.particles and T.<fluid>: uniform, insulated walls."""
    for phase in ("particles", fluid):
        write_field(
            case,
            f"T.{phase}",
            "scalar",
            dimensions(temperature=1),
            uniform(GAS_TEMPERATURE),
            boundary(patches, on_walls(patches, {"type": "zeroGradient"})),
        )


def write_granular_temperature(
    case: Path, patches: ColumnPatches, values: list[float] | float, walls: dict[str, Any]
) -> None:
    """0/Theta.particles for the conduction effect: T in the cells (m²/s²) and its wall conditions."""
    internal = uniform(values) if isinstance(values, float) else Field(values, name="List<scalar>")
    write_field(
        case, "Theta.particles", "scalar", dimensions(length=2, time=-2), internal, boundary(patches, walls)
    )


def write_pressure_and_model_fields(case: Path, patches: ColumnPatches) -> None:
    """p, p_rgh (fixedFluxPressure walls), and the nut/alphat the particle model's base classes read."""
    pressure = dimensions(mass=1, length=-1, time=-2)
    walls_p = on_walls(patches, {"type": "calculated", "value": uniform(GAS_PRESSURE)})
    write_field(case, "p", "scalar", pressure, uniform(GAS_PRESSURE), boundary(patches, walls_p))
    walls_rgh = on_walls(patches, {"type": "fixedFluxPressure", "value": uniform(GAS_PRESSURE)})
    write_field(case, "p_rgh", "scalar", pressure, uniform(GAS_PRESSURE), boundary(patches, walls_rgh))
    calculated = boundary(patches, on_walls(patches, {"type": "calculated", "value": uniform(0)}))
    write_field(case, "nut.particles", "scalar", dimensions(length=2, time=-1), uniform(0), calculated)
    write_field(
        case, "alphat.particles", "scalar", dimensions(mass=1, length=-1, time=-1), uniform(0), calculated
    )
