"""A run across two hosts: two Linux network namespaces of this machine joined by a veth pair.

The test (as root) makes hosts `cs<pid>a` and `cs<pid>b`, 10.77.0.1/24 and 10.77.0.2/24 on the two
ends of a veth pair, and runs `compliant-spheres run` inside the first with `[parallel] hosts` naming
both, `agent = "netns"` (tools/netns-launch starts the orted of each host inside its namespace) and
TCP over the veth subnet. The smallest homogeneous-shear scene of test_harness_integration (jammed,
20 × 4 cells) runs decomposed on one rank a host; every cell must equal the serial run to 1e-10. An
interrupted run (SIGTERM after its first written time) resumes to the uninterrupted result. The 2-host
and the 2-local-rank wall times of the same `run` are printed (pytest -s shows them).

Skipped only when not root or when `ip netns` cannot make a namespace here. The namespaces (and the
veth pair, which goes with them) are deleted in the fixture's finalizer.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.harness.pipeline import run_scene
from compliant_spheres.openfoam.folders import processor_folders
from compliant_spheres.openfoam.read import read_fields, time_folders
from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.scene_file import scene_to_toml

SUBNET = "10.77.0.0/24"
# test_harness_integration's jammed scene at a tenth of its step: 30 steps, 3 written times, so that a
# SIGTERM sent once the first is written lands while the solver still runs (at 3 steps an unloaded
# machine finished the run first)
RAW = {
    "scene": {"name": "jammed"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kappa_star": 1e9},
    "flow": {"wall_velocity": 0.1, "gap": 0.01, "phi": 0.61},
    "model": {"nu_max": 1e6},
    "numerics": {"delta_t": 1e-5, "end_time": 3e-4, "write_interval": 1e-4},
}
FIELDS = ("alpha", "T", "p", "nut")
SOLVER_COMM = "twoPhaseEulerFoam"[:15]  # /proc/PID/comm keeps 15 characters


@dataclass(frozen=True)
class TwoHosts:
    """Two network namespaces joined by a veth pair: their names and each one's veth end."""

    names: tuple[str, str]
    links: tuple[str, str]

    def run(self, host: int, command: list[str], **options: object) -> subprocess.Popen:
        """Start a command inside one host's namespace (`ip netns exec` keeps the environment)."""
        return subprocess.Popen(["ip", "netns", "exec", self.names[host], *command], **options)

    def bytes_sent(self, host: int) -> int:
        """The bytes the host's veth end has sent (its TX counter)."""
        shown = ip("-n", self.names[host], "-s", "-j", "link", "show", "dev", self.links[host])
        return int(json.loads(shown)[0]["stats64"]["tx"]["bytes"])


def ip(*arguments: str) -> str:
    """Run iproute2's `ip`; a failure raises with its message."""
    done = subprocess.run(["ip", *arguments], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"ip {' '.join(arguments)}: {done.stderr.strip()}")
    return done.stdout


def remove_hosts(names: tuple[str, str], links: tuple[str, str]) -> None:
    """Delete the namespaces this test made (their veth ends go with them) and a veth left outside."""
    existing = ip("netns", "list")
    for name in names:
        if any(line.split()[:1] == [name] for line in existing.splitlines()):
            ip("netns", "delete", name)
    for link in links:
        if subprocess.run(["ip", "link", "show", link], capture_output=True).returncode == 0:
            ip("link", "delete", link)


@pytest.fixture(scope="module")
def hosts() -> Iterator[TwoHosts]:
    """Hosts cs<pid>a (10.77.0.1) and cs<pid>b (10.77.0.2), joined by a veth pair; deleted afterwards."""
    if os.geteuid() != 0:
        pytest.skip("making network namespaces needs root")
    if shutil.which("ip") is None:
        pytest.skip("iproute2's ip is not installed")
    tag = os.getpid() % 100000
    names, links = (f"cs{tag}a", f"cs{tag}b"), (f"csv{tag}a", f"csv{tag}b")
    if subprocess.run(["ip", "netns", "add", names[0]], capture_output=True).returncode != 0:
        pytest.skip("ip netns cannot make a network namespace here")
    try:
        ip("netns", "add", names[1])
        ip("link", "add", links[0], "type", "veth", "peer", "name", links[1])
        for number, (name, link) in enumerate(zip(names, links, strict=True), start=1):
            ip("link", "set", link, "netns", name)
            ip("-n", name, "addr", "add", f"10.77.0.{number}/24", "dev", link)
            ip("-n", name, "link", "set", link, "up")
            ip("-n", name, "link", "set", "lo", "up")
        yield TwoHosts(names, links)
    finally:
        remove_hosts(names, links)


def scene_file(folder: Path, name: str, parallel: dict) -> Path:
    """The scene with this [parallel] table, written as `compliant-spheres run` reads it."""
    raw = {**RAW, "scene": {"name": name}, "parallel": parallel}
    path = folder / f"{name}.toml"
    path.write_text(scene_to_toml(scene_from_dict(raw)))
    return path


def across(hosts: TwoHosts) -> dict:
    """The [parallel] table of a run with one rank on each host, TCP over the veth pair."""
    return {
        "ranks": 2,
        "hosts": f"{hosts.names[0]}:1,{hosts.names[1]}:1",
        "agent": "netns",
        "network": SUBNET,
    }


def run_command(scene: Path, case: Path, *extra: str) -> list[str]:
    """`compliant-spheres run SCENE --case CASE`."""
    return [
        sys.executable,
        "-m",
        "compliant_spheres",
        "run",
        str(scene),
        "--case",
        str(case),
        "--no-progress",
        *extra,
    ]


def solver_namespaces(case: Path, wanted: set[int]) -> set[int]:
    """The network namespaces (inodes) among `wanted` in which a twoPhaseEulerFoam of this case runs now."""
    found = set()
    for process in Path("/proc").iterdir():
        try:
            if not process.name.isdigit() or (process / "comm").read_text().strip() != SOLVER_COMM:
                continue
            if Path(os.readlink(process / "cwd")) != case.resolve():
                continue
            inode = os.stat(process / "ns" / "net").st_ino
        except OSError:  # the process ended meanwhile
            continue
        if inode in wanted:
            found.add(inode)
    return found


@dataclass
class Runs:
    """The serial run, the 2-host run and where they are."""

    serial: Path
    multihost: Path
    scene: Path  # the 2-host scene file
    namespaces_used: set[int]
    bytes_sent: tuple[int, int]
    seconds: dict[str, float]


# The 2-host run takes 8–45 s here. Once, in a fresh-clone suite under load (2026-12-24), OpenMPI's
# launch of the second host's daemon never reported back and mpirun waited for ever: past this
# deadline the run is killed (its daemons too) and started once more; a second hang fails the test
# rather than the CI's time limit
LAUNCH_DEADLINE = 180.0  # s


def stop_host_processes(hosts: TwoHosts, process: subprocess.Popen) -> None:
    """Kill a hung run: its process group, and what runs in the hosts' namespaces (the daemonised orteds)."""
    os.killpg(process.pid, signal.SIGKILL)
    process.communicate()
    for name in hosts.names:
        for pid in ip("netns", "pids", name).split():
            try:
                os.kill(int(pid), signal.SIGKILL)
            except ProcessLookupError:
                pass


def two_host_run(
    hosts: TwoHosts, scene: Path, case: Path, wanted: set[int]
) -> tuple[subprocess.Popen, str, str, set[int]]:
    """`run` in the first host, watching which namespaces its ranks run in; one retry after a hang."""
    for attempt in range(2):
        extra = ("--overwrite",) if attempt else ()
        process = hosts.run(
            0,
            run_command(scene, case, *extra),
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,
        )
        deadline, used = time.perf_counter() + LAUNCH_DEADLINE, set()
        while process.poll() is None and time.perf_counter() < deadline:
            used |= solver_namespaces(case, wanted)  # which namespaces the ranks run in, while they run
            time.sleep(0.05)
        if process.poll() is not None:
            stdout, stderr = process.communicate()
            return process, stdout, stderr, used
        stop_host_processes(hosts, process)
        print(
            f"the 2-host run hung for {LAUNCH_DEADLINE:.0f} s (attempt {attempt + 1}); killed",
            file=sys.stderr,
        )
    pytest.fail(
        f"the 2-host run hung twice for {LAUNCH_DEADLINE:.0f} s (OpenMPI's launch into the namespaces)"
    )


@pytest.fixture(scope="module")
def runs(hosts: TwoHosts, tmp_path_factory: pytest.TempPathFactory, foam_env: dict) -> Runs:
    """The serial run (here), the 2-host run (started in the first host), and a 2-local-rank run timed."""
    folder = tmp_path_factory.mktemp("multihost")
    serial = folder / "serial"
    run_scene(scene_from_dict(RAW), serial)
    scene, case = scene_file(folder, "twohosts", across(hosts)), folder / "twohosts"
    wanted = {os.stat(f"/run/netns/{name}").st_ino for name in hosts.names}
    sent = (hosts.bytes_sent(0), hosts.bytes_sent(1))
    start = time.perf_counter()
    process, stdout, stderr, used = two_host_run(hosts, scene, case, wanted)
    seconds = {"2 hosts": time.perf_counter() - start}
    assert process.returncode == 0, stdout + stderr
    sent = (hosts.bytes_sent(0) - sent[0], hosts.bytes_sent(1) - sent[1])
    local_scene, local_case = scene_file(folder, "twolocal", {"ranks": 2}), folder / "twolocal"
    start = time.perf_counter()
    local = subprocess.run(run_command(local_scene, local_case), capture_output=True, text=True, timeout=120)
    seconds["2 local ranks"] = time.perf_counter() - start
    assert local.returncode == 0, local.stdout + local.stderr
    return Runs(serial, case, scene, used, sent, seconds)


def assert_same_fields(case: Path, reference: Path, time_name: str | None = None) -> None:
    """Every cell of alpha, T, p, nut to 1e-10 relative; U to 1e-10 of the wall speed."""
    a, b = read_fields(case, time_name), read_fields(reference, time_name)
    assert a.time == b.time
    for name in FIELDS:
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=1e-10, atol=0, err_msg=name)
    np.testing.assert_allclose(a.U, b.U, rtol=0, atol=1e-10 * RAW["flow"]["wall_velocity"])


def test_two_hosts_equal_serial(runs: Runs, capsys: pytest.CaptureFixture) -> None:
    """One rank in each namespace, over TCP on the veth pair: every written time equals the serial run."""
    assert len(runs.namespaces_used) == 2  # a rank was seen in each host's namespace
    assert min(runs.bytes_sent) > 100_000  # and both sent their halo and reductions over the veth pair
    assert [p.name for p in processor_folders(runs.multihost)] == ["processor0", "processor1"]
    assert time_folders(runs.multihost) == time_folders(runs.serial) == ["0.0001", "0.0002", "0.0003"]
    for time_name in time_folders(runs.serial):
        assert_same_fields(runs.multihost, runs.serial, time_name)
    with capsys.disabled():
        shown = ", ".join(f"{key} {value:.1f} s" for key, value in runs.seconds.items())
        print(f"\nmulti-host wall time of `run` (30 steps, 80 cells): {shown}")


def complete_everywhere(case: Path, time_name: str) -> bool:
    """Whether every processor holds the time with all its 0/ fields and the model's Theta."""
    processors = processor_folders(case)
    for processor in processors:
        if not (processor / "0").is_dir():  # decomposePar is still writing the processor folders
            return False
        wanted = {f.name for f in (processor / "0").iterdir()} | {"Theta.particles", "pParticle.particles"}
        folder = processor / time_name
        if not folder.is_dir() or not wanted <= {f.name for f in folder.iterdir()}:
            return False
    return len(processors) == 2


def test_interrupted_run_across_hosts_resumes(runs: Runs, hosts: TwoHosts, tmp_path: Path) -> None:
    """SIGTERM after the first written time: exit 130, the time kept in both processors; `run --resume`
    (again from the first host) carries on from it and ends at the uninterrupted 2-host run's fields."""
    case = tmp_path / "twohosts"
    command = run_command(runs.scene, case)
    process = hosts.run(0, command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while time.time() < deadline and process.poll() is None and not complete_everywhere(case, "0.0001"):
        time.sleep(0.05)
    process.send_signal(signal.SIGTERM)  # `ip netns exec` execs: this is the harness itself
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130, stderr
    assert "0.0003" not in time_folders(case / "processor0")  # it stopped before its end
    resumed = hosts.run(0, [*command, "--resume"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stdout, stderr = resumed.communicate(timeout=120)
    assert resumed.returncode == 0 and "PASS" in stdout, stdout + stderr
    log = (case / "log.twoPhaseEulerFoam").read_text()
    first_step = float(log.split("\nTime = ", 1)[1].split()[0])
    assert first_step > 1e-4  # carried on from a written time, did not restart
    assert (case / "log.twoPhaseEulerFoam.1").is_file()  # the interrupted run's log is kept
    assert time_folders(case) == ["0.0001", "0.0002", "0.0003"]
    for time_name in time_folders(case):
        assert_same_fields(case, runs.multihost, time_name)
