"""The [dem] section of a scene: size, strains and time step of a LAMMPS simulation."""

from __future__ import annotations

from dataclasses import dataclass

# The time step must resolve a contact: dt ≤ t_c/50 of the linear spring (issue 8).
MAX_DT_FRACTION = 1.0 / 50.0


@dataclass(frozen=True)
class DemSettings:
    """How the DEM of a homogeneous-shear scene is run and averaged (strains in units of u' t)."""

    particles: int = 2000  # N spheres in the periodic box
    transient_strain: float = 5.0  # discarded: the start from rest and the packing's relaxation
    averaging_strain: float = 20.0  # averaged, after the transient
    segment_strain: float = 2.5  # one LAMMPS run per segment, a restart file after each (resume)
    sample_strain: float = 0.02  # one averaged sample (thermo line) per this strain
    block_strain: float = 2.0  # block length of the block-averaged error bars
    dt_fraction: float = 1.0 / 60.0  # dt = dt_fraction · t_c (t_c: contact duration of the spring)
    seed: int = 4711  # random initial positions
    ranks: int = 1  # MPI ranks (1: serial lmp)

    def __post_init__(self) -> None:
        """The admissible ranges (ValueError naming the key)."""
        if not 20 <= self.particles <= 10_000_000:
            raise ValueError(f"dem.particles = {self.particles!r} is out of range; admissible: 20..1e7")
        for key in (
            "transient_strain",
            "averaging_strain",
            "segment_strain",
            "sample_strain",
            "block_strain",
        ):
            value = getattr(self, key)
            if not value > 0:
                raise ValueError(f"dem.{key} = {value!r} is out of range; admissible: > 0")
        if not 0 < self.dt_fraction <= MAX_DT_FRACTION:
            raise ValueError(
                f"dem.dt_fraction = {self.dt_fraction!r} is out of range; admissible: 0 < dt_fraction <= 1/50"
            )
        if self.sample_strain > self.block_strain:
            raise ValueError(
                f"dem.sample_strain = {self.sample_strain!r} is out of range; admissible: <= block_strain"
            )
        if self.block_strain * 4 > self.averaging_strain:
            raise ValueError(
                f"dem.block_strain = {self.block_strain!r} is out of range; admissible: <= averaging_strain/4"
                f" = {self.averaging_strain / 4!r} (two blocks in each half, for the drift check)"
            )
        if not 1 <= self.seed < 2**31:
            raise ValueError(f"dem.seed = {self.seed!r} is out of range; admissible: 1..2^31-1")
        if not 1 <= self.ranks <= 1024:
            raise ValueError(f"dem.ranks = {self.ranks!r} is out of range; admissible: 1..1024")

    @property
    def total_strain(self) -> float:
        """Transient plus averaging strain."""
        return self.transient_strain + self.averaging_strain
