"""homogeneousShear: plane Couette flow at uniform φ, checked cell by cell against the reference."""

from ...kind import SceneKind
from .case import CouetteFlow, write_case
from .check import TOLERANCE, check_homogeneous_shear

KIND = SceneKind(
    name="homogeneousShear",
    flow=CouetteFlow,
    write_case=write_case,
    check=check_homogeneous_shear,
    default_tolerance=TOLERANCE,
    exact=True,
    homogeneous_state=lambda scene: (scene.flow.phi, scene.flow.shear_rate),
    cell_size=lambda scene: scene.flow.gap / scene.mesh.cells_across,
    conduction=True,
)
