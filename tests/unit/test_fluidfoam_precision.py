"""Reading our fields with fluidfoam (docs/fluidfoam.md, issue 34): with `precision=100` fluidfoam
gets the numbers `check` sees (the project's reader, openfoam/read.py) to within one unit in the
last place; with its default (15 decimal places) it reads a small T as 0.

The time folders are written here as twoPhaseEulerFoam writes them with the cases' controlDict
(ascii, writePrecision 17); the 0/ fields with the project's own writer (openfoam/foam_files.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fluidfoam import readscalar, readvector
from PyFoam.Basics.DataStructures import Field

from compliant_spheres.openfoam.foam_files import dimensions, uniform, write_field
from compliant_spheres.openfoam.read import SCALARS, read_fields, read_internal_field
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.case_files import control_dict

PRECISION = 100  # what docs/fluidfoam.md tells the user to pass
CELLS = 12
TIME = "0.002"
SCENE = """
[scene]
name = "fluidfoam"
[material]
sigma = 2e-5
rho_p = 2500.0
e = 0.7
mu = 0.5
kn = 1e3
[numerics]
delta_t = 1e-4
end_time = 0.002
"""


def write_precision(tmp_path: Path) -> int:
    """The writePrecision the generated cases give twoPhaseEulerFoam."""
    scene_file = tmp_path / "scene.toml"
    scene_file.write_text(SCENE)
    settings = control_dict(load_scene(scene_file))
    assert settings["writeFormat"] == "ascii"
    return settings["writePrecision"]


def solver_field(path: Path, name: str, values: np.ndarray, digits: int) -> None:
    """A field file laid out as OpenFOAM v1912 writes a time folder's (`%.{digits}g` numbers)."""
    vector = values.ndim == 2
    rows = [
        "(" + " ".join(f"{v:.{digits}g}" for v in row) + ")" if vector else f"{row:.{digits}g}"
        for row in (values.T if vector else values)
    ]
    kind = "vector" if vector else "scalar"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
        f'    class       vol{kind.capitalize()}Field;\n    location    "{path.parent.name}";\n'
        f"    object      {name};\n}}\n\ndimensions      [0 0 0 0 0 0 0];\n\n\n"
        f"internalField   nonuniform List<{kind}> \n{len(rows)}\n(\n" + "\n".join(rows) + "\n)\n;\n\n"
        "boundaryField\n{\n    bottom\n    {\n        type            zeroGradient;\n    }\n}\n"
    )


@pytest.fixture
def case(tmp_path: Path) -> Path:
    """A case whose latest time holds every field `check` reads, at the cases' write precision."""
    digits = write_precision(tmp_path)
    rng = np.random.default_rng(34)
    spread = 10 ** rng.uniform(-21, -2, CELLS)  # T down to 1e-21 m²/s² (a fine powder barely sheared)
    values = {
        "alpha": 0.6 + 1e-3 * rng.random(CELLS),
        "T": spread,
        "p": 10 ** rng.uniform(-12, 6, CELLS),
        "nut": 10 ** rng.uniform(-10, 3, CELLS),
        "L": 1 + rng.random(CELLS),
        "regime": rng.integers(0, 3, CELLS).astype(float),
        "pPrime": 10 ** rng.uniform(-3, 8, CELLS),
    }
    folder = tmp_path / "case" / TIME
    for key, name in SCALARS.items():
        solver_field(folder / name, name, values[key], digits)
    velocity = np.vstack([rng.normal(0, 0.1, CELLS), 1e-19 * rng.normal(size=CELLS), np.zeros(CELLS)])
    solver_field(folder / "U.particles", "U.particles", velocity, digits)
    return tmp_path / "case"


def test_fluidfoam_at_precision_100_reads_what_check_sees(case: Path) -> None:
    """Every field `check` reads: fluidfoam's numbers equal the project's reader's to 1 ulp."""
    fields = read_fields(case)  # what check_case compares
    assert fields.time == TIME
    for key, name in SCALARS.items():
        ours = getattr(fields, key)
        theirs = np.asarray(readscalar(str(case), TIME, name, precision=PRECISION, verbose=False))
        assert np.all(np.abs(theirs - ours) <= np.spacing(np.abs(ours))), name
    theirs = np.asarray(readvector(str(case), TIME, "U.particles", precision=PRECISION, verbose=False))
    assert theirs.shape == fields.U.shape
    assert np.all(np.abs(theirs - fields.U) <= np.spacing(np.abs(fields.U)))


def test_fluidfoams_default_precision_reads_a_small_t_as_zero(case: Path) -> None:
    """fluidfoam's default rounds to 15 decimal places: T below 5e-16 becomes 0, and a T of 1e-12
    keeps 3 digits; `check` would see the written numbers."""
    ours = read_fields(case).T
    rounded = np.asarray(readscalar(str(case), TIME, SCALARS["T"], verbose=False))
    small = ours < 5e-16
    assert small.any() and np.all(rounded[small] == 0.0) and np.all(ours[small] > 0.0)
    assert np.array_equal(rounded, np.round(ours, 15))


def test_the_reader_keeps_every_written_digit(case: Path) -> None:
    """The project's reader returns the written 17-digit numbers exactly (they round-trip)."""
    path = case / TIME / SCALARS["T"]
    written = [float(line) for line in path.read_text().split("(\n", 1)[1].split("\n)", 1)[0].split()]
    assert np.array_equal(read_internal_field(path), written)


def test_the_projects_own_zero_fields(tmp_path: Path) -> None:
    """The 0/ fields compliant-spheres writes (PyFoam's layout): fluidfoam reads a uniform one; a
    nonuniform one puts its count on the `List<scalar>` line, which fluidfoam 0.3.1 cannot parse,
    so read those with the project's reader."""
    write_field(tmp_path, "alpha.particles", "scalar", dimensions(), uniform(0.55), {})
    uniform_read = readscalar(str(tmp_path), "0", "alpha.particles", precision=PRECISION, verbose=False)
    assert np.array_equal(uniform_read, [0.55])
    values = [5.9e-19, 0.6, 1.0 / 3.0]
    temperature = Field(values, name="List<scalar>")
    path = write_field(tmp_path, "Theta.particles", "scalar", dimensions(length=2, time=-2), temperature, {})
    assert np.array_equal(read_internal_field(path), values)
    with pytest.raises(ValueError):
        readscalar(str(tmp_path), "0", "Theta.particles", precision=PRECISION, verbose=False)
