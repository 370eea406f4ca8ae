"""tutorials/hStop: its cases as compare.py builds them, its Pouliquen fit and its command line.

The tutorial runs 12 CFD cases (about 25 min; even its thinnest stopping layer alone takes 6 min, too
long for the suite); here its case list and scenes are checked for the h_stop values it measured (no
1-D shooting). That a layer below h_stop stops, and the local model's keeps flowing, is
tests/openfoam/test_conduction.py::test_layer_below_h_stop_comes_to_rest (a 2.5 σ layer at 24°).
"""

from __future__ import annotations

import math
import subprocess
import sys

import pytest
from tutorial_scripts import TUTORIALS, compare_script

STOPS = {24.0: 4.18 * 5e-4, 25.0: 2.51 * 5e-4, 27.0: 1.38 * 5e-4}  # the README's h_stop (m)


def test_cases_and_scenes() -> None:
    """3 angles × 3 multiples with conduction and the local model below h_stop; a thin layer gets ≥ 8
    cells and a step that lands on every written time; the stopping runs 0.4 s, the others less."""
    compare = compare_script("hStop")
    cases = compare.cases(STOPS)
    assert len(cases) == 12 and len({case.name for case in cases}) == 12
    for case in cases:
        scene = compare.scene_of(case)
        layer_cells = scene.mesh.cells_across * case.depth / scene.flow.height
        assert layer_cells >= 7.9 and scene.mesh.cells_along == 1
        steps = scene.numerics.end_time / scene.numerics.delta_t
        assert abs(steps - round(steps)) < 1e-6
        below = case.depth < case.h_stop
        conducting = "conduction" in case.effects
        assert scene.numerics.end_time == (0.4 if below and conducting else 0.2 if conducting else 0.05)
        assert math.isclose(scene.flow.theta, case.theta)


def test_pouliquen_fit_by_hand() -> None:
    """h_stop(θ) = L (tanθ2 − tanθ)/(tanθ − tanθ1): L at tanθ = (tanθ1 + tanθ2)/2, 0 at θ2."""
    compare = compare_script("hStop")
    t1, t2 = math.tan(math.radians(20.9)), math.tan(math.radians(32.76))
    assert compare.pouliquen_h_stop(math.degrees(math.atan(0.5 * (t1 + t2)))) == pytest.approx(
        1.65, rel=1e-12
    )
    assert compare.pouliquen_h_stop(32.76) == pytest.approx(0.0, abs=1e-12)


def test_help() -> None:
    """compare.py --help names both subcommands."""
    done = subprocess.run(
        [sys.executable, str(TUTORIALS / "hStop" / "compare.py"), "--help"], capture_output=True, text=True
    )
    assert done.returncode == 0 and "run" in done.stdout and "report" in done.stdout
