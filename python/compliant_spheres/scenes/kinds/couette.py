"""The Couette geometry that homogeneousShear and shearedBed share: walls `flow.gap` apart across y,
periodic along x, one empty cell in z."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from . import periodic_column as column
from .periodic_column import ColumnPatches

if TYPE_CHECKING:
    from ..schema import Scene

PATCHES = ColumnPatches()  # bottom, top, inlet/outlet


def block_mesh_dict(scene: Scene) -> dict:
    """system/blockMeshDict: square cells, cells_along × cells_across × 1."""
    return column.block_mesh_dict(scene.flow.gap, scene.mesh.cells_across, scene.mesh.cells_along, PATCHES)


def cell_centres_y(scene: Scene) -> np.ndarray:
    """y of every cell centre in blockMesh's order (x fastest, then y)."""
    return column.cell_centres_y(scene.flow.gap, scene.mesh.cells_across, scene.mesh.cells_along)


def boundary(walls: dict) -> dict:
    """A boundaryField: given wall entries, cyclic inlet/outlet, empty front and back."""
    return column.boundary(PATCHES, walls)
