"""The fault-and-abuse suite (issue 13): nothing the user has is deleted, results say what they are,
every bad input gets a named error. Each case asserts its exact outcome: nothing deleted, the named
error with exit status 2, or the right answer. docs/hard-cases.md summarises it.
"""

from __future__ import annotations

import fcntl
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from cross_helpers import assert_rows_agree
from cross_helpers import read_rows as read_table
from fluidfoam import readscalar

from compliant_spheres.harness.sweep import sweep_scenes
from compliant_spheres.openfoam import folders
from compliant_spheres.openfoam.read import FieldError, read_fields, read_internal_field
from compliant_spheres.table import read_rows

COMMAND = [sys.executable, "-m", "compliant_spheres"]
SCENE = """
[scene]
name = "{name}"
kind = "homogeneousShear"

[material]
sigma = {sigma}
rho_p = 2500.0
e = 0.7
mu = 0.5
kappa_star = 1e5

[flow]
phi = 0.55
wall_velocity = {wall}
gap = 0.01

[mesh]
cells_across = 12
cells_along = 1

[numerics]
delta_t = 1e-4
end_time = 0.002
write_interval = 0.001
"""


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run compliant-spheres."""
    return subprocess.run([*COMMAND, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300)


def scene_file(folder: Path, name: str = "s", sigma: float = 1e-3, wall: float = 0.1) -> Path:
    """A small homogeneous-shear scene file (two written times)."""
    path = folder / "scene.toml"
    path.write_text(SCENE.format(name=name, sigma=sigma, wall=wall))
    return path


def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file below a folder with its content."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


# --- nothing the user has is deleted -------------------------------------------------------------


@pytest.mark.parametrize("name", ["../..", "", "/any/dir", "a/b", "..", ".hidden", "x" * 101])
def test_unsafe_scene_names_are_refused_and_nothing_is_deleted(tmp_path: Path, name: str) -> None:
    """A scene name is a folder name: separators, '..', empty and absolute names are named errors."""
    work = tmp_path / "work"
    work.mkdir()
    (work / "thesis.txt").write_text("years of work")
    scene = scene_file(work, name=name)
    before = snapshot(tmp_path)
    done = cli("run", scene, "--no-progress", cwd=work)
    assert done.returncode == 2 and "scene.name" in done.stderr and "not a safe folder name" in done.stderr
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("command", ["generate", "plan"])
def test_a_folder_not_ours_is_never_written(tmp_path: Path, command: str, project_root: Path) -> None:
    """`generate/plan --case d` with a user's file in d: refused by name, with or without --overwrite."""
    user = tmp_path / "d"
    user.mkdir()
    (user / "thesis.txt").write_text("years of work")
    scene = project_root / "tests" / "hard_cases" / "glass_jammed_shear.toml"
    if command == "plan":
        scene = project_root / "tutorials" / "fluidisedBed" / "scene.toml"
    for extra in ([], ["--overwrite"]):
        done = cli(command, scene, "--case", user, *extra)
        assert done.returncode == 2 and f"{user}: is not empty and was not created by compliant-spheres" in (
            done.stderr
        ), done.stderr
        assert (user / "thesis.txt").read_text() == "years of work" and len(list(user.iterdir())) == 1


def test_dem_compare_writes_only_into_its_own_set_folder(tmp_path: Path) -> None:
    """`dem-compare --out d`: a folder with a user's file is refused by name before any DEM runs,
    with --rerun too, and nothing in it changes; a set folder written before sets were marked (point
    folders and the set's tables only) is adopted and marked."""
    user = tmp_path / "d"
    user.mkdir()
    (user / "comparison.csv").write_text("my own table")
    (user / "notes.txt").write_text("years of work")
    before = snapshot(user)
    for extra in ([], ["--rerun"], ["--no-run"]):
        done = cli("dem-compare", "--out", user, "--kappa", "1e4", "--phi", "0.5", "--no-progress", *extra)
        assert done.returncode == 2 and f"{user}: is not empty and was not created by compliant-spheres" in (
            done.stderr
        ), done.stderr
        assert snapshot(user) == before
    legacy = tmp_path / "legacy"
    (legacy / "kappa1e+04_phi0.500").mkdir(parents=True)
    (legacy / "kappa1e+04_phi0.500" / "point.json").write_text("{}")
    (legacy / "comparison.md").write_text("an earlier table")
    done = cli("dem-compare", "--out", legacy, "--kappa", "1e4", "--phi", "0.5", "--no-run", "--no-progress")
    assert done.returncode == 1 and "0/1 points finished" in done.stdout, done.stderr  # read, none finished
    assert (legacy / ".compliant-spheres").read_text() == "dem set\n"


def test_marked_case_is_replaced_only_with_overwrite(tmp_path: Path, project_root: Path) -> None:
    """Our own case: refused without --overwrite, replaced with it; the marker says what it is."""
    scene, case = project_root / "tests" / "hard_cases" / "glass_jammed_shear.toml", tmp_path / "case"
    assert cli("generate", scene, "--case", case).returncode == 0
    assert folders.marked_as(case) == "case"
    (case / "note").write_text("x")
    refused = cli("generate", scene, "--case", case)
    assert refused.returncode == 2 and "add --overwrite to replace it" in refused.stderr
    assert (case / "note").is_file()
    assert cli("generate", scene, "--case", case, "--overwrite").returncode == 0
    assert not (case / "note").exists() and (case / "system" / "controlDict").is_file()


def test_guard_sees_results_in_processor_folders(tmp_path: Path, project_root: Path) -> None:
    """A killed 2-rank run leaves its times in processor*/ only: they count as results."""
    scene, case = project_root / "tests" / "hard_cases" / "glass_jammed_shear.toml", tmp_path / "case"
    assert cli("generate", scene, "--case", case).returncode == 0
    (case / "processor1" / "0.003").mkdir(parents=True)
    assert folders.written_times(case) == ["0.003"]
    refused = cli("run", scene, "--case", case, "--no-progress")
    assert refused.returncode == 2 and "with results at t = 0.003" in refused.stderr
    assert "--resume" in refused.stderr and (case / "processor1" / "0.003").is_dir()


# (not "file": a string in a list that names an installed program counts as a use of it,
# tests/unit/test_system_packages.py)
@pytest.mark.parametrize("kind", ["plain-file", "unwritable"])
def test_a_case_path_that_cannot_be_a_folder_is_a_named_error(
    tmp_path: Path, kind: str, project_root: Path
) -> None:
    """A case path that is a file, or under a folder nobody can write (/proc): a named error."""
    target = tmp_path / "a-file" if kind == "plain-file" else Path("/proc/compliant-spheres-case")
    if kind == "plain-file":
        target.write_text("keep")
    done = cli(
        "generate", project_root / "tests" / "hard_cases" / "glass_jammed_shear.toml", "--case", target
    )
    reason = "is a file, not a folder" if kind == "plain-file" else "cannot be written"
    assert done.returncode == 2 and f"{target}: {reason}" in done.stderr and "Traceback" not in done.stderr
    assert kind != "plain-file" or target.read_text() == "keep"


def test_a_sweep_folder_is_locked_and_not_ours_is_refused(tmp_path: Path) -> None:
    """Two sweeps into one --out: the second is refused while the first holds the lock."""
    out = folders.claim(tmp_path / "sweep", "sweep")
    with open(out / folders.LOCK, "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        done = cli(
            "sweep", "--out", out, "--kappa", "1e5", "--phi", "0.55", "--rigid-phi", "", "--no-progress"
        )
    assert done.returncode == 2 and "is being written by another compliant-spheres process" in done.stderr
    assert not (out / "points").exists()
    user = tmp_path / "mine"
    user.mkdir()
    (user / "data.csv").write_text("1")
    done = cli("sweep", "--out", user, "--kappa", "1e5", "--phi", "0.55", "--rigid-phi", "")
    assert done.returncode == 2 and "was not created by compliant-spheres" in done.stderr
    assert [p.name for p in user.iterdir()] == ["data.csv"]


# --- results that say what they are --------------------------------------------------------------


def test_sweep_points_are_keyed_by_their_exact_parameters() -> None:
    """φ = 0.5001 and 0.5004 print alike at 3 decimals, but are two folders."""
    scenes = sweep_scenes([1e5], [0.5001, 0.5004], [])
    names = [s.name for s in scenes]
    assert len(set(names)) == 2 and all(n.startswith("k1e+05_phi0.500_") for n in names)
    assert sweep_scenes([1e5], [0.5001], [])[0].name == names[0]  # the same parameters, the same folder


def test_sweep_verdicts_follow_the_tolerance_given_now(tmp_path: Path) -> None:
    """A finished sweep rerun at another tolerance is judged afresh, without rerunning."""
    out, grid = tmp_path / "sweep", ["--kappa", "1e5", "--phi", "0.6", "--rigid-phi", "", "--no-progress"]
    first = cli("sweep", "--out", out, *grid)
    assert first.returncode == 0 and "1/1 points within tolerance" in first.stdout, first.stderr
    strict = cli("sweep", "--out", out, *grid, "--tolerance", "1e-30")
    assert strict.returncode == 1 and "0/1 points within tolerance" in strict.stdout
    rows = (out / "sweep.csv").read_text().splitlines()
    assert len(rows) == 2 and "1e-30" in rows[1]


def test_check_refuses_a_run_that_stopped_early(tmp_path: Path) -> None:
    """check: a run whose latest time is before its end time is not a result (exit 2) unless --latest."""
    case = tmp_path / "case"
    assert cli("run", scene_file(tmp_path), "--case", case, "--no-progress").returncode == 0
    (case / "0.002").rename(case / "0.002.removed")  # as if the run had stopped at t = 0.001
    refused = cli("check", case)
    assert (
        refused.returncode == 2
        and "the run stopped at t = 0.001, before its end time 0.002" in refused.stderr
    )
    latest = cli("check", case, "--latest")
    assert latest.returncode == 0 and "at t = 0.001" in latest.stdout


def test_check_reads_tiny_fields_at_full_precision(tmp_path: Path) -> None:
    """A 20 µm powder at u' = 1e-4/s: T ≈ 1e-18 m²/s², read to the last digit, and check passes."""
    case = tmp_path / "powder"
    done = cli("run", scene_file(tmp_path, sigma=2e-5, wall=1e-6), "--case", case, "--no-progress")
    assert done.returncode == 0 and "PASS" in done.stdout, done.stdout + done.stderr
    fields = read_fields(case)
    assert 1e-19 < fields.T.min() and fields.T.max() < 1e-17
    # what fluidfoam's default would have read: every T rounded to 15 decimals, i.e. 0
    rounded = readscalar(str(case), fields.time, "Theta.particles", verbose=False)
    assert np.all(np.asarray(rounded) == 0.0)


@pytest.mark.parametrize("damage", ["truncated", "empty"])
def test_resume_sets_aside_a_latest_time_with_damaged_fields(tmp_path: Path, damage: str) -> None:
    """A latest time cut short by a crash (or an empty field) is set aside; the run resumes to the end."""
    scene, case = scene_file(tmp_path), tmp_path / "case"
    assert cli("run", scene, "--case", case, "--no-progress").returncode == 0
    field = case / "0.002" / "alpha.particles"
    text = field.read_text()
    field.write_text(text[: len(text) // 2] if damage == "truncated" else "")
    with pytest.raises(FieldError, match=r"alpha\.particles"):
        read_internal_field(field)
    resumed = cli("run", scene, "--case", case, "--resume", "--no-progress")
    assert resumed.returncode == 0, resumed.stderr
    assert (case / "0.002.incomplete").is_dir() and read_fields(case).time == "0.002"
    assert "PASS" in resumed.stdout


# --- bad input: a named error or a finite answer -------------------------------------------------


STATE = ["--phi", "0.55", "--kn", "10", "--rho-p", "1", "--sigma", "1", "--e", "0.7", "--mu", "0.5"]


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--shear-rate", "1e200"], "T = inf at --shear-rate = 1e+200"),
        (["--shear-rate", "1", "--div-u=-1e300"], "--div-u = -1e+300: the state is beyond"),
        (["--shear-rate", "1", "--effects="], "--effects = '' names no effect"),
        (["--shear-rate", "1", "--effects=+"], "effects = '+' is out of range"),
    ],
)
def test_evaluate_extremes_are_named_errors(flags: list[str], message: str) -> None:
    """Overflowing states and empty effect lists: exit 2 with a message, never a traceback or a NaN."""
    done = cli("evaluate", *STATE, *flags, "--json")
    assert done.returncode == 2 and message in done.stderr and "Traceback" not in done.stderr, done.stderr


def test_evaluate_tiny_shear_rate_is_finite_and_json_is_strict() -> None:
    """u' = 1e-300 gives the finite limit u' → 0; --json never prints NaN (JSON has none)."""
    done = cli("evaluate", *STATE, "--shear-rate", "1e-300", "--json")
    assert done.returncode == 0, done.stderr
    values = json.loads(done.stdout, parse_constant=lambda c: pytest.fail(f"{c} in JSON"))
    assert values["T"] == 0.0 and values["p"] == 0.0 and values["regime"] == "collisional"
    rigid_state = "--phi 0.7 --shear-rate 1 --rho-p 1 --sigma 1 --e 0.7 --mu 0.5".split()
    rigid = cli("evaluate", *rigid_state, "--effects", "none", "--json")  # φ ≥ φc: inadmissible
    assert json.loads(rigid.stdout, parse_constant=lambda c: pytest.fail(c))["p"] is None


CSV_CASES = {
    "duplicate-column": (b"phi,phi,shear_rate,rho_p,sigma,e,mu\n", "header: column phi is given twice"),
    "empty-file": (b"", "the input is empty (a header row is needed)"),
    "too-many-fields": (
        b"phi,shear_rate,rho_p,sigma,e,mu\n0.5,1,1,1,0.7,0.5,9\n",
        "row 1: has 7 fields, the header has 6",
    ),
    "binary": (b"\x7fELF\x02\x01\x01\x00\x00\x00", "line 1 holds a NUL byte: not a text CSV file"),
    "unterminated-quote": (
        b'phi,shear_rate,rho_p,sigma,e,mu\n"0.5,1,1,1,0.7,0.5\n',
        "row 1: unterminated quote",
    ),
    "overflow": (
        b"phi,shear_rate,kn,rho_p,sigma,e,mu\n0.55,1e200,10,1,1,0.7,0.5\n",
        "row 1: T = inf at shear_rate = 1e200",
    ),
}


@pytest.mark.parametrize("case", sorted(CSV_CASES))
def test_both_csv_tools_follow_one_contract(tmp_path: Path, foam_env: dict[str, str], case: str) -> None:
    """The Python and C++ tools: the same message after the input's name, exit 2, no output file."""
    content, message = CSV_CASES[case]
    source = tmp_path / "in.csv"
    source.write_bytes(content)
    python = cli("evaluate", "--input", source, "--output", tmp_path / "py.csv")
    cpp = subprocess.run(
        ["compliantSpheresEvaluate", "-input", str(source), "-output", str(tmp_path / "cc.csv")],
        capture_output=True,
        text=True,
        env=foam_env,
    )
    for done in (python, cpp):
        assert done.returncode == 2 and f"{source}: {message}" in done.stderr, done.stderr
    assert not (tmp_path / "py.csv").exists() and not (tmp_path / "cc.csv").exists()


def test_byte_order_mark_is_accepted_by_both(tmp_path: Path, foam_env: dict[str, str]) -> None:
    """A UTF-8 byte-order mark before the header: both tools read the table, the same numbers."""
    source = tmp_path / "bom.csv"
    source.write_bytes(b"\xef\xbb\xbfphi,shear_rate,rho_p,sigma,e,mu,effects\n0.5,1,1,1,0.7,0.5,none\n")
    assert cli("evaluate", "--input", source, "--output", tmp_path / "py.csv").returncode == 0
    env = foam_env
    done = subprocess.run(
        ["compliantSpheresEvaluate", "-input", source, "-output", tmp_path / "cc.csv"], env=env
    )
    assert done.returncode == 0
    py, cc = ((tmp_path / f).read_text().splitlines() for f in ("py.csv", "cc.csv"))
    assert (
        py[0]
        == cc[0]
        == "phi,shear_rate,rho_p,sigma,e,mu,effects,T,p,s,ratio,L,regime,collision_frequency,pPrime,Gamma"
    )
    assert_rows_agree(read_table(tmp_path / "cc.csv"), read_table(tmp_path / "py.csv"))


def test_rows_stream_in_chunks_and_keep_their_numbers(tmp_path: Path) -> None:
    """The reader hands out bounded chunks; a bad row deep in the table is named by its own number."""
    source = tmp_path / "long.csv"
    lines = ["phi,shear_rate,rho_p,sigma,e,mu,effects"] + ["0.5,1,1,1,0.7,0.5,none"] * 20 + ["0.5,1,1"]
    source.write_text("\n".join(lines) + "\n")
    _, _, chunks = read_rows(source, chunk=7)
    sizes = []
    with pytest.raises(ValueError, match="row 21: has 3 fields"):
        for batch in chunks:
            sizes.append(len(batch))
    assert sizes == [7, 7]  # the third chunk stops at its bad row


@pytest.mark.parametrize(
    ("section", "edit", "message"),
    [
        (
            "mesh",
            "cells_across = 100000\ncells_along = 100000",
            "is out of range; admissible: <= 1000000 cells",
        ),
        ("numerics", "delta_t = 1e-300\nend_time = 0.002", "end_time/delta_t = 2e+297 steps"),
        (
            "numerics",
            "delta_t = 1e-4\nend_time = 0.002\nwrite_interval = 1e-9",
            "write_interval = 1e-09 is out of range",
        ),
    ],
)
def test_scenes_the_machine_cannot_hold_are_refused_before_writing(
    tmp_path: Path, section: str, edit: str, message: str
) -> None:
    """Meshes, step counts and output counts are bounded to what this machine holds, with a named error."""
    text = scene_file(tmp_path).read_text()
    head, _, tail = text.partition(f"[{section}]\n")
    tail = tail.split("\n\n", 1)[1] if "\n\n" in tail else ""
    path = tmp_path / "big.toml"
    path.write_text(f"{head}[{section}]\n{edit}\n\n{tail}")
    case = tmp_path / "case"
    done = cli("generate", path, "--case", case)
    assert done.returncode == 2 and message in done.stderr, done.stderr
    assert not case.exists()
