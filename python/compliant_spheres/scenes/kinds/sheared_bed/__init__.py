"""shearedBed: a packed bed under gravity sheared by its top wall; checked: its jammed plug holds still."""

from ...kind import SceneKind
from .case import ShearedBed, write_case
from .check import TOLERANCE, check_plug

KIND = SceneKind(
    name="shearedBed",
    flow=ShearedBed,
    write_case=write_case,
    check=check_plug,
    default_tolerance=TOLERANCE,
    cell_size=lambda scene: scene.flow.gap / scene.mesh.cells_across,
    conduction=True,
)
