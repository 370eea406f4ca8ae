"""The Python tree is ruff clean (check and format), with the project's ruff.toml."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def test_ruff_check_and_format(project_root: Path) -> None:
    """`ruff check` and `ruff format --check` pass on every Python file of the tree."""
    ruff = [sys.executable, "-m", "ruff"]
    paths = ["python", "tests", "benchmarks", "tools", "tutorials", "examples"]
    check = subprocess.run([*ruff, "check", *paths], cwd=project_root, capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr
    fmt = subprocess.run(
        [*ruff, "format", "--check", *paths], cwd=project_root, capture_output=True, text=True
    )
    assert fmt.returncode == 0, fmt.stdout + fmt.stderr
