"""Running LAMMPS: serial `lmp` or `mpirun -np N lmp`, a progress bar fed by the thermo lines.

The child's output goes to its log (LAMMPS' own `-log`); a failure raises RunError with the
log's last lines; Ctrl-C or SIGTERM stops the child and re-raises (what it wrote stays).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path

from tqdm import tqdm

from ..openfoam.run import RunError, tail, terminate

LAMMPS = "lmp"


def _raise_interrupt(signum: int, frame: object) -> None:
    """SIGTERM handler: behave like Ctrl-C."""
    raise KeyboardInterrupt


@contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """Within: SIGTERM raises KeyboardInterrupt, so the running LAMMPS is stopped and finished
    segments are kept, as on Ctrl-C."""
    previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def lammps_command(input_name: str, log_name: str, variables: Mapping[str, str], ranks: int) -> list[str]:
    """The command line of one LAMMPS run."""
    executable = shutil.which(LAMMPS)
    if executable is None:
        raise FileNotFoundError("lmp (LAMMPS) is not on PATH: apt-get install lammps")
    command = [executable, "-nocite", "-in", input_name, "-log", log_name]
    for name, value in variables.items():
        command += ["-var", name, str(value)]
    if ranks > 1:
        launcher = ["mpirun", "--oversubscribe", "-np", str(ranks)]
        if os.geteuid() == 0:
            launcher.insert(1, "--allow-run-as-root")
        command = launcher + command
    return command


def _step(line: str) -> int | None:
    """The step of a thermo line (its first field an integer, the line all numbers), else None."""
    fields = line.split()
    if not fields or not fields[0].isdigit():
        return None
    try:
        [float(field) for field in fields[1:]]
    except ValueError:
        return None
    return int(fields[0])


def run_lammps(
    folder: Path,
    input_name: str,
    log_name: str,
    variables: Mapping[str, str] | None = None,
    ranks: int = 1,
    steps: tuple[int, int] | None = None,
    bar: tqdm | None = None,
) -> float:
    """Run one LAMMPS input in folder; `bar` advances with the steps in `steps` = (first, last)."""
    folder = Path(folder)
    command = lammps_command(input_name, log_name, variables or {}, ranks)
    start = time.perf_counter()
    process = subprocess.Popen(
        command, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1
    )
    done = 0
    try:
        assert process.stdout is not None
        for line in process.stdout:
            step = _step(line)
            if step is not None and steps is not None and bar is not None and steps[0] <= step <= steps[1]:
                bar.update(step - steps[0] - done)
                done = step - steps[0]
        process.wait()
    except BaseException:
        terminate(process)
        raise
    if process.returncode != 0:
        log = folder / log_name
        raise RunError(
            f"{' '.join(command)} failed in {folder} (exit {process.returncode}); last lines of {log}:\n"
            f"{tail(log)}"
        )
    if steps is not None and bar is not None:
        bar.update(steps[1] - steps[0] - done)
    return time.perf_counter() - start
