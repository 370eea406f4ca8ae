"""Shared fixtures: the project root and the OpenFOAM environment of etc/bashrc."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

PROJECT_ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def project_root() -> Path:
    """The checkout's top folder."""
    return PROJECT_ROOT


@pytest.fixture(scope="session")
def foam_env() -> dict[str, str]:
    """os.environ after sourcing etc/bashrc (./Alltest runs ./Allwmake first)."""
    bashrc = PROJECT_ROOT / "etc" / "bashrc"
    if not bashrc.is_file():
        pytest.fail(f"{bashrc} is missing: run ./Allwmake (./Alltest does) before the OpenFOAM tests")
    dump = subprocess.run(
        ["bash", "-c", f'source "{bashrc}" >/dev/null 2>&1; env -0'],
        check=True,
        capture_output=True,
        env={**os.environ, "USER": os.environ.get("USER", "root")},
    ).stdout
    env = dict(item.split("=", 1) for item in dump.decode().split("\0") if "=" in item)
    if "WM_PROJECT_DIR" not in env:
        pytest.fail("etc/bashrc did not set WM_PROJECT_DIR")
    return env
