"""restingBox: the smallest scene kind, one folder (README "A new scene kind").

Particles at uniform φ and at rest between two walls, periodic along x, no gravity. Nothing moves:
the exact solution is the state itself, U = 0 and α = φ in every cell, with T = 0 and p the
reference's p(φ, u' = 0, ∇·u = 0): zero below φc, the elastic (π/8) E (φ − φc) above it.

    from compliant_spheres.scenes import register
    import resting_box
    register(resting_box.KIND)          # the one registry line (or add it to scenes/registry.py)

after which `generate`, `run` and `check` take scenes with `kind = "restingBox"`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from compliant_spheres.openfoam.foam_files import dimensions, uniform, write_dictionary, write_field
from compliant_spheres.scenes import SceneKind
from compliant_spheres.scenes.case_files import write_common
from compliant_spheres.scenes.kinds import periodic_column as column

if TYPE_CHECKING:
    from compliant_spheres.openfoam.read import CaseFields
    from compliant_spheres.scenes import Scene

PATCHES = column.ColumnPatches()


@dataclass(frozen=True)
class RestingBox:
    """The [flow] of restingBox: the volume fraction and the gap between the walls."""

    phi: float = 0.5
    gap: float = 0.01  # m

    def __post_init__(self) -> None:
        """The admissible ranges."""
        if not 0.0 <= self.phi < 0.65:
            raise ValueError(f"flow.phi = {self.phi!r} is out of range; admissible: 0 <= phi < 0.65")
        if not self.gap > 0.0:
            raise ValueError(f"flow.gap = {self.gap!r} is out of range; admissible: > 0")

    @property
    def shear_rate(self) -> float:
        """What kappa_star would refer to: none here, so 1/s."""
        return 1.0


def write_case(scene: Scene, case: Path) -> None:
    """blockMeshDict, uniform fields at rest, and the files every kind shares."""
    mesh = column.block_mesh_dict(scene.flow.gap, scene.mesh.cells_across, scene.mesh.cells_along, PATCHES)
    write_dictionary(case / "system" / "blockMeshDict", mesh)
    walls = column.boundary(PATCHES, column.on_walls(PATCHES, {"type": "noSlip"}))
    zero_gradient = column.boundary(PATCHES, column.on_walls(PATCHES, {"type": "zeroGradient"}))
    for phase in ("particles", scene.fluid.phase):
        write_field(case, f"U.{phase}", "vector", dimensions(length=1, time=-1), uniform((0, 0, 0)), walls)
    phi = scene.flow.phi
    write_field(case, "alpha.particles", "scalar", dimensions(), uniform(phi), zero_gradient)
    write_field(case, f"alpha.{scene.fluid.phase}", "scalar", dimensions(), uniform(1 - phi), zero_gradient)
    column.write_temperatures(case, PATCHES, scene.fluid.phase)
    column.write_pressure_and_model_fields(case, PATCHES)
    write_common(scene, case, gravity=(0.0, 0.0, 0.0))


@dataclass(frozen=True)
class RestReport:
    """The largest deviation of each field from the resting state."""

    deviations: dict[str, float]
    tolerance: float

    @property
    def passed(self) -> bool:
        """Every deviation within tolerance."""
        return all(value <= self.tolerance for value in self.deviations.values())

    def summary(self) -> str:
        """The deviations in one line."""
        return (
            ("pass" if self.passed else "FAIL")
            + "; "
            + ", ".join(f"{k} {v:.1e}" for k, v in self.deviations.items())
        )

    def table(self) -> str:
        """The deviations and the verdict."""
        rows = [f"  {name:6s} {value:.3e}" for name, value in self.deviations.items()]
        return "\n".join(["resting box: max deviation from rest", *rows, "PASS" if self.passed else "FAIL"])


def check_rest(case: Path, scene: Scene, fields: CaseFields, tolerance: float = 1e-9) -> RestReport:
    """U, α, T and p of every cell against the resting state (p relative to p_el, or absolute)."""
    exact = scene.reference().evaluate(scene.flow.phi, 0.0, 0.0)
    p_scale = max(float(exact.p), scene.material.rho_p * 1e-12)
    deviations = {
        "U": float(np.abs(fields.U).max()),
        "alpha": float(np.abs(fields.alpha - scene.flow.phi).max()),
        "T": float(np.abs(fields.T - float(exact.T)).max()),
        "p": float(np.abs(fields.p - float(exact.p)).max() / p_scale),
    }
    return RestReport(deviations, tolerance)


KIND = SceneKind(
    name="restingBox",
    flow=RestingBox,
    write_case=write_case,
    check=check_rest,
    default_tolerance=1e-9,
    exact=True,
)
