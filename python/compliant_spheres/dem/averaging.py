"""From LAMMPS' thermo lines to p*, s*, s/p, T* and Z with block-averaged error bars.

Each thermo line of in.shear is one sample: the mean of the pressure tensor, T and the
coordination number over the preceding `sample_steps` steps. Samples are correlated over a
fraction of a unit of strain, so the error bar of a mean is that of the means of blocks of
`block_strain` (≥ the correlation strain): σ_mean = std(block means)/sqrt(n_blocks)
(Flyvbjerg & Petersen 1989, J. Chem. Phys. 91, 461).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from .lammps_input import SAMPLE_COLUMNS, temperature_star

QUANTITIES: tuple[str, ...] = ("p_star", "s_star", "ratio", "T_star", "coordination")


@dataclass(frozen=True)
class Samples:
    """The samples of a run, one row per thermo line (strain = u' t)."""

    strain: np.ndarray
    p_star: np.ndarray
    s_star: np.ndarray
    T_star: np.ndarray
    coordination: np.ndarray
    min_distance: np.ndarray

    @property
    def ratio(self) -> np.ndarray:
        """s/p of each sample."""
        return self.s_star / self.p_star


@dataclass(frozen=True)
class Mean:
    """A block-averaged mean and its error bar (one standard error)."""

    value: float
    error: float


def read_thermo(log: Path, first_step: int) -> np.ndarray:
    """The rows (step, time, SAMPLE_COLUMNS…) of a shear log after `first_step` (complete samples)."""
    rows = []
    width = 2 + len(SAMPLE_COLUMNS) + 1  # step, time, samples…, cpu
    header_seen = False
    for line in Path(log).read_text(errors="replace").splitlines():
        fields = line.split()
        if fields[:2] == ["Step", "Time"]:
            header_seen = True
            continue
        if not header_seen or len(fields) != width or not fields[0].isdigit():
            continue
        try:
            values = [float(field) for field in fields]
        except ValueError:
            continue
        last = rows[-1][0] if rows else first_step
        if values[0] > last:  # `run 0` before write_restart repeats the last step: keep the first
            rows.append(values[: width - 1])
    return np.array(rows, dtype=float).reshape(-1, width - 1)


def samples_from_rows(rows: np.ndarray, time_step: float) -> Samples:
    """Reduced quantities of the thermo rows: strain = step·dt (u' = 1), p = tr(P)/3, s = −P_xy, T* = T/m."""
    pxx, pyy, pzz, pxy, temp, coordination, min_distance = rows[:, 2:].T
    return Samples(
        strain=rows[:, 0] * time_step,  # LAMMPS' Time restarts at 0 after read_restart
        p_star=(pxx + pyy + pzz) / 3.0,
        s_star=-pxy,
        T_star=temperature_star(temp),
        coordination=coordination,
        min_distance=min_distance,
    )


def after(samples: Samples, strain: float) -> Samples:
    """The samples whose window ended after `strain` (the transient discarded)."""
    return _slice(samples, samples.strain > strain + 1e-12)


def block_mean(values: np.ndarray, per_block: int) -> Mean:
    """Mean and standard error from the means of consecutive blocks of `per_block` samples."""
    blocks = values.size // max(per_block, 1)
    if blocks < 2:
        raise ValueError(
            f"{values.size} samples make {blocks} block(s) of {per_block}; admissible: >= 2 blocks "
            "(raise dem.averaging_strain or lower dem.block_strain)"
        )
    means = values[: blocks * per_block].reshape(blocks, per_block).mean(axis=1)
    return Mean(float(values.mean()), float(means.std(ddof=1) / math.sqrt(blocks)))


def averages(samples: Samples, block_strain: float) -> dict[str, Mean]:
    """Block-averaged p*, s*, s/p (from the block means of s and p), T* and Z."""
    spacing = float(np.median(np.diff(samples.strain))) if samples.strain.size > 1 else block_strain
    per_block = max(1, round(block_strain / spacing))
    means = {name: block_mean(getattr(samples, name), per_block) for name in QUANTITIES if name != "ratio"}
    # s/p: the ratio of the means, its error from the blocks' ratios (correlated s and p).
    blocks = samples.p_star.size // per_block
    cut = blocks * per_block
    p_blocks = samples.p_star[:cut].reshape(blocks, per_block).mean(axis=1)
    s_blocks = samples.s_star[:cut].reshape(blocks, per_block).mean(axis=1)
    ratio = means["s_star"].value / means["p_star"].value
    means["ratio"] = Mean(ratio, float((s_blocks / p_blocks).std(ddof=1) / math.sqrt(blocks)))
    return {name: means[name] for name in QUANTITIES}


def _slice(samples: Samples, part: slice) -> Samples:
    """A contiguous part of the samples."""
    return Samples(**{name: getattr(samples, name)[part] for name in Samples.__dataclass_fields__})


def drift(samples: Samples, block_strain: float) -> dict[str, float]:
    """Stationarity: (second half − first half)/combined error bar, for p* and s*."""
    half = samples.strain.size // 2
    first, second = _slice(samples, slice(0, half)), _slice(samples, slice(half, None))
    out = {}
    for name in ("p_star", "s_star"):
        a, b = averages(first, block_strain)[name], averages(second, block_strain)[name]
        out[name] = (b.value - a.value) / math.hypot(a.error, b.error)
    return out


def as_dict(means: dict[str, Mean]) -> dict[str, dict[str, float]]:
    """JSON-ready {quantity: {value, error}}."""
    return {name: asdict(mean) for name, mean in means.items()}
