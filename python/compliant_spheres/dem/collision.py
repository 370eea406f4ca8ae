"""The set-up check of the contact: a binary head-on collision in LAMMPS reproduces e and t_c.

Two spheres approach at relative speed 1 in a large box, with the pair style of the DEM
points (lammps_input.pair_style); e = −(v2 − v1)_after/(v2 − v1)_before and the contact
duration are measured from the thermo output, to be compared with contact.py's formulas.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .contact import contact
from .lammps_input import pair_style
from .runner import run_lammps

COLLISION_INPUT = "in.collision"
GAP = 0.01  # initial surface gap (σ): closed at time ≈ GAP with relative speed 1
PAIRS = 16  # pairs, their onsets of contact spread evenly over one time step


@dataclass(frozen=True)
class Collision:
    """Measured (mean and spread over the onset phases) against expected e and contact duration."""

    restitution: float  # mean over the pairs
    restitution_spread: float  # max − min over the pairs
    expected_restitution: float
    contact_time: float  # mean over the pairs
    expected_contact_time: float
    time_step: float


def collision_input(kappa_star: float, e: float, mu: float, dt_fraction: float) -> tuple[str, float, int]:
    """in.collision, its time step and its number of steps.

    A contact starts between two steps; where in the step decides the discretisation error
    of that one collision (first order in dt, from the jump of the dashpot force at onset),
    and in a dense flow the onsets fall anywhere in the step. So PAIRS head-on pairs, far
    apart, start with gaps GAP + (i/PAIRS)·dt: their mean is what the flow sees.
    """
    spring = contact(kappa_star, e, mu)
    dt = spring.time_step(dt_fraction)
    steps = int((GAP + 2.0 * dt + 2.0 * spring.contact_time) / dt) + 1
    lines = [
        "# Binary head-on collisions (compliant-spheres dem set-up check)",
        "units           lj",
        "atom_style      sphere",
        "atom_modify     map array",
        "boundary        f f f",
        "newton          off",
        "comm_modify     vel yes",
        f"region          box block -5 5 -1 {3 * PAIRS + 1} -1 1 units box",
        "create_box      1 box",
    ]
    for i in range(PAIRS):
        half = 0.5 + (GAP + i / PAIRS * dt) / 2.0
        lines += [
            f"create_atoms    1 single {-half!r} {3.0 * i!r} 0 units box",
            f"create_atoms    1 single {half!r} {3.0 * i!r} 0 units box",
        ]
    lines += [
        "set             type 1 diameter 1.0",
        "set             type 1 density 1.0",
        pair_style(spring),
        "pair_coeff      * *",
        "neighbor        0.2 bin",
        "variable        left atom x<0",
        "group           left variable left",
        "group           right subtract all left",
        "velocity        left set 0.5 0 0",
        "velocity        right set -0.5 0 0",
        "fix             integrate all nve/sphere",
        f"timestep        {dt!r}",
        "compute         contacts all contact/atom",
        "compute         touching all reduce sum c_contacts",
        "thermo_style    custom step c_touching",
        "thermo          1",
        "thermo_modify   norm no",
        f"run             {steps}",
        "write_dump      all custom final.dump id x vx modify format float %.15g",
        "",
    ]
    return "\n".join(lines), dt, steps


def _touching_steps(log: Path) -> float:
    """Σ over steps of the number of sphere-contacts (each pair counted once per sphere)."""
    total = 0.0
    for line in log.read_text().splitlines():
        fields = line.split()
        if len(fields) == 2 and fields[0].isdigit():
            total += float(fields[1])
    return total


def _final_velocities(dump: Path) -> dict[int, tuple[float, float]]:
    """id → (x, vx) from the final dump."""
    lines = dump.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    return {int(f[0]): (float(f[1]), float(f[2])) for f in (line.split() for line in lines[start:])}


def binary_collision(folder: Path, kappa_star: float, e: float, mu: float, dt_fraction: float) -> Collision:
    """Run the collisions in folder and measure e and the contact duration."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    text, dt, _ = collision_input(kappa_star, e, mu, dt_fraction)
    (folder / COLLISION_INPUT).write_text(text)
    run_lammps(folder, COLLISION_INPUT, "log.collision")
    atoms = _final_velocities(folder / "final.dump")
    # atoms 2i+1 (left, vx = +0.5 before) and 2i+2 (right, vx = −0.5): approach speed 1
    rebound = [atoms[2 * i + 2][1] - atoms[2 * i + 1][1] for i in range(PAIRS)]
    if min(atoms[2 * i + 2][0] - atoms[2 * i + 1][0] for i in range(PAIRS)) <= 1.0:
        raise RuntimeError(f"{folder}/log.collision: a pair did not separate")
    spring = contact(kappa_star, e, mu)
    return Collision(
        restitution=sum(rebound) / PAIRS,
        restitution_spread=max(rebound) - min(rebound),
        expected_restitution=e,
        contact_time=_touching_steps(folder / "log.collision") * dt / (2 * PAIRS),
        expected_contact_time=spring.contact_time,
        time_step=dt,
    )
