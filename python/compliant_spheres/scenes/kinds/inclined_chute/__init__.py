"""inclinedChute: a layer flowing down a bumpy incline under air, checked against the 1-D solution
of the same rheology (φ, u, T and p across the layer)."""

from ...kind import SceneKind
from .case import ChuteFlow, write_case
from .check import TOLERANCE, compare_case

KIND = SceneKind(
    name="inclinedChute",
    flow=ChuteFlow,
    write_case=write_case,
    check=compare_case,
    default_tolerance=TOLERANCE,
    cell_size=lambda scene: scene.flow.height / scene.mesh.cells_across,
    conduction=True,
    flow_length=lambda scene: (scene.flow.depth, "flow.depth, the layer's depth"),
)
