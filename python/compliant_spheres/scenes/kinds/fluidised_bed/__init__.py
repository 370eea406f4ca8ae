"""fluidisedBed: Debian's twoPhaseEulerFoam fluidisedBed example (glass beads in air blown up a
column) with compliantSpheres or the stock kineticTheory; measured by its bed history (history.py),
no exact reference."""

from ...kind import SceneKind
from .case import validate, write_case
from .flow import FluidisedBedFlow

KIND = SceneKind(name="fluidisedBed", flow=FluidisedBedFlow, write_case=write_case, validate=validate)
