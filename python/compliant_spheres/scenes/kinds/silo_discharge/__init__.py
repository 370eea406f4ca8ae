"""siloDischarge: a 2-D flat-bottomed silo whose orifice opens at fill_time; measured by the
fill's base pressure and wall stresses before opening, the discharge rate W(t) through the
orifice, its steady window, and the fill's volume balance."""

from ...kind import SceneKind
from .case import SiloDischarge, validate, write_case
from .check import WEIGHT_TOLERANCE, check_silo
from .run import run_silo

KIND = SceneKind(
    name="siloDischarge",
    flow=SiloDischarge,
    write_case=write_case,
    check=check_silo,
    default_tolerance=WEIGHT_TOLERANCE,
    validate=validate,
    cell_size=lambda scene: scene.flow.orifice / scene.mesh.cells_across,
    run=run_silo,
    conduction=True,
    flow_length=lambda scene: (scene.flow.orifice, "flow.orifice, the converging flow's width D"),
)
