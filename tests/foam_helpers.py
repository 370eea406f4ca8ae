"""Running Debian's OpenFOAM on small cases from the tests, and reading what it wrote.

Used by tests/openfoam/test_openfoam_library.py. The environment is conftest.py's ``foam_env``
(os.environ after sourcing etc/bashrc); nothing here mocks OpenFOAM.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

CASES = Path(__file__).resolve().parent / "cases"

# A solver run on the 20-cell cases takes well under a second; this only stops a hang.
RUN_TIMEOUT_SECONDS = 120


@dataclass
class Run:
    """One finished OpenFOAM command."""

    command: list[str]
    returncode: int
    stdout: str
    stderr: str

    @property
    def output(self) -> str:
        return self.stdout + self.stderr

    def describe(self) -> str:
        """The command, its exit status and the ends of its output (for assertion messages)."""
        return (
            f"{' '.join(self.command)} exited with {self.returncode}\n"
            f"--- stdout (end)\n{self.stdout[-3000:]}\n--- stderr (end)\n{self.stderr[-3000:]}"
        )


def run(command: list[str], case: Path, env: dict[str, str]) -> Run:
    """Run an OpenFOAM command in a case folder; a log is kept there as log.<command>."""
    completed = subprocess.run(
        command,
        cwd=case,
        env=env,
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT_SECONDS,
        check=False,
    )
    (case / f"log.{Path(command[0]).name}").write_text(completed.stdout + completed.stderr)
    return Run(command, completed.returncode, completed.stdout, completed.stderr)


def copy_case(name: str, destination: Path) -> Path:
    """A fresh copy of tests/cases/<name> under destination."""
    case = destination / name
    shutil.copytree(CASES / name, case)
    return case


def set_entry(path: Path, keyword: str, value: str | None) -> None:
    """Set `keyword value;` on the line that holds the keyword, or drop the line (value None).

    The keyword must occur exactly once as the first word of a line, so that a test cannot
    silently edit the wrong entry.
    """
    text = path.read_text()
    pattern = re.compile(rf"^(\s*){re.escape(keyword)}\s+[^;]*;[^\n]*\n", re.MULTILINE)
    matches = pattern.findall(text)
    if len(matches) != 1:
        raise AssertionError(f"{path}: expected one '{keyword}' entry, found {len(matches)}")
    replacement = "" if value is None else rf"\g<1>{keyword} {value};\n"
    path.write_text(pattern.sub(replacement, text))


def add_entry(path: Path, after_keyword: str, keyword: str, value: str) -> None:
    """Insert `keyword value;` after the line holding after_keyword."""
    text = path.read_text()
    pattern = re.compile(rf"^(\s*){re.escape(after_keyword)}\s+[^;]*;[^\n]*\n", re.MULTILINE)
    if len(pattern.findall(text)) != 1:
        raise AssertionError(f"{path}: expected one '{after_keyword}' entry")
    path.write_text(pattern.sub(rf"\g<0>\g<1>{keyword} {value};\n", text))


def latest_time(case: Path) -> Path:
    """The latest time folder the solver wrote (not 0)."""
    times = []
    for folder in case.iterdir():
        try:
            value = float(folder.name)
        except ValueError:
            continue
        if folder.is_dir() and value > 0:
            times.append((value, folder))
    if not times:
        raise AssertionError(f"{case}: no time folder was written")
    return max(times)[1]


_NUMBER = r"[-+0-9.eEinfa]+"


def _parse_values(text: str) -> list[float] | list[tuple[float, ...]]:
    vectors = re.findall(rf"\(\s*({_NUMBER})\s+({_NUMBER})\s+({_NUMBER})\s*\)", text)
    if vectors:
        return [tuple(float(c) for c in v) for v in vectors]
    return [float(v) for v in text.split()]


def read_internal_field(path: Path, cells: int) -> list:
    """The internal field of an ascii volScalarField/volVectorField, expanded to `cells` values."""
    text = path.read_text()
    match = re.search(r"^internalField\s+(uniform|nonuniform)\s+(.*?);\s*$", text, re.MULTILINE | re.DOTALL)
    if not match:
        raise AssertionError(f"{path}: no internalField")
    kind, body = match.groups()
    if kind == "uniform":
        values = _parse_values(body.strip())
        if len(values) != 1:
            raise AssertionError(f"{path}: cannot read uniform value {body!r}")
        return values * cells
    body = body.split("(", 1)[1].rsplit(")", 1)[0]  # List<...> N ( ... )
    values = _parse_values(body)
    if len(values) != cells:
        raise AssertionError(f"{path}: {len(values)} values, expected {cells}")
    return values


def all_finite(values) -> bool:
    flat = [c for v in values for c in (v if isinstance(v, tuple) else (v,))]
    return all(math.isfinite(c) for c in flat)
