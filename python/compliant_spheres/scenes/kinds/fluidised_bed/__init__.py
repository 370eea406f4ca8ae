"""fluidisedBed: Debian's twoPhaseEulerFoam fluidisedBed example (glass beads in air blown up a
column) with compliantSpheres or the stock kineticTheory; measured by its bed history (history.py),
no exact reference."""

from ...kind import SceneKind
from .case import validate, write_case
from .flow import FluidisedBedFlow

KIND = SceneKind(
    name="fluidisedBed",
    flow=FluidisedBedFlow,
    write_case=write_case,
    validate=validate,
    # the example's 0.15 m × 1 m column on [mesh] cells
    cell_size=lambda scene: min(0.15 / scene.mesh.cells_across, 1.0 / scene.mesh.cells_along),
)
