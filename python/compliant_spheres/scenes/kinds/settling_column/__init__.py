"""settlingColumn: a closed column of particles settling in air into a packed, elastically loaded
bed, checked against the reference's static elastic bed (φ(y), its slope, the bed top)."""

from ...kind import SceneKind
from .case import SettlingColumn, write_case
from .check import PHI_TOLERANCE, compare_bed

KIND = SceneKind(
    name="settlingColumn",
    flow=SettlingColumn,
    write_case=write_case,
    check=compare_bed,
    default_tolerance=PHI_TOLERANCE,
    cell_size=lambda scene: scene.flow.height / scene.mesh.cells_across,
    conduction=True,
)
