"""The LAMMPS inputs of one DEM point: `in.prep` (the packing) and `in.shear` (one segment).

Reduced units (contact.py): σ = ρp = u' = 1, so κ* is the stiffness and LAMMPS' pressure
tensor is (p*, s*) directly.

Lees–Edwards simple shear without SLLOD: a periodic triclinic box whose xy tilt grows at
the rate u' (`fix deform … xy erate 1 remap v flip yes`). `remap v` adds or removes u' L_y
to the x velocity of a sphere crossing the y boundary, so the periodic images move with the
linear profile u = u' y e_x; the spheres are integrated by plain `nve/sphere` (no thermostat,
no SLLOD terms): the shear is sustained by the boundary alone, and the heat of the shear
work is removed by the inelastic contacts, as in the paper's DEM. The spheres start on the
linear profile (`velocity ramp`), and `temp/deform` takes the profile off the velocities, so
T and the kinetic stress are those of the peculiar velocities c = v − u' y e_x.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from .contact import SPHERE_MASS, Contact
from .settings import DemSettings

PREP_INPUT = "in.prep"
SHEAR_INPUT = "in.shear"
PREP_RESTART = "prep.restart"
SAMPLE_EVERY = 10  # steps between the values averaged into one sample
# The columns of the shear thermo output, in order (after Step and Time).
SAMPLE_COLUMNS: tuple[str, ...] = ("pxx", "pyy", "pzz", "pxy", "temp", "coordination", "min_distance")


@dataclass(frozen=True)
class Schedule:
    """Box, time step and step counts of one point."""

    box_length: float
    time_step: float
    sample_steps: int  # steps per sample (a thermo line of averages)
    segment_steps: int  # steps per LAMMPS run
    segments: int  # LAMMPS runs after the packing


def schedule(phi: float, contact: Contact, dem: DemSettings) -> Schedule:
    """A cubic box holding N spheres at φ, dt = fraction · t_c, steps rounded to whole samples."""
    box_length = (dem.particles * SPHERE_MASS / phi) ** (1.0 / 3.0)  # sphere volume = π/6 = mass
    dt = contact.time_step(dem.dt_fraction)
    sample_steps = SAMPLE_EVERY * max(1, round(dem.sample_strain / dt / SAMPLE_EVERY))
    segment_steps = sample_steps * max(1, round(dem.segment_strain / (sample_steps * dt)))
    segments = math.ceil(dem.total_strain / (segment_steps * dt) - 1e-9)
    return Schedule(box_length, dt, sample_steps, segment_steps, segments)


def pair_style(contact: Contact) -> str:
    """The granular pair style: Kn Kt gamma_n gamma_t mu dampflag (1: tangential damping on)."""
    return (
        f"pair_style      gran/hooke/history {contact.kn!r} {contact.kt!r} {contact.gamma_n!r}"
        f" {contact.gamma_t!r} {contact.mu!r} 1"
    )


def _header(what: str) -> list[str]:
    """Common settings of both inputs."""
    return [
        f"# {what}",
        "# Written by `compliant-spheres dem`; reduced units: sigma = rho_p = u' = 1 (p*, s*, T*).",
        "",
    ]


def prep_input(phi: float, contact: Contact, dem: DemSettings, plan: Schedule) -> str:
    """in.prep: random positions, overlaps pushed apart and minimised, granular contacts on."""
    length = repr(plan.box_length)
    lines = _header(f"Random packing of {dem.particles} spheres at phi = {phi}, overlaps removed.")
    lines += [
        "units           lj",
        "atom_style      sphere",
        "dimension       3",
        "boundary        p p p",
        "newton          off",
        "comm_modify     vel yes",
        f"region          box prism 0 {length} 0 {length} 0 {length} 0 0 0 units box",
        "create_box      1 box",
        f"create_atoms    1 random {dem.particles} {dem.seed} NULL",
        "set             type 1 diameter 1.0",
        "set             type 1 density 1.0",
        "neighbor        0.3 bin",
        "neigh_modify    delay 0 every 1 check yes",
        "",
        "# 1. random positions overlap at these phi: push them apart with a soft repulsion",
        "#    E = A (1 + cos(pi r/sigma)) of growing A, moves limited, motion damped.",
        "pair_style      soft 1.0",
        "pair_coeff      * * 0.0",
        "variable        strength equal ramp(0.0,100.0)",
        "fix             grow all adapt 1 pair soft a * * v_strength",
        "fix             move all nve/limit 0.05",
        "fix             calm all viscous 1.0",
        "compute         pairs all pair/local dist",
        "compute         closest all reduce min c_pairs",
        "thermo_style    custom step pe c_closest",
        "thermo          1000",
        "timestep        0.01",
        "run             10000",
        "unfix           grow",
        "unfix           move",
        "unfix           calm",
        "",
        "# 2. minimise what is left of the overlap energy",
        "pair_coeff      * * 100.0",
        "minimize        0.0 1.0e-14 50000 500000",
        "uncompute       closest",
        "uncompute       pairs",
        "reset_timestep  0",
        "",
        "# 3. the granular contacts (contact.py): linear spring-dashpot, Coulomb friction mu",
        f"#    kn = kappa* = {contact.kn!r}, kt = 2/7 kn, gamma_n from e, gamma_t = gamma_n/2,"
        f" t_c = {contact.contact_time!r}",
        pair_style(contact),
        "pair_coeff      * *",
        "neighbor        0.2 bin",
        f"timestep        {plan.time_step!r}",
        "# start on the linear profile u = u' y e_x of the Lees-Edwards box",
        "velocity        all set 0.0 0.0 0.0",
        f"velocity        all ramp vx 0.0 {length} y 0.0 {length} sum no units box",
        "compute         pairs all pair/local dist",
        "compute         closest all reduce min c_pairs",
        "thermo_style    custom step pe c_closest",
        "run             0",
        f"write_restart   {PREP_RESTART}",
        "",
    ]
    return "\n".join(lines)


def shear_input(contact: Contact, plan: Schedule) -> str:
    """in.shear: one segment of Lees–Edwards shear, from `restart_in` to `restart_out`.

    Run as `lmp -in in.shear -var restart_in FILE -var restart_out FILE -var steps N`.
    The pair style and the contact history come from the restart file.
    """
    repeats = plan.sample_steps // SAMPLE_EVERY
    samples = " ".join(
        ["c_stress[1]", "c_stress[2]", "c_stress[3]", "c_stress[4]", "c_peculiar", "c_coordination"]
    )
    columns = " ".join(f"f_samples[{i}]" for i in range(1, 7))
    lines = _header("One segment of Lees-Edwards simple shear at u' = 1 (run by compliant-spheres dem).")
    lines += [
        "read_restart    ${restart_in}",
        "comm_modify     vel yes",
        "neighbor        0.2 bin",
        "neigh_modify    delay 0 every 1 check yes",
        f"timestep        {plan.time_step!r}",
        f"# dt = {plan.time_step!r} = t_c/{contact.contact_time / plan.time_step:.6g}"
        f" (t_c = {contact.contact_time!r})",
        "fix             integrate all nve/sphere",
        "fix             shear all deform 1 xy erate 1.0 remap v flip yes",
        "",
        "# peculiar velocities: the linear profile of the box taken off; 3N degrees of freedom,",
        "# so that T_lammps = sum m c^2/(3N) and T* = T_lammps/m",
        "compute         peculiar all temp/deform",
        "compute_modify  peculiar extra/dof 0",
        "compute         stress all pressure peculiar",
        "compute         contacts all contact/atom",
        "compute         coordination all reduce ave c_contacts",
        "compute         pairs all pair/local dist",
        "compute         closest all reduce min c_pairs",
        f"# one sample = the mean over {plan.sample_steps} steps (every {SAMPLE_EVERY})",
        f"fix             samples all ave/time {SAMPLE_EVERY} {repeats} {plan.sample_steps} {samples}",
        f"thermo_style    custom step time {columns} c_closest cpu",
        f"thermo          {plan.sample_steps}",
        "thermo_modify   norm no flush yes format float %.12g",
        "run             ${steps}",
        "# re-neighbour before writing: write_restart re-exchanges atoms and fix neigh/history would",
        "# count partners from stale lists (LAMMPS issue #3022, 'Neighbor history overflow')",
        "run             0 post no",
        "write_restart   ${restart_out}",
        "",
    ]
    return "\n".join(lines)


def write_inputs(folder: Path, phi: float, contact: Contact, dem: DemSettings, plan: Schedule) -> None:
    """Write in.prep and in.shear into the point's folder."""
    (folder / PREP_INPUT).write_text(prep_input(phi, contact, dem, plan))
    (folder / SHEAR_INPUT).write_text(shear_input(contact, plan))


def temperature_star(temp_lammps: float) -> float:
    """T* = Σ m c²/(3N m) from LAMMPS' temperature with 3N degrees of freedom (equal masses)."""
    return temp_lammps / SPHERE_MASS
