"""The OpenFOAM environment of the project's etc/bashrc, for running Debian's binaries."""

from __future__ import annotations

import functools
import os
import subprocess
from pathlib import Path

PROJECT_ROOT = Path(__file__).resolve().parents[3]


def project_root() -> Path:
    """The checkout's top folder (python/compliant_spheres/harness/../../..)."""
    return PROJECT_ROOT


@functools.cache
def foam_environment() -> dict[str, str]:
    """os.environ after sourcing etc/bashrc (which ./Allwmake writes)."""
    bashrc = PROJECT_ROOT / "etc" / "bashrc"
    if not bashrc.is_file():
        raise RuntimeError(f"{bashrc} is missing: run ./Allwmake first")
    env = {**os.environ, "USER": os.environ.get("USER") or "root"}
    dump = subprocess.run(
        ["bash", "-c", f'source "{bashrc}" >/dev/null 2>&1; env -0'], check=True, capture_output=True, env=env
    ).stdout
    result = dict(item.split("=", 1) for item in dump.decode().split("\0") if "=" in item)
    if "WM_PROJECT_DIR" not in result:
        raise RuntimeError(f"sourcing {bashrc} did not set WM_PROJECT_DIR")
    library = Path(result.get("FOAM_USER_LIBBIN", "")) / "libcompliantSpheres.so"
    if not library.is_file():
        raise RuntimeError(f"{library} is missing: run ./Allwmake first")
    return result
