"""The OpenFOAM environment of the project's etc/bashrc, for running Debian's binaries.

The package does not guess where the build is from its own location: the checkout that built
libcompliantSpheres.so is `$COMPLIANT_SPHERES_DIR` (exported by etc/bashrc and the tutorials'
Allrun), else the one etc/python-env.sh recorded in the Python environment it set up
(`<venv>/compliant-spheres-checkout`).
"""

from __future__ import annotations

import functools
import os
import subprocess
import sys
from pathlib import Path

CHECKOUT_RECORD = "compliant-spheres-checkout"  # written into the venv by etc/python-env.sh


def checkout() -> Path:
    """The checkout whose etc/bashrc and build the runs use (see the module docstring)."""
    named = os.environ.get("COMPLIANT_SPHERES_DIR")
    if named:
        return Path(named)
    record = Path(sys.prefix) / CHECKOUT_RECORD
    if record.is_file():
        return Path(record.read_text().strip())
    raise RuntimeError(
        "COMPLIANT_SPHERES_DIR is not set and this Python environment was not set up by etc/python-env.sh: "
        "source <checkout>/etc/bashrc (or set COMPLIANT_SPHERES_DIR to the checkout) first"
    )


@functools.cache
def foam_environment() -> dict[str, str]:
    """os.environ after sourcing the checkout's etc/bashrc (which ./Allwmake writes)."""
    bashrc = checkout() / "etc" / "bashrc"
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
