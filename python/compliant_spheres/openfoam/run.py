"""Run a case: blockMesh, (decomposePar,) the solver, (reconstructPar,) with logs kept.

A progress bar follows the solver's `Time = ` lines; a failing step raises RunError with
the last lines of its log. Ctrl-C or SIGTERM stops the child cleanly and re-raises: what
the solver had written stays on disk.
"""

from __future__ import annotations

import re
import signal
import subprocess
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from tqdm import tqdm

from .environment import foam_environment

TIME_LINE = re.compile(r"^Time = ([0-9.eE+-]+)\s*$")
SOLVER = "twoPhaseEulerFoam"


_LIVE: set[subprocess.Popen] = set()
_LIVE_LOCK = threading.Lock()


def solver_environment() -> dict[str, str]:
    """The OpenFOAM environment with floating-point traps off (FOAM_SIGFPE=false): a flow that
    leaves the model's domain then reaches the library's own check at the end of the step, which
    stops the run naming the cell, the field and the likely cause (the elastic time step), before
    anything of it is written; with the trap on, Debian's solver dies earlier, in its drag model,
    with a stack trace."""
    return {**foam_environment(), "FOAM_SIGFPE": "false"}


def terminate_all() -> None:
    """Stop every child this process started and that still runs (on an interrupt)."""
    with _LIVE_LOCK:
        live = list(_LIVE)
    for process in live:
        terminate(process)


class RunError(RuntimeError):
    """A step of a run failed; the message ends with the last lines of its log."""


@dataclass
class RunRecord:
    """What a run did: the logs it wrote and how long each step took (s)."""

    case: Path
    logs: dict[str, Path] = field(default_factory=dict)
    seconds: dict[str, float] = field(default_factory=dict)


def tail(path: Path, lines: int = 25) -> str:
    """The last lines of a log."""
    try:
        return "\n".join(path.read_text(errors="replace").splitlines()[-lines:])
    except FileNotFoundError:
        return "(no log)"


def terminate(process: subprocess.Popen) -> None:
    """Stop a child (and its MPI ranks) politely, then firmly."""
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def run_step(
    case: Path, command: Sequence[str], log_name: str, end_time: float | None = None, progress: bool = False
) -> float:
    """Run one command in the case folder, logging to log.<name>; return its wall time."""
    case = Path(case)
    log_path = case / f"log.{log_name}"
    start = time.perf_counter()
    bar = tqdm(
        total=end_time,
        desc=f"{case.name}: {log_name}",
        unit="s(sim)",
        leave=False,
        disable=not progress or end_time is None,
        bar_format="{l_bar}{bar}| {n:.4g}/{total:.4g} [{elapsed}<{remaining}]",
    )
    with open(log_path, "w") as log:
        process = subprocess.Popen(
            list(command),
            cwd=case,
            env=solver_environment(),
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            bufsize=1,
        )
        with _LIVE_LOCK:
            _LIVE.add(process)
        try:
            assert process.stdout is not None
            for line in process.stdout:
                log.write(line)
                match = TIME_LINE.match(line)
                if match and end_time is not None:
                    bar.update(float(match.group(1)) - bar.n)
            process.wait()
        except BaseException:
            terminate(process)
            raise
        finally:
            bar.close()
            with _LIVE_LOCK:
                _LIVE.discard(process)
    if process.returncode != 0:
        raise RunError(
            f"{' '.join(command)} failed in {case} (exit {process.returncode}); last lines of "
            f"{log_path}:\n{tail(log_path)}"
        )
    return time.perf_counter() - start


def run_case(
    case: Path, end_time: float, ranks: int = 1, progress: bool = False, mesh: bool = True
) -> RunRecord:
    """Mesh and solve a generated case, in parallel when ranks > 1 (mesh False: keep mesh and
    decomposition, and carry on from the latest time: a resumed run)."""
    case = Path(case)
    record = RunRecord(case)
    steps: list[tuple[str, list[str], float | None]] = [("blockMesh", ["blockMesh"], None)] if mesh else []
    if ranks > 1:
        if mesh or not (case / "processor0").is_dir():
            steps.append(("decomposePar", ["decomposePar", "-force"], None))
        steps += [
            (
                SOLVER,
                ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), SOLVER, "-parallel"],
                end_time,
            ),
            # every written time not yet reconstructed (a resumed run keeps those it has): the history
            # a user plots and a check reads, not only the latest (issue 34)
            ("reconstructPar", ["reconstructPar", "-newTimes"], None),
        ]
    else:
        steps.append((SOLVER, [SOLVER], end_time))
    for name, command, step_end in steps:
        record.seconds[name] = run_step(case, command, name, step_end, progress)
        record.logs[name] = case / f"log.{name}"
    return record
