"""Every program the project starts and every system path it reads comes from etc/system-packages.

A machine where something was installed by hand cannot fool this test: it finds the programs in
the code itself (every string that names a command in Python lists, tuples and constants, and
every command word of the shell scripts), asks dpkg which package owns each, and requires that
package to be declared in etc/system-packages, to be pulled in by a declared one, or to be part
of Debian's required/important base.
"""

from __future__ import annotations

import ast
import functools
import os
import re
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DECLARED = ROOT / "etc" / "system-packages"
WORD = re.compile(r"^[A-Za-z][A-Za-z0-9_.+-]*$")
SYSTEM_PATH = re.compile(r"^/(usr|etc|lib|opt|bin|sbin)/[^\s'\"$]*$")
# Programs we know the code runs: the scan must find each (else the scan itself is broken).
KNOWN = {
    "twoPhaseEulerFoam": "openfoam",
    "blockMesh": "openfoam",
    "setFields": "openfoam",
    "decomposePar": "openfoam",
    "reconstructPar": "openfoam",
    "mpirun": "openmpi-bin",
    "lmp": "lammps",
    "g++": "g++",
    "valgrind": "valgrind",
    "callgrind_annotate": "valgrind",
}
SHELL_FILES = ["Allwmake", "Allwclean", "Allrun", "Alltest", "Allclean", ".ci/run", "etc/bashrc"]
# Words that start a shell command: line starts and what follows | ; && || $( ` then do else.
COMMAND_START = re.compile(
    r"(?:^|[|;&`(]|\$\(|\bthen\b|\bdo\b|\belse\b|\bexec\b|\btime\b)\s*([A-Za-z][\w.+-]*)"
)


def declared_packages() -> list[str]:
    """The package names of etc/system-packages."""
    names = []
    for line in DECLARED.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            names.append(line.split()[0])
    return names


def python_files() -> list[Path]:
    """The project's Python sources (package, tests, benchmarks, tutorials, tools, examples)."""
    found = []
    for folder in ("python", "tests", "benchmarks", "tutorials", "tools", "examples"):
        found += [p for p in (ROOT / folder).rglob("*.py") if ".venv" not in p.parts]
    return sorted(found)


def shell_files() -> list[Path]:
    """The project's shell scripts."""
    found = [ROOT / name for name in SHELL_FILES]
    found += sorted((ROOT / "etc").glob("*.sh")) + sorted((ROOT / "benchmarks").glob("*.sh"))
    found += sorted((ROOT / "tutorials").glob("*/All*"))
    return [p for p in found if p.is_file()]


def python_strings(path: Path) -> list[tuple[str, int]]:
    """Strings that may name a program or a path: elements of list/tuple/set literals, UPPER_CASE
    constants, arguments of shutil.which, the first word of `bash -c` scripts, and paths."""
    tree = ast.parse(path.read_text())
    found: list[tuple[str, int]] = []
    for node in ast.walk(tree):
        values: list[ast.expr] = []
        if isinstance(node, ast.List | ast.Tuple | ast.Set):
            values = list(node.elts)
        elif isinstance(node, ast.Assign) and any(
            isinstance(t, ast.Name) and t.id.isupper() for t in node.targets
        ):
            values = [node.value]
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "which":
            values = list(node.args)
        for value in values:
            if isinstance(value, ast.Constant) and isinstance(value.value, str):
                found.append((value.value, value.lineno))
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and SYSTEM_PATH.match(node.value):
            found.append((node.value, node.lineno))
    return found


def shell_words(path: Path) -> list[tuple[str, int]]:
    """The command words and absolute system paths of a shell script (comments and heredocs skipped)."""
    found: list[tuple[str, int]] = []
    heredoc = None
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        if heredoc is not None:
            heredoc = None if line.strip() == heredoc else heredoc
            continue
        marker = re.search(r"<<-?\s*'?(\w+)'?", line)
        code = re.sub(r"(^|\s)#.*", "", line)
        found += [(m.group(1), number) for m in COMMAND_START.finditer(code)]
        found += [(w, number) for w in re.findall(r"/(?:usr|etc|lib|bin|sbin)/[\w./+-]+", code)]
        if marker:
            heredoc = marker.group(1)
    return found


def used_names() -> dict[str, list[str]]:
    """Every candidate program name or path, with the places it is used."""
    places: dict[str, list[str]] = {}
    for path in python_files():
        for text, line in python_strings(path):
            places.setdefault(text, []).append(f"{path.relative_to(ROOT)}:{line}")
    for path in shell_files():
        for text, line in shell_words(path):
            places.setdefault(text, []).append(f"{path.relative_to(ROOT)}:{line}")
    return places


def project_provided(path: Path) -> bool:
    """Whether a resolved program lives in what the project builds or installs itself."""
    return any(part in (".venv", ".openfoam", "platforms") for part in path.parts) or ROOT in path.parents


@functools.cache
def owner(path: str) -> str | None:
    """The Debian package that owns a file (through symbolic links, alternatives and /usr-merge), or None."""
    real = os.path.realpath(path)
    for candidate in (path, real, re.sub(r"^/usr/", "/", path), re.sub(r"^/usr/", "/", real)):
        done = subprocess.run(["dpkg", "-S", candidate], capture_output=True, text=True)
        owners = [line for line in done.stdout.splitlines() if not line.startswith("diversion by")]
        if done.returncode == 0 and owners:
            return owners[0].split(":", 1)[0].split(",")[0].strip()
    return None


def resolve(name: str) -> str | None:
    """A program name or absolute path as the file it is, or None if there is none here."""
    if name.startswith("/"):
        return name if os.path.isfile(name) else None  # a folder is owned by many packages
    if not WORD.match(name):
        return None
    return shutil.which(name, path=os.environ.get("PATH", "") + ":/usr/bin:/usr/sbin:/sbin:/bin")


@functools.cache
def provided_packages() -> frozenset[str]:
    """The declared packages, all they depend on (installed), and Debian's required/important base."""
    declared = declared_packages()
    closure = subprocess.run(
        [
            "apt-cache",
            "depends",
            "--recurse",
            "--installed",
            "--no-recommends",
            "--no-suggests",
            "--no-conflicts",
            "--no-breaks",
            "--no-replaces",
            "--no-enhances",
            *declared,
        ],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    names = {line.strip() for line in closure.splitlines() if line and not line.startswith(" ")}
    base = subprocess.run(
        ["dpkg-query", "-W", "-f=${Package} ${Priority}\n"], capture_output=True, text=True, check=True
    ).stdout
    names |= {
        line.split()[0] for line in base.splitlines() if line.split()[1:] in (["required"], ["important"])
    }
    return frozenset(name.split(":")[0] for name in names | set(declared))


def test_declared_packages_are_installed_by_the_set_up() -> None:
    """What etc/system-packages lists is installed (./Alltest ran the set-up before the tests)."""
    missing = subprocess.run(
        ["bash", "-c", ". etc/system-packages.sh && systemPackagesMissing"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert missing == []
    listed = subprocess.run(["etc/system-packages.sh", "--list"], cwd=ROOT, capture_output=True, text=True)
    assert listed.stdout.split() == declared_packages() and "openfoam" in listed.stdout


def test_scan_finds_the_programs_we_know_the_code_runs() -> None:
    """The scan is not blind: each program the harness, tests and benchmarks start is found."""
    names = used_names()
    assert set(KNOWN) <= set(names), sorted(set(KNOWN) - set(names))
    for program, package in KNOWN.items():
        found = resolve(program)
        assert found is not None, f"{program} is not installed"
        assert owner(found) == package, (program, found, owner(found))


def test_every_program_and_path_comes_from_a_declared_package() -> None:
    """dpkg's owner of every program and system path the code uses is provided by etc/system-packages."""
    provided = provided_packages()
    undeclared = []
    for name, places in sorted(used_names().items()):
        found = resolve(name)
        if found is None or project_provided(Path(found)):
            continue
        package = owner(found)
        if package is not None and package not in provided:
            undeclared.append(f"{name} ({found}, package {package}) used at {', '.join(places[:3])}")
    assert not undeclared, "add these packages to etc/system-packages:\n" + "\n".join(undeclared)


def test_debian_examples_come_from_the_fetched_source_tree() -> None:
    """Debian's fluidisedBed comes from .openfoam/ (./Allwmake): package openfoam-examples is not needed."""
    assert "openfoam-examples" not in declared_packages()
    binary_package_examples = [n for n in used_names() if n.startswith("/") and "openfoam-examples" in n]
    assert binary_package_examples == []
    listed = (ROOT / "etc" / "openfoam-source-dirs").read_text()
    assert "tutorials/multiphase/twoPhaseEulerFoam/laminar/fluidisedBed" in listed
