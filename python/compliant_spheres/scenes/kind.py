"""The interface every scene kind provides (one folder under scenes/kinds/, one line in registry.py).

The pipeline, `check`, the hard cases and the DEM call these members; none of them compares kind
names. A kind's folder owns its [flow] schema, its one case writer and its check against its
reference (exact solution, 1-D solution or static bed), if it has one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from ..openfoam.read import CaseFields
    from ..openfoam.run import RunRecord
    from .schema import Scene


class KindReport(Protocol):
    """What a kind's check returns: a verdict, a table for the terminal, one line for summaries."""

    @property
    def passed(self) -> bool:
        """Whether every criterion of the check holds."""

    def table(self) -> str:
        """The compared figures, for the terminal."""

    def summary(self) -> str:
        """One line, for tables of many cases."""


@dataclass(frozen=True)
class SceneKind:
    """What the harness knows of one kind of scene."""

    name: str  # scene.kind in the scene file
    flow: type  # the [flow] dataclass: validates itself, has .shear_rate (what kappa_star refers to)
    write_case: Callable[[Scene, Path], None]  # every file of the case but the marker and scene.toml
    # (case, scene, fields of the checked time, tolerance) -> report; None: nothing to check against
    check: Callable[[Path, Scene, CaseFields, float], KindReport] | None = None
    default_tolerance: float = 1e-4  # the check's tolerance when none is given
    exact: bool = False  # the check is exact (every cell against the reference): run checks every run
    # (φ, u') of the one homogeneous simple-shear state the scene describes (what a DEM can run)
    homogeneous_state: Callable[[Scene], tuple[float, float]] | None = None
    validate: Callable[[Scene], None] | None = None  # checks across sections (ValueError naming the key)
    cell_size: Callable[[Scene], float] | None = None  # the smallest cell's size [m] (elastic time step)
    conduction: bool = False  # its case writer writes 0/Theta.particles (T's boundary conditions, issue 30)
    # the flow's smallest width [m] and what it is (a chute's depth, a silo's orifice): the [plan]
    # length of conduction's verdict when the scene's [plan] gives none (model/planner.py)
    flow_length: Callable[[Scene], tuple[float, str]] | None = None
    # (case, scene, progress, mesh) -> RunRecord: a kind whose run has stages of its own (the silo
    # opens its orifice mid-run); None: openfoam.run.run_case (mesh, solve to end_time)
    run: Callable[..., RunRecord] | None = None
