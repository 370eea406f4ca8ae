"""Read a finished case's fields with fluidfoam."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fluidfoam import readscalar, readvector

SCALARS = {
    "alpha": "alpha.particles",
    "T": "Theta.particles",
    "p": "pParticle.particles",
    "nut": "nut.particles",
    "L": "correlationLength.particles",
    "regime": "regime.particles",
    "pPrime": "pPrime.particles",
}
NUMBER = re.compile(r"^[0-9.eE+-]+$")


@dataclass
class CaseFields:
    """Cell values of the particle phase at one time."""

    time: str
    alpha: np.ndarray
    U: np.ndarray  # (3, cells)
    T: np.ndarray
    p: np.ndarray
    nut: np.ndarray
    L: np.ndarray
    regime: np.ndarray
    pPrime: np.ndarray


def latest_time(case: Path) -> str:
    """The latest time folder of a case (not 0)."""
    times = [
        d.name for d in Path(case).iterdir() if d.is_dir() and NUMBER.match(d.name) and float(d.name) > 0
    ]
    if not times:
        raise FileNotFoundError(f"{case} has no time folder after 0: the run did not write results")
    return max(times, key=float)


def _cells(values: np.ndarray, count: int, name: str) -> np.ndarray:
    """A uniform field comes back as one value; expand it to every cell."""
    values = np.atleast_1d(np.asarray(values, dtype=float))
    if values.size == 1:
        return np.full(count, values[0])
    if values.size != count:
        # fluidfoam 0.3.1 reads no values from OpenFOAM's one-line short lists (<= 10 cells)
        raise ValueError(
            f"{name}: read {values.size} values for {count} cells (fluidfoam cannot read fields of "
            "10 cells or fewer, which OpenFOAM writes on one line: use a larger mesh)"
        )
    return values


def read_fields(case: Path, time: str | None = None) -> CaseFields:
    """alpha, U, T, p, nut, L, regime and pPrime of the particles at a time (default: latest)."""
    case = Path(case)
    time = time or latest_time(case)
    velocity = np.atleast_2d(readvector(str(case), time, "U.particles", verbose=False))
    count = velocity.shape[1]
    if count == 0:
        raise ValueError(
            f"U.particles: no values read from {case}/{time} (fluidfoam cannot read fields of 10 "
            "cells or fewer, which OpenFOAM writes on one line: use a larger mesh)"
        )
    values = {
        key: _cells(readscalar(str(case), time, name, verbose=False), count, name)
        for key, name in SCALARS.items()
    }
    return CaseFields(time=time, U=velocity, **values)
