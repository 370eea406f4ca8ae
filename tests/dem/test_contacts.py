"""The contact dumps of dem/contacts.py: Z, the branch vectors and the pair virial of a tiny known
configuration in LAMMPS itself, and the contact durations of hand-made frames."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.dem.contacts import (
    LOCAL_COMPUTES,
    Frame,
    burst_instants,
    contact_runs,
    coordination,
    local_dump_commands,
    pairing_error,
    read_atoms_dump,
    read_local_dump,
)
from compliant_spheres.dem.runner import lammps_command

# Five unit spheres in a 5σ box: 1–2 overlap 0.05 along x, 1–3 0.03 along y, 4–5 0.02 across the
# periodic x boundary, all others apart. Sphere 2 slides along y (tangential force on 1–2).
TINY = """units lj
atom_style sphere
boundary p p p
newton off
comm_modify vel yes
region box prism 0 5 0 5 0 5 0 0 0 units box
create_box 1 box
create_atoms 1 single 1.0 1.0 1.0
create_atoms 1 single 1.95 1.0 1.0
create_atoms 1 single 1.0 1.97 1.0
create_atoms 1 single 4.5 3.0 3.0
create_atoms 1 single 0.48 3.0 3.0
set type 1 diameter 1.0
set type 1 density 1.0
velocity all set 0.0 0.0 0.0
set atom 2 vx -0.3 vy 0.4
pair_style gran/hooke/history 1000.0 285.0 10.0 5.0 0.5 1
pair_coeff * *
neighbor 0.2 bin
timestep 0.001
compute virial all pressure NULL virial
compute contacts all contact/atom
compute touching all reduce sum c_contacts
{computes}
{dump}
thermo_style custom step c_virial[1] c_virial[2] c_virial[3] c_virial[4] c_touching
thermo_modify norm no format float %.15g
run 0
write_dump all custom atoms.dump id x y z modify format float %.15g
"""


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> tuple[Frame, np.ndarray, float, Path]:
    """The tiny configuration run by LAMMPS: its frame, LAMMPS' pair virial and Σ contact/atom."""
    folder = tmp_path_factory.mktemp("contacts")
    text = TINY.format(
        computes="\n".join(LOCAL_COMPUTES), dump="\n".join(local_dump_commands("pairs", 1, "pairs.dump"))
    )
    (folder / "in.tiny").write_text(text)
    done = subprocess.run(
        lammps_command("in.tiny", "log.tiny", {}, 1), cwd=folder, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stdout[-2000:]
    lines = (folder / "log.tiny").read_text().splitlines()
    row = lines[next(i for i, line in enumerate(lines) if line.split()[:1] == ["Step"]) + 1].split()
    (frame,) = read_local_dump(folder / "pairs.dump")
    return frame, np.array([float(v) for v in row[1:5]]), float(row[5]), folder


def test_coordination_of_the_tiny_configuration(tiny: tuple[Frame, np.ndarray, float, Path]) -> None:
    """Three touching pairs of five spheres: Z = 1.2, as LAMMPS' contact/atom counts."""
    frame, _, touching, _ = tiny
    assert sorted(map(tuple, frame.ids.tolist())) == [(1, 2), (1, 3), (4, 5)]
    assert coordination(len(frame.dist), 5) == pytest.approx(1.2)
    assert touching / 5 == pytest.approx(1.2)


def test_branch_vectors_and_pair_virial(tiny: tuple[Frame, np.ndarray, float, Path]) -> None:
    """del = x_i − x_j with the periodic image, and Σ del_a F_b/V = LAMMPS' pair virial (incl. P_xy)."""
    frame, lammps, _, folder = tiny
    branch = {tuple(ids): b for ids, b in zip(frame.ids.tolist(), frame.branch, strict=True)}
    np.testing.assert_allclose(branch[(1, 2)], [-0.95, 0.0, 0.0], atol=1e-10)
    np.testing.assert_allclose(branch[(1, 3)], [0.0, -0.97, 0.0], atol=1e-10)
    np.testing.assert_allclose(branch[(4, 5)], [-0.98, 0.0, 0.0], atol=1e-10)
    np.testing.assert_allclose(frame.dist, np.linalg.norm(frame.branch, axis=1), rtol=1e-10)
    w = frame.virial().sum(axis=0) / frame.volume
    ours = np.array([w[0, 0], w[1, 1], w[2, 2], w[0, 1]])
    assert abs(lammps[3]) > 1e-4  # the sliding pair's tangential force is in P_xy
    np.testing.assert_allclose(ours, lammps, rtol=1e-9, atol=1e-13)
    _, positions = read_atoms_dump(folder / "atoms.dump")
    assert pairing_error(frame, positions) < 1e-10


def _frame(pairs: list[tuple[int, int, float]]) -> Frame:
    """A hand-made frame: pairs (i, j, F) with del = (1, 0, 0), F = (F, 0, 0), dist 0.99, unit box."""
    ids = np.array([(i, j) for i, j, _ in pairs], dtype=np.int64).reshape(-1, 2)
    force = np.array([(f, 0.0, 0.0) for *_, f in pairs]).reshape(-1, 3)
    branch = np.tile([1.0, 0.0, 0.0], (len(pairs), 1))
    return Frame(0, np.eye(3), ids, np.full(len(pairs), 0.99), branch, force)


def test_contact_durations_split_the_stress() -> None:
    """Runs of consecutive frames give each contact's duration; p splits at the thresholds."""
    # A in all 20 frames (cut by both ends), C in frames 5..14 (5 t_c), B in 8..9 (1 t_c) and again in 16
    present = {(1, 2, 3.0): range(20), (3, 4, 12.0): range(5, 15), (5, 6, 6.0): [8, 9, 16]}
    frames = [_frame([pair for pair, frames in present.items() if k in frames]) for k in range(20)]
    runs = contact_runs([frame.ids for frame in frames], 10)
    b_rows = np.concatenate([(frame.ids[:, 0] == 5) for frame in frames])
    assert sorted(zip(runs.frame[b_rows].tolist(), runs.length[b_rows].tolist(), strict=True)) == [
        (8, 2),
        (9, 2),
        (16, 1),
    ]
    a_rows = np.concatenate([(frame.ids[:, 0] == 1) for frame in frames])
    assert set(runs.length[a_rows].tolist()) == {20} and runs.censored[a_rows].all()
    assert not runs.censored[b_rows].any()
    # frames every t_c/2; instants at least 3 t_c (6 frames) from either end: frames 6..13
    instants = burst_instants(frames, 0.5, 1.0, (1.5, 3.0), margin=3.0)
    assert [i.step for i in instants] == [0] * 8
    at_nine = instants[9 - 6]
    assert at_nine.contacts == 3
    assert at_nine.p_contact == pytest.approx((3.0 + 12.0 + 6.0) / 3.0)
    np.testing.assert_allclose(at_nine.p_longer, [(3.0 + 12.0) / 3.0] * 2)  # B (1 t_c) is short
    np.testing.assert_array_equal(at_nine.contacts_longer, [2, 2])
    with pytest.raises(ValueError, match="margin"):
        burst_instants(frames, 0.5, 1.0, (5.0,), margin=3.0)
