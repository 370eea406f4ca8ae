"""What a twoPhaseEulerFoam log says about cost: time per step from its ExecutionTime lines.

OpenFOAM prints `ExecutionTime = <cpu s>  ClockTime = <wall s>` after every time step; the
CPU time has 10 ms resolution, so the time per step is the CPU time from the end of step
`skip` to the last step divided by the steps between (a mean over many steps, not a median
of 10 ms-quantised differences). The first steps are excluded: they carry the start-up
(mesh, fields, library loading, first GAMG agglomeration).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

EXECUTION_TIME = re.compile(r"^ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s")
LINEAR_ITERATIONS = re.compile(r"Solving for (\S+), .*No Iterations (\d+)")
STEP = re.compile(r"^Time = ([0-9.eE+-]+)\s*$")


def execution_times(log: Path) -> np.ndarray:
    """The cumulative CPU time (s) at the end of every time step."""
    lines = Path(log).read_text(errors="replace").splitlines()
    return np.array([float(m.group(1)) for m in map(EXECUTION_TIME.match, lines) if m])


def seconds_per_step(log: Path, skip: int = 5) -> float:
    """Mean CPU seconds per time step after the first `skip` steps."""
    times = execution_times(log)
    if times.size < skip + 2:
        raise ValueError(f"{log}: {times.size} steps logged; need at least skip + 2 = {skip + 2}")
    return (
        float((times[-1] - times[skip - 1]) / (times.size - skip))
        if skip > 0
        else float(times[-1] / times.size)
    )


def linear_iterations_per_step(log: Path, skip: int = 5, field: str | None = None) -> float:
    """Mean linear-solver iterations per time step after the first `skip` steps (all fields, or one)."""
    per_step: list[int] = []
    for line in Path(log).read_text(errors="replace").splitlines():
        if STEP.match(line):
            per_step.append(0)
            continue
        match = LINEAR_ITERATIONS.search(line)
        if match and per_step and (field is None or match.group(1) == field):
            per_step[-1] += int(match.group(2))
    counted = per_step[skip:]
    return float(np.mean(counted)) if counted else float("nan")
