"""Contacts of a DEM point: who touches whom, for how long, and what stress each contact carries.

The stress of the contacts is split by how long each contact lasts (issue 33): a binary collision
of the linear spring lasts t_c, a contact of an enduring network many t_c. LAMMPS (20220106, no
per-contact age in gran/hooke/history) dumps, every `frame_steps` ≈ t_c/2 during short bursts, each
touching pair (`compute property/local patom1 patom2` and `compute pair/local dist force fx fy fz
p1 p2 p3`, both `cutoff radius`: only r < r_i + r_j). Here, per pair:

- the branch vector del = x_i − x_j = dist · F_n/force (F_n = (fx, fy, fz) = del · fpair and
  force = dist · fpair, so the ratio is del/dist exactly; LAMMPS gives no dx),
- the force on i, F = F_n + (p1, p2, p3) (normal plus tangential, gran/hooke/history's single()),
- its virial del_a F_b, whose sum over pairs over V is LAMMPS' pair part of the pressure tensor
  (P_xy from del_x F_y, as ev_tally_xyz),
- its duration: the number of consecutive frames it is seen in, times the frame spacing (a contact
  that ends and starts again within a frame counts as one).

Bursts are long enough that at their middle frames every contact shorter than `margin` t_c is seen
whole; longer ones are cut by the burst's ends and known to be longer than `margin`.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

# The computes of the local dump: ids, then dist, force (= dist·fpair), F_n (3), F_t (3).
LOCAL_COMPUTES: tuple[str, ...] = (
    "compute         pairids all property/local patom1 patom2 cutoff radius",
    "compute         pairvals all pair/local dist force fx fy fz p1 p2 p3 cutoff radius",
)
LOCAL_COLUMNS = "index c_pairids[1] c_pairids[2] c_pairvals[*]"
LOCAL_FORMAT = "dump_modify     {name} format float %.12g"


def local_dump_commands(name: str, every: int, path: str) -> list[str]:
    """The dump of every touching pair every `every` steps into `path`."""
    return [
        f"dump            {name} all local {every} {path} {LOCAL_COLUMNS}",
        LOCAL_FORMAT.format(name=name),
    ]


@dataclass(frozen=True)
class Frame:
    """The touching pairs of one dump step."""

    step: int
    box: np.ndarray  # h: rows (lx, xy, xz), (0, ly, yz), (0, 0, lz)
    ids: np.ndarray  # (n, 2) int atom ids, smaller first
    dist: np.ndarray  # (n,)
    branch: np.ndarray  # (n, 3) del = x_i − x_j (i the first of the dumped pair)
    force: np.ndarray  # (n, 3) force on i: normal + tangential

    @property
    def volume(self) -> float:
        """Box volume."""
        return float(abs(np.linalg.det(self.box)))

    def virial(self) -> np.ndarray:
        """Per pair del_a F_b, shape (n, 3, 3)."""
        return self.branch[:, :, None] * self.force[:, None, :]


def _box(lines: Sequence[str]) -> np.ndarray:
    """h of a dump's 'BOX BOUNDS xy xz yz' (or orthogonal) header lines (LAMMPS' bounding box)."""
    rows = [[float(v) for v in line.split()] for line in lines]
    xy, xz, yz = (rows[0][2], rows[1][2], rows[2][2]) if len(rows[0]) == 3 else (0.0, 0.0, 0.0)
    xlo = rows[0][0] - min(0.0, xy, xz, xy + xz)
    xhi = rows[0][1] - max(0.0, xy, xz, xy + xz)
    ylo, yhi = rows[1][0] - min(0.0, yz), rows[1][1] - max(0.0, yz)
    lz = rows[2][1] - rows[2][0]
    return np.array([[xhi - xlo, xy, xz], [0.0, yhi - ylo, yz], [0.0, 0.0, lz]])


def _frame(step: int, box: np.ndarray, values: np.ndarray) -> Frame:
    """A Frame from the dump's entry rows (index, id1, id2, dist, force, fx, fy, fz, p1, p2, p3)."""
    values = values.reshape(-1, 11)
    ids = values[:, 1:3].astype(np.int64)
    dist, magnitude = values[:, 3], values[:, 4]
    normal, tangential = values[:, 5:8], values[:, 8:11]
    # del/dist = F_n/(dist·fpair); F_n = 0 only where the pair's normal force is exactly 0
    safe = np.where(magnitude != 0.0, magnitude, 1.0)
    branch = np.where((magnitude != 0.0)[:, None], normal * (dist / safe)[:, None], 0.0)
    force = normal + tangential
    swap = ids[:, 0] > ids[:, 1]  # key by (smaller, larger): the pair's force on the smaller id
    ids[swap] = ids[swap][:, ::-1]
    branch[swap] *= -1.0
    force[swap] *= -1.0
    return Frame(step, box, ids, dist, branch, force)


def read_local_dump(path: Path) -> Iterator[Frame]:
    """The frames of a local dump written by `local_dump_commands`, in order."""
    lines = Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            i += 1
            continue
        step = int(lines[i + 1])
        count = int(lines[i + 3])
        box = _box(lines[i + 5 : i + 8])
        entries = lines[i + 9 : i + 9 + count]
        values = np.array(" ".join(entries).split(), dtype=float) if count else np.zeros(0)
        yield _frame(step, box, values)
        i += 9 + count


def read_atoms_dump(path: Path) -> tuple[np.ndarray, dict[int, np.ndarray]]:
    """Box h and {id: position} of a `write_dump all custom FILE id x y z`."""
    lines = Path(path).read_text().splitlines()
    box = _box(lines[5:8])
    rows = np.array(" ".join(lines[9:]).split(), dtype=float).reshape(-1, 4)
    return box, {int(row[0]): row[1:] for row in rows}


def minimum_image(delta: np.ndarray, box: np.ndarray) -> np.ndarray:
    """The shortest periodic image of separation vectors (n, 3) in the triclinic box h."""
    fractional = np.linalg.solve(box, delta.T).T
    fractional -= np.round(fractional)
    return fractional @ box.T


def pairing_error(frame: Frame, positions: dict[int, np.ndarray]) -> float:
    """Largest |dist − |x_i − x_j|| over the frame's pairs (checks that the ids and values line up)."""
    if frame.ids.size == 0:
        return 0.0
    a = np.array([positions[int(i)] for i in frame.ids[:, 0]])
    b = np.array([positions[int(j)] for j in frame.ids[:, 1]])
    separation = np.linalg.norm(minimum_image(a - b, frame.box), axis=1)
    return float(np.max(np.abs(separation - frame.dist)))


@dataclass(frozen=True)
class Runs:
    """Per row of a burst's concatenated frames: the length (frames) of its contact's run."""

    frame: np.ndarray  # frame index of each row
    length: np.ndarray  # frames in the uninterrupted run the row belongs to
    censored: np.ndarray  # the run touches the burst's first or last frame (length is a lower bound)


def contact_runs(frames: Sequence[np.ndarray], key_base: int) -> Runs:
    """Run lengths of contacts seen in consecutive frames; `frames` holds each frame's (n, 2) ids."""
    keys = np.concatenate([ids[:, 0] * key_base + ids[:, 1] for ids in frames]) if frames else np.zeros(0)
    index = np.concatenate([np.full(len(ids), k) for k, ids in enumerate(frames)]) if frames else keys
    keys, index = keys.astype(np.int64), index.astype(np.int64)
    order = np.lexsort((index, keys))
    k, f = keys[order], index[order]
    start = np.ones(k.size, dtype=bool)
    start[1:] = (k[1:] != k[:-1]) | (f[1:] != f[:-1] + 1)
    run = np.cumsum(start) - 1
    lengths = np.bincount(run)
    first = f[start]
    last = first + lengths - 1
    touching = (first == 0) | (last == len(frames) - 1)
    length, censored = np.empty(k.size, dtype=np.int64), np.empty(k.size, dtype=bool)
    length[order] = lengths[run]
    censored[order] = touching[run]
    return Runs(index, length, censored)


@dataclass(frozen=True)
class Instant:
    """The contact stress at one frame, split by contact duration."""

    step: int
    contacts: int
    p_contact: float  # tr(W)/(3V): the pair part of p*
    s_contact: float  # −W_xy/V
    p_longer: np.ndarray  # per threshold: p of the contacts lasting longer than it
    s_longer: np.ndarray
    contacts_longer: np.ndarray
    overlap_longer: np.ndarray  # mean overlap 1 − dist of those contacts (nan if none)
    overlap_shorter: np.ndarray  # ... of the others


def burst_instants(
    frames: Sequence[Frame],
    frame_time: float,
    contact_time: float,
    thresholds: Sequence[float],
    margin: float,
) -> list[Instant]:
    """The instants of one burst at least `margin` t_c from both ends, split at `thresholds` (t_c)."""
    if max(thresholds) > margin:
        raise ValueError(f"thresholds up to {max(thresholds)!r} t_c need margin >= that; got {margin!r}")
    base = 1 + max((int(frame.ids.max()) for frame in frames if frame.ids.size), default=0)
    runs = contact_runs([frame.ids for frame in frames], base)
    edge = math.ceil(margin * contact_time / frame_time - 1e-9)
    limits = np.asarray(thresholds, dtype=float)
    out, offset = [], 0
    for k, frame in enumerate(frames):
        n = len(frame.dist)
        rows = slice(offset, offset + n)
        offset += n
        if k < edge or k > len(frames) - 1 - edge:
            continue
        duration = runs.length[rows] * frame_time / contact_time  # in t_c
        virial = frame.virial()
        volume = frame.volume
        p_each = np.trace(virial, axis1=1, axis2=2) / (3.0 * volume)
        s_each = -virial[:, 0, 1] / volume
        overlap = 1.0 - frame.dist
        longer = duration[None, :] > limits[:, None]  # (thresholds, n)
        counts = longer.sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            over_long = (longer * overlap).sum(axis=1) / counts
            over_short = ((~longer) * overlap).sum(axis=1) / (n - counts)
        out.append(
            Instant(
                step=frame.step,
                contacts=n,
                p_contact=float(p_each.sum()),
                s_contact=float(s_each.sum()),
                p_longer=longer @ p_each,
                s_longer=longer @ s_each,
                contacts_longer=counts,
                overlap_longer=over_long,
                overlap_shorter=over_short,
            )
        )
    return out


def coordination(contacts: float, particles: int) -> float:
    """Z = 2 × contacts / N."""
    return 2.0 * contacts / particles


@dataclass(frozen=True)
class BurstLayout:
    """One LAMMPS run of a point: a transient, then an averaging window with `bursts` of dumps."""

    frame_steps: int  # steps between dumped frames (≈ t_c/2)
    transient_steps: int
    burst_steps: int
    gap_steps: int  # steps before each burst
    tail_steps: int  # steps after the last burst, to the averaging window's end
    bursts: int

    @property
    def total_steps(self) -> int:
        """Steps of the whole shear run."""
        return self.transient_steps + self.bursts * (self.gap_steps + self.burst_steps) + self.tail_steps

    @property
    def averaging_steps(self) -> int:
        """Steps after the transient."""
        return self.total_steps - self.transient_steps


def burst_layout(
    time_step: float,
    contact_time: float,
    sample_steps: int,
    transient_strain: float,
    averaging_strain: float,
    bursts: int,
    burst_contact_times: float,
) -> BurstLayout:
    """Bursts of `burst_contact_times` t_c spread over the averaging window; every run a whole
    number of samples and frames (fix ave/time and the dump stay aligned)."""
    frame_steps = max(1, round(contact_time / 2.0 / time_step))
    unit = math.lcm(sample_steps, frame_steps)

    def whole(steps: float) -> int:
        return unit * max(1, math.ceil(steps / unit - 1e-9))

    transient = whole(transient_strain / time_step)
    averaging = whole(averaging_strain / time_step)
    burst = whole(burst_contact_times * contact_time / time_step)
    count = max(1, min(bursts, averaging // burst))
    period = unit * (averaging // count // unit)
    gap = period - burst
    tail = averaging - count * period
    return BurstLayout(frame_steps, transient, burst, gap, tail, count)


def burst_shear_input(
    restart: str, kn_comment: str, time_step: float, sample_steps: int, layout: BurstLayout
) -> str:
    """in.bursts: the harness's Lees–Edwards shear and samples (lammps_input.shear_input) in one
    run from `restart`, with local dumps `pairs.NNN.dump`, LAMMPS' pair virial per frame
    `virial.NNN.txt` during each burst, and the positions at the end of the first burst."""
    from .lammps_input import SAMPLE_EVERY

    repeats = sample_steps // SAMPLE_EVERY
    samples = " ".join(
        ["c_stress[1]", "c_stress[2]", "c_stress[3]", "c_stress[4]", "c_peculiar", "c_coordination"]
    )
    columns = " ".join(f"f_samples[{i}]" for i in range(1, 7))
    lines = [
        "# Lees-Edwards shear at u' = 1 with bursts of contact dumps (compliant_spheres.dem.contacts).",
        f"# {kn_comment}",
        f"read_restart    {restart}",
        "comm_modify     vel yes",
        "neighbor        0.2 bin",
        "neigh_modify    delay 0 every 1 check yes",
        f"timestep        {time_step!r}",
        "fix             integrate all nve/sphere",
        "fix             shear all deform 1 xy erate 1.0 remap v flip yes",
        "compute         peculiar all temp/deform",
        "compute_modify  peculiar extra/dof 0",
        "compute         stress all pressure peculiar",
        "compute         virial all pressure NULL virial",
        "compute         contacts all contact/atom",
        "compute         coordination all reduce ave c_contacts",
        "compute         pairs all pair/local dist",
        "compute         closest all reduce min c_pairs",
        *LOCAL_COMPUTES,
        f"fix             samples all ave/time {SAMPLE_EVERY} {repeats} {sample_steps} {samples}",
        f"thermo_style    custom step time {columns} c_closest cpu",
        f"thermo          {sample_steps}",
        "thermo_modify   norm no flush yes format float %.12g",
        f"run             {layout.transient_steps}",
    ]
    every = layout.frame_steps
    for burst in range(1, layout.bursts + 1):
        tag = f"{burst:03d}"
        if layout.gap_steps:
            lines.append(f"run             {layout.gap_steps}")
        lines += [
            *local_dump_commands("frames", every, f"pairs.{tag}.dump"),
            f"fix             lammpsvirial all ave/time {every} 1 {every}"
            f' c_virial[1] c_virial[2] c_virial[3] c_virial[4] file virial.{tag}.txt format " %.12g"',
            f"run             {layout.burst_steps}",
            "undump          frames",
            "unfix           lammpsvirial",
        ]
        if burst == 1:
            lines.append("write_dump      all custom atoms.001.dump id x y z modify format float %.15g")
    if layout.tail_steps:
        lines.append(f"run             {layout.tail_steps}")
    lines.append("")
    return "\n".join(lines)
