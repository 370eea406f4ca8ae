"""[parallel] across hosts (issue 34): the keys, their named errors, the decomposition that fits the mesh,
and the mpirun command line they give."""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

import pytest

from compliant_spheres.openfoam.run import Hosts, host_options, solver_command
from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.case_files import decompose_par_dict, decomposition_split
from compliant_spheres.scenes.scene_file import scene_to_toml

RAW = {
    "scene": {"name": "h"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kappa_star": 1e9},
    "flow": {"phi": 0.61},
    "numerics": {"delta_t": 1e-4, "end_time": 1e-3},
}
ACROSS = {"ranks": 2, "hosts": "nodeA:1,nodeB:1", "agent": "netns", "network": "10.77.0.0/24"}


def scene(parallel: dict, **mesh: int):
    """A homogeneous-shear scene with this [parallel] table (and [mesh])."""
    return scene_from_dict({**RAW, "parallel": parallel, "mesh": mesh})


def test_hosts_load_and_survive_the_case_copy() -> None:
    """The keys load as given and the case's scene.toml reads back to the same scene."""
    loaded = scene(ACROSS)
    assert (loaded.parallel.hosts, loaded.parallel.agent, loaded.parallel.network) == (
        "nodeA:1,nodeB:1",
        "netns",
        "10.77.0.0/24",
    )
    assert scene_from_dict(tomllib.loads(scene_to_toml(loaded))) == loaded
    assert "hosts" not in scene_to_toml(scene({"ranks": 2}))  # unset keys stay out: old copies still match


@pytest.mark.parametrize(
    ("parallel", "message"),
    [
        (
            {"ranks": 2, "hosts": "a:1,b:1", "hostfile": "/etc/hostname"},
            "parallel.hosts and parallel.hostfile exclude",
        ),
        (
            {"ranks": 2, "hosts": "a:0,b:1"},
            "parallel.hosts = 'a:0,b:1' is out of range at 'a:0'; admissible: host",
        ),
        ({"ranks": 2, "hosts": "a b"}, "admissible: host[:slots], comma-separated"),
        ({"ranks": 3, "hosts": "a:1,b:1"}, "2 slot(s) for parallel.ranks = 3; admissible: at least"),
        ({"ranks": 1, "hosts": "a:1"}, "parallel.ranks = 1 is out of range with parallel.hosts"),
        (
            {"ranks": 2, "hostfile": "hosts.txt"},
            "parallel.hostfile = 'hosts.txt' is out of range; admissible: an absolute path",
        ),
        (
            {"ranks": 2, "agent": "netns"},
            "parallel.agent = 'netns' needs parallel.hosts or parallel.hostfile",
        ),
        ({"ranks": 2, "network": "eth0"}, "parallel.network = 'eth0' needs parallel.hosts"),
        ({**ACROSS, "agent": "rsh"}, "parallel.agent = 'rsh' is out of range; admissible: ssh, netns"),
        ({**ACROSS, "network": "10.77.0.0/33"}, "parallel.network = '10.77.0.0/33' is out of range at"),
        (
            {**ACROSS, "network": "a-name-much-too-long"},
            "admissible: subnets such as 10.77.0.0/24 or interface",
        ),
        (
            {"ranks": 2, "method": "scotch"},
            "parallel.method = 'scotch' is out of range; admissible: simple, hier",
        ),
        ({"ranks": 2, "hosts": ["a:1", "b:1"]}, "parallel.hosts = ['a:1', 'b:1'] must be a string"),
    ],
)
def test_bad_parallel_keys_are_named(parallel: dict, message: str) -> None:
    """Each wrong value or combination is a ValueError naming the key and what is admissible."""
    with pytest.raises(ValueError) as error:
        scene(parallel)
    assert message in str(error.value)


def test_hostfile_is_passed_to_mpirun(tmp_path: Path) -> None:
    """An existing absolute hostfile loads and becomes mpirun's --hostfile, with the environment passed on."""
    hostfile = tmp_path / "hosts"
    hostfile.write_text("nodeA slots=1\nnodeB slots=1\n")
    loaded = scene({"ranks": 2, "hostfile": str(hostfile)})
    environment = {"FOAM_SIGFPE": "false", "WM_PROJECT_DIR": "/x", "LD_LIBRARY_PATH": "/y", "HOME": "/root"}
    options = host_options(Hosts(hostfile=loaded.parallel.hostfile), environment)
    assert options[:2] == ["--hostfile", str(hostfile)]
    assert [options[i + 1] for i, o in enumerate(options) if o == "-x"] == sorted(
        ["FOAM_SIGFPE", "WM_PROJECT_DIR", "LD_LIBRARY_PATH"]
    )
    assert "plm_rsh_agent" not in options and "btl" not in options  # ssh, OpenMPI's choice of transport
    missing = scene({"ranks": 2, "hostfile": "/nonexistent/hosts"})  # loads (`check` of a copied case)
    with pytest.raises(
        ValueError, match="hostfile = '/nonexistent/hosts' is out of range; admissible: an existing"
    ):
        host_options(Hosts(hostfile=missing.parallel.hostfile), {})  # the run refuses it


def test_netns_agent_and_tcp_network_on_the_command_line() -> None:
    """agent = "netns": OpenMPI starts the remote orteds with tools/netns-launch (an executable of the
    checkout), unbound, over TCP on the subnet named for both the ranks' and the daemons' traffic."""
    options = host_options(Hosts("nodeA:1,nodeB:1", None, "netns", "10.77.0.0/24"), {})
    pairs = {options[i + 1]: options[i + 2] for i, o in enumerate(options[:-2]) if o == "--mca"}
    assert options[:2] == ["--host", "nodeA:1,nodeB:1"]
    agent = Path(pairs["plm_rsh_agent"])
    assert agent.name == "netns-launch" and os.access(agent, os.X_OK)
    assert pairs["plm_rsh_no_tree_spawn"] == "1" and options[options.index("--bind-to") + 1] == "none"
    assert (pairs["pml"], pairs["btl"]) == ("ob1", "tcp,self")
    assert pairs["btl_tcp_if_include"] == pairs["oob_tcp_if_include"] == "10.77.0.0/24"


def test_local_ranks_keep_the_plain_command() -> None:
    """Without hosts the solver's command line is what it was before issue 34."""
    assert solver_command(1) == ["twoPhaseEulerFoam"]
    assert solver_command(2) == [
        "mpirun",
        "--allow-run-as-root",
        "--oversubscribe",
        "-np",
        "2",
        "twoPhaseEulerFoam",
        "-parallel",
    ]


@pytest.mark.parametrize(
    ("ranks", "cells", "split"),
    [
        (1, (4, 20, 1), (1, 1, 1)),
        (2, (4, 20, 1), (1, 2, 1)),  # slabs across the gap: 4 faces between them, not 20
        (2, (100, 20, 1), (2, 1, 1)),  # a long channel is cut along it: 20 faces, not 100
        (4, (40, 40, 1), (2, 2, 1)),
        (3, (1, 40, 1), (1, 3, 1)),  # a 1-D column: only across
        (5, (2, 3, 1), (1, 5, 1)),  # nothing fits: slabs, as before
    ],
)
def test_simple_split_fits_the_mesh(
    ranks: int, cells: tuple[int, int, int], split: tuple[int, int, int]
) -> None:
    """n = (nx ny nz): a product of ranks, no direction cut finer than its cells, fewest shared faces."""
    assert decomposition_split(ranks, cells) == split


def test_generated_decomposition_follows_the_scene(tmp_path: Path) -> None:
    """The case's decomposeParDict: the method asked for and the split of the scene's mesh."""
    from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

    from compliant_spheres.harness.pipeline import prepare_case

    case = prepare_case(
        scene({"ranks": 2, "method": "hierarchical"}, cells_across=6, cells_along=40), tmp_path / "c"
    )
    written = ParsedParameterFile(str(case / "system" / "decomposeParDict"))
    assert (written["method"], written["numberOfSubdomains"]) == ("hierarchical", 2)
    assert str(written["coeffs"]["n"]).split() == ["(2", "1", "1)"] and written["coeffs"]["order"] == "xyz"
    assert decompose_par_dict(3)["coeffs"]["n"] == "(1 3 1)"  # without the mesh: slabs across the gap
