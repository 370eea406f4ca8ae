"""The scene kind `fluidisedBed`: Debian's twoPhaseEulerFoam fluidisedBed geometry as a scene.

The geometry, boundary conditions and initial bed (0/ and system/blockMeshDict of the example,
α = 0.55 below y = 0.5 m) come from Debian's example via fluidised_bed.py; the harness writes
the rest (constant/, controlDict, schemes, solution) as for every kind, with our model and the
scene's material and effects. [mesh] cells_across is the cells across the 0.15 m width (x),
cells_along the cells up the 1 m column (y).

For the side-by-side comparison with Debian's stock kinetic theory, the tutorial uses
`prepare_fluidised_bed` for both runs instead (Debian's own constant/ and system/ files for both).
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from . import fluidised_bed

if TYPE_CHECKING:
    from .scene import Scene

GRAVITY = (0.0, -9.81, 0.0)  # constant/g of the example


@dataclass(frozen=True)
class FluidisedBedFlow:
    """The [flow] of fluidisedBed: the air's inlet velocity and a characteristic shear rate."""

    inlet_velocity: float = 0.25  # m/s, interstitialInletVelocity of the example (up, +y)
    characteristic_shear_rate: float = 10.0  # 1/s: for κ* (kappa_star in [material]) only

    def __post_init__(self) -> None:
        """The admissible ranges."""
        if not self.inlet_velocity >= 0.0:
            raise ValueError(
                f"flow.inlet_velocity = {self.inlet_velocity!r} is out of range; admissible: >= 0"
            )
        if not self.characteristic_shear_rate > 0.0:
            raise ValueError(
                f"flow.characteristic_shear_rate = {self.characteristic_shear_rate!r} is out of range; "
                "admissible: > 0"
            )

    @property
    def shear_rate(self) -> float:
        """The u' at which kappa_star is given."""
        return self.characteristic_shear_rate


def _set_inlet_velocity(case: Path, velocity: float) -> None:
    """0/U.air: the inlet's interstitial velocity (and the initial field) up the column."""
    field = ParsedParameterFile(str(case / "0" / "U.air"))
    value = f"uniform (0 {velocity!r} 0)"
    field["internalField"] = value
    field["boundaryField"]["inlet"]["inletVelocity"] = value
    field["boundaryField"]["inlet"]["value"] = value
    field.writeFile()


def write_geometry_and_fields(scene: Scene, case: Path) -> tuple[float, float, float]:
    """0/ and system/blockMeshDict from Debian's example, sized by [mesh]; return the gravity vector."""
    case = Path(case)
    source = fluidised_bed.example_path()
    if not (source / "0").is_dir():
        raise FileNotFoundError(f"{source} is missing: ./Allwmake extracts it from Debian's source package")
    shutil.copytree(source / "0", case / "0", dirs_exist_ok=True)
    (case / "0" / "alpha.particles.gz").unlink(missing_ok=True)
    (case / "0" / "Theta.particles").unlink(missing_ok=True)  # our T is local: not read
    (case / "system").mkdir(parents=True, exist_ok=True)
    for name in ("blockMeshDict", "setFieldsDict"):
        shutil.copyfile(source / "system" / name, case / "system" / name)
    fluidised_bed.set_cells(case, (scene.mesh.cells_across, scene.mesh.cells_along))
    fluidised_bed.write_initial_alpha(case)
    _set_inlet_velocity(case, scene.flow.inlet_velocity)
    return GRAVITY
