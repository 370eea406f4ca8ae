#!/usr/bin/env python3
"""docs/hard-cases.md, regenerated: what issue 5 tried and what came out, every number measured now.

    .venv/bin/python tools/hard_cases_report.py [--out PAGE] [--cases FOLDER] [--no-progress]

A tool of the repository, not of the package: it runs the project's tests and compiler. Three
parts, each rerun:
1. the pointwise stress matrix through the Python reference, and a stride of it through both CSV
   tools (the C++ utility of ./Allwmake, or built here with g++ from src/);
2. every CFD hard case of tests/hard_cases/ run to its end time (hard_cases.run_hard_case);
3. the bad-input tests, run with pytest and counted by kind from their JUnit report.
"""

from __future__ import annotations

import argparse
import csv
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from compliant_spheres import stress_matrix as matrix
from compliant_spheres.harness.hard_cases import HardCaseOutcome, run_hard_case
from compliant_spheres.scenes import load_scene
from compliant_spheres.scenes.schema import Scene
from compliant_spheres.table import INPUT_COLUMNS, evaluate_rows

ROOT = Path(__file__).resolve().parent.parent  # the checkout this tool is part of
CASES_DIR = ROOT / "tests" / "hard_cases"
sys.path.insert(0, str(ROOT / "tests"))  # the tests' one C++ = Python comparison and its tolerance
from cross_helpers import COMPARED, CROSS_TOLERANCE, relative_difference  # noqa: E402

CROSS_STRIDE = 250  # as tests/cross/test_stress_matrix.py
BAD_INPUT_TESTS = {
    # kind: (test file, pytest -k expression or None)
    "compliantSpheresCoeffs keyword (FOAM FATAL IO ERROR)": [
        ("tests/openfoam/test_openfoam_library.py", "bad_coefficient or missing_coefficient"),
        ("tests/openfoam/test_bad_input_suite.py", "test_bad_coefficient"),
    ],
    "Python argument (ValueError)": [
        ("tests/unit/test_model_bad_input.py", None),
        ("tests/openfoam/test_bad_input_suite.py", "test_bad_python_argument"),
    ],
    "scene file (error before any case is written)": [
        ("tests/openfoam/test_harness_integration.py", "bad_scene or malformed"),
        ("tests/unit/test_scene.py", "unknown_kind"),
        ("tests/openfoam/test_bad_input_suite.py", "test_bad_scene_value or duplicated_key"),
    ],
    "interrupted run (SIGINT/SIGTERM; resume)": [
        ("tests/openfoam/test_harness_integration.py", "interrupted_sweep"),
        ("tests/openfoam/test_bad_input_suite.py", "interrupted_run or resume_refuses or results_unasked"),
    ],
}


@dataclass
class CrossResult:
    """The stride of the matrix through both CSV tools."""

    states: int
    disagreements: int
    largest_difference: float
    regimes: dict[str, int]


def cpp_utility(workdir: Path) -> Path:
    """compliantSpheresEvaluate: the one ./Allwmake built, else built here with g++ from src/."""
    built = ROOT / "platforms" / "linux64GccDPInt32Opt" / "bin" / "compliantSpheresEvaluate"
    if built.is_file():
        return built
    target = workdir / "compliantSpheresEvaluate"
    source = ROOT / "src" / "utilities" / "compliantSpheresEvaluate" / "compliantSpheresEvaluate.C"
    include = ROOT / "src" / "compliantSpheres"
    subprocess.run(["g++", "-std=c++11", "-O2", f"-I{include}", str(source), "-o", str(target)], check=True)
    return target


def cross_check() -> CrossResult:
    """Every CROSS_STRIDE-th matrix state through the C++ utility and the Python CSV evaluator."""
    rows = matrix.csv_rows(CROSS_STRIDE)
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        states, output = work / "states.csv", work / "cpp.csv"
        with open(states, "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(INPUT_COLUMNS)
            writer.writerows(rows)
        subprocess.run([str(cpp_utility(work)), "-input", str(states), "-output", str(output)], check=True)
        with open(output, newline="") as handle:
            cpp = list(csv.DictReader(handle))
        with open(states, newline="") as handle:
            python = evaluate_rows(list(csv.DictReader(handle)))
    disagreements, largest, regimes = 0, 0.0, {}
    for ours, theirs in zip(cpp, python, strict=True):
        regimes[ours["regime"]] = regimes.get(ours["regime"], 0) + 1
        worst = max(relative_difference(float(ours[name]), float(theirs[name])) for name in COMPARED)
        largest = max(largest, worst)
        disagreements += worst > CROSS_TOLERANCE or ours["regime"] != theirs["regime"]
    return CrossResult(len(rows), disagreements, largest, regimes)


def run_cases(cases_dir: Path, progress: bool) -> list[tuple[str, HardCaseOutcome, str]]:
    """Every scene of tests/hard_cases/, run to its end time; (name, outcome, extra note)."""
    results = []
    scenes = sorted(CASES_DIR.glob("*.toml"))
    for path in tqdm(scenes, desc="hard cases", unit="case", disable=not progress):
        scene = load_scene(path)
        outcome = run_hard_case(scene, cases_dir / path.stem)
        note = outcome.check.summary().split("; ", 1)[-1] if outcome.check is not None else ""
        results.append((path.stem, outcome, note))
    return results


def run_bad_inputs() -> dict[str, tuple[int, int]]:
    """(tests run, passed) per kind of bad input, from pytest's JUnit report."""
    counts = {}
    with tempfile.TemporaryDirectory() as folder:
        for kind, selections in BAD_INPUT_TESTS.items():
            total = passed = 0
            for number, (path, expression) in enumerate(selections):
                report = Path(folder) / f"{len(counts)}-{number}.xml"
                command = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", path]
                command += ["--junitxml", str(report)] + (["-k", expression] if expression else [])
                subprocess.run(command, cwd=ROOT, capture_output=True, env={**os.environ}, check=False)
                for case in ElementTree.parse(report).getroot().iter("testcase"):
                    total += 1
                    passed += not any(child.tag in ("failure", "error", "skipped") for child in case)
            counts[kind] = (total, passed)
    return counts


def time_steps(scene: Scene) -> int:
    """The run's time steps (the log has one `compliantSpheres:` line per outer corrector that
    corrects the model, so with outer_correctors it has several a step)."""
    return round(scene.numerics.end_time / scene.numerics.delta_t)


def _cases_table(results: list[tuple[str, HardCaseOutcome, str]]) -> list[str]:
    """The markdown table of the CFD hard cases."""
    lines = [
        "| case | kind | steps | end reached | jammed | rcp-limited | rigid-limited | ν-capped "
        "| max α (bound) | min T | finite | outcome |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, outcome, note in results:
        counts = outcome.final_counts if outcome.counts else {}
        fields = outcome.fields
        finite = not any("non-finite" in problem for problem in outcome.problems)
        verdict = (
            "pass"
            if not outcome.problems
            else "FAIL: " + "; ".join(p.splitlines()[0] for p in outcome.problems)
        )
        lines.append(
            f"| `{name}` | {outcome.scene.kind} | {time_steps(outcome.scene)} | {outcome.end_time_reached} "
            f"| {counts.get('jammed')} | {counts.get('rcpLimited')} | {counts.get('rigidLimited')} "
            f"| {counts.get('nuCapped')} (max {outcome.largest('nuCapped') if outcome.counts else '–'}) "
            f"| {fields.alpha.max():.5f} (0.65) | {fields.T.min():.3g} | {finite} | {verdict}; {note} |"
        )
    return lines


def render(
    summary: matrix.MatrixSummary,
    cross: CrossResult,
    results: list[tuple[str, HardCaseOutcome, str]],
    bad: dict[str, tuple[int, int]],
) -> str:
    """The page."""
    c = summary.counts
    lines = [
        "# Hard cases: what was tried, and what came out",
        "",
        "Issue 5. Regenerate this page with `.venv/bin/python tools/hard_cases_report.py` (1.5–5 minutes",
        "here: it reruns everything below; the same checks run in `./Alltest` through",
        "tests/cross/test_stress_matrix.py, tests/openfoam/test_hard_cases.py,",
        "tests/openfoam/test_stiff_grains.py, tests/tutorials/test_tutorial_settled_bed.py and",
        "tests/openfoam/test_bad_input_suite.py).",
        "",
        "## 1. Pointwise stress matrix",
        "",
        f"Python reference: **{summary.states:,} states** of **{summary.models:,} models** —",
        f"24 effect sets × {len(matrix.CLOSURES)} closure pairs × e ∈ {matrix.RESTITUTIONS}",
        f"× μ ∈ {matrix.FRICTIONS}",
        f"× κ* ∈ 1e1 … 1e11 (11, compliant sets), on {len(matrix.PHIS)} φ (0 … 0.7, both sides of",
        "each φc(μ), of 0.49, of 0.64 − rcpGap and of 0.64)",
        f"× u' ∈ {matrix.SHEAR_RATES} × ∇·u ∈ {matrix.DIVERGENCES} (dimensionless materials,",
        "ρp = σ = 1, kn = κ*; ν capped at 1e3).",
        "",
        "| outcome | count |",
        "|---|---|",
        f"| collisional / jammed / inadmissible states | {c['collisional']:,} / {c['jammed']:,} / "
        f"{c['inadmissible']:,} |",
        f"| rcp-limited / ν-capped states | {c['rcp_limited']:,} / {c['nu_capped']:,} |",
        f"| rigid-limited states (rigid sets rerun in CFD mode) | {summary.rigid_limited:,} |",
        f"| most T-solve iterations | {c['max_iterations']} |",
        f"| NaN/Inf outside `inadmissible` | {len(summary.nonfinite)} models |",
        f"| T < 0 or p < 0 | {len(summary.negative)} models |",
        f"| p decreasing in φ (other than below) | {len(summary.decreasing)} models |",
        f"| p decreasing by round-off (≤ {matrix.ROUNDOFF:g} relative) | {summary.roundoff_drops:,} "
        f"state pairs, by at most {summary.largest_roundoff_drop:.2g} (a few ulp) |",
        f"| p decreasing at φ = 0.49 with Torquato | {summary.torquato_steps:,} state pairs, by at most "
        f"{summary.largest_torquato_step:.3g} relative |",
        "",
        "p is non-decreasing in φ at fixed u', ∇·u and material in every regime — across φc, 0.64 − rcpGap",
        "(B frozen: p constant without the contact network, rising with it), 0.64 and with ∇·u of either",
        "sign — Torquato's branch switch at φ = 0.49 included: since MODEL.md's correction the dense",
        "branch starts at the dilute branch's value g_CS(0.49) = (2 − 0.49)/(2 · 0.51³) = 5.6916269…",
        "exactly (its earlier 6-digit 5.69162 made g0 and p step down there by 1.2e-6).",
        "",
        f"C++ core = Python: every {CROSS_STRIDE}th state of the matrix, **{cross.states:,} states**,",
        "through",
        "`compliantSpheresEvaluate -input/-output` and `compliant-spheres evaluate --input/--output`:",
        f"**{cross.disagreements} disagreements** beyond {CROSS_TOLERANCE:g} relative (largest difference",
        f"{cross.largest_difference:.2g}); regimes {cross.regimes}. The CSV contract has no limiter",
        "columns: the rcp-limited and ν-capped states derived from the C++ outputs (φ > 0.64 − rcpGap with",
        "correlation on; s > ν_max ρp φ u' where u' > 0 and φ > 0) equal the Python reference's counts",
        "(tests/cross/test_stress_matrix.py); the CFD logs' counts are compared in part 2.",
        "",
        "## 2. CFD hard cases",
        "",
        f"**{len(results)} cases**, Debian's twoPhaseEulerFoam with `compliantSpheres`, each run to its",
        "end time",
        "with the default controls (Δt = 1e-4 s; the generated schemes, solvers and PIMPLE settings), scenes",
        "in tests/hard_cases/. Counts are the solver log's last `compliantSpheres:` line; α's bound is the",
        "phase's alphaMax = 0.65 (MULES keeps α in [0, alphaMax]).",
        "",
        *_cases_table(results),
        "",
        "- (1) `glass_jammed_shear`: κ* = 2.2e11, p_el = 3.6e8 Pa, pPrime = 2.7e10 Pa; ν = 9.4e3 m²/s is",
        "  capped at the default 1e3 in every cell; the check compares like with like (the capped stress).",
        "- (2) `settling_column` (the settledBed tutorial, shortened): settles from φ0 = 0.3 into a jammed",
        "  bed whose φ(y) follows the reference's static elastic bed. Needs `nu_max = 1e-2` (see below).",
        "- (3) `jammed_plug_sheared_bed`: a bed in static elastic equilibrium sheared by its top wall; the",
        "  bottom cells, where the yield stress η p_el exceeds the uniform shear stress, are an unsheared",
        "  plug at the default ν_max (their velocity < 1e-4 of the wall's), the top shears.",
        "- (3b) `glass_bed_under_sheared_liquid` (issue 14): the same at glass's E (63 GPa) under a liquid",
        "  that the wall drags, the bed's top free so that its weight confines it (section 5a).",
        "- (4) `restitution_0.99`, `restitution_0.1`, `frictionless_near_rcp` (μ = 0: φc = 0.634,",
        "  φ = 0.63995, every cell rcp-limited); (5) `rigid_above_phic`: rigid spheres at φ = 0.62 > φc,",
        "  every cell rigid-limited and reported `collisional`, equal to the reference in CFD mode.",
        "",
        "What needed more than the defaults, and why:",
        "",
        "- **The settling column, ν_max.** (Measured once while building the case — a 50 mm column of",
        "  E = 200 kPa spheres, 0.3 s — not rerun by this command.) With the default ν_max = 1e3 m²/s the",
        "  column settles without numerical trouble, but the impact over-compacts the bottom of the bed to",
        "  alphaMax = 0.65 (p_el ≈ 5000 Pa for a weight of ≈ 370 Pa) and it stays there: below the cap the",
        "  model's rate-independent yield stress acts as a viscosity ρp φ ν_max, so an out-of-balance bed",
        "  creeps back on a time ≈ ρp φ ν_max / p_el ≈ 1e2–1e4 s. That is the regularisation doing what it",
        "  says, not a numerical failure: the uncapped model itself can hold such a state (in uniaxial",
        "  compaction the deviatoric stress is 1.15 η p_el ≈ 0.45 p_el). A bed that is to reach its",
        "  hydrostatic state within the run needs a small cap: the tutorial uses `nu_max = 1e-2` (0.1 s).",
        "- **A gravity-driven periodic channel gave no plug flow.** Tried first for (3) (φ = 0.6, walls 1 cm",
        "  apart, gravity along the periodic direction; not rerun here): the particle velocities stayed",
        "  ~1e-11 m/s with every cell capped, no wall shear. Our reading: p_rgh = p − ρ_mix g·h, periodic,",
        "  makes p carry the mixture's weight, and the air percolating up through the packing carries the",
        "  particles' buoyant weight. Hence the sheared bed for (3).",
        "- No case above needed a smaller time step or another scheme. **What does not survive: a settling",
        "  column of glass (E = 70 GPa; otherwise `settling_column`).** Tried (not rerun here): at",
        "  Δt = 1e-4 s and at 1e-5 s the run fails in the step after the first cells jam — α jumps to",
        "  1.40 (0.80 at 1e-5 s) above alphaMax, the mean α is no longer conserved, and the drag's Kd",
        "  raises SIGFPE. The",
        "  implicit particle-pressure α solve then stops at its 50-iteration cap (residual 7e-5); with",
        "  PCG/DIC converged to 1e-11 it still fails (α = 10 at t = 0.044 s). Why: in the jammed regime",
        "  pPrime = (π/8) E = 2.7e10 Pa, an elastic wave speed (pPrime/ρp)^½ = 3.3 km/s that crosses a",
        "  1 mm cell in 3e-7 s, and twoPhaseEulerFoam treats the particle-pressure flux pPrime ∇α partly",
        "  explicitly (MULES). We read that as the solver's limit, not the model's (pPrime is the exact",
        "  derivative). Glass-like stiffness runs (case 1) where α is uniform; a glass bed with α gradients",
        "  needs Δt near that crossing time (not tried: 1e6 steps) or a softer E.",
        "",
        "## 3. Bad input",
        "",
        "| kind | tests run | passed |",
        "|---|---|---|",
        *[f"| {kind} | {total} | {passed} |" for kind, (total, passed) in bad.items()],
        "",
        "Each OpenFOAM case checks the FOAM FATAL IO ERROR names the keyword, its value and admissible range",
        "and that no time step was written; each Python case the ValueError's argument, value and range;",
        "each scene case that the key is named before any case folder exists; the interrupted runs that",
        "the time folders already written are untouched and `compliant-spheres run --resume` carries on",
        "from the latest complete one (a half-written one is set aside as `<time>.incomplete`), and that",
        "`run` on a case holding results stops unless given `--resume` or `--overwrite`.",
        "",
    ]
    return "\n".join(lines)


FAULTS_HEADING = "## 4. Faults and abuse"


def kept_sections(page: Path) -> str:
    """Section 4 of the existing page (its cases are asserted by tests/openfoam/test_fault_and_abuse.py and
    written by hand): kept as it is when the measured sections 1-3 are regenerated."""
    text = page.read_text() if page.is_file() else ""
    return text[text.index(FAULTS_HEADING) :] if FAULTS_HEADING in text else ""


def write_report(
    out: Path | None = None, cases_dir: Path | None = None, progress: bool = True
) -> tuple[Path, bool]:
    """Rerun everything and write the page; return it and whether everything passed."""
    out = Path(out or ROOT / "docs" / "hard-cases.md")
    cases_dir = Path(cases_dir or ROOT / "results" / "hard_cases")
    summary = matrix.run_python_matrix()
    cross = cross_check()
    results = run_cases(cases_dir, progress)
    bad = run_bad_inputs()
    out.write_text(render(summary, cross, results, bad) + "\n" + kept_sections(out))
    passed = (
        not (summary.nonfinite or summary.negative or summary.decreasing)
        and cross.disagreements == 0
        and all(not outcome.problems for _, outcome, _ in results)
        and all(total == passed for total, passed in bad.values())
    )
    return out, passed


def main(argv: list[str] | None = None) -> int:
    """Rerun the stress matrix, the CFD hard cases and the bad-input counts; write the page."""
    parser = argparse.ArgumentParser(
        prog="tools/hard_cases_report.py",
        description="Run the pointwise stress matrix (Python, and C++ = Python on a stride of it), the CFD "
        "hard cases of tests/hard_cases/, count the bad-input tests, and write docs/hard-cases.md.",
    )
    parser.add_argument("--out", type=Path, help="page to write (default: docs/hard-cases.md)")
    parser.add_argument("--cases", type=Path, help="where to run the cases (default: results/hard_cases)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars")
    args = parser.parse_args(argv)
    page, ok = write_report(args.out, args.cases, progress=not args.no_progress)
    print(f"hard cases: {'all passed' if ok else 'FAILURES'}; page {page}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
