#!/usr/bin/env python3
"""Pointwise throughput side by side: C++ core and Python reference, states/s for 1e6 states, and ratio.

Runs the two existing benchmarks alternately (core_throughput.sh, then python_throughput.measure,
`--rounds` times) and reports the median of the rounds for each path and their ratio, next to
the targets of issue 6 (C++ >= 2e7 states/s on one core, Python >= 2e6 states/s).

Both draw 1e6 random states spanning the collisional and jammed regimes, once in simple shear
(closed-form T) and once with div(u) != 0 (quadratic / bracketed-Newton cubic T solve). The
state samples are each benchmark's own (the C++ one dimensional with kn = 1e4 N/m, the Python one
dimensionless at kappa* = 1e5), so the ratio compares the same model on like, not identical, states.

Usage: .venv/bin/python benchmarks/pointwise_throughput.py [--rounds 3] [--csv FILE]
"""

from __future__ import annotations

import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from python_throughput import measure  # noqa: E402  (the Python reference's own benchmark)

TARGETS = {"cpp": 2e7, "python": 2e6}
PATHS = ("simple shear", "div(u) != 0")
CORE_LINE = re.compile(r"^(simple shear|div\(u\) != 0)\b.*:\s+([0-9.eE+-]+) states/s")


def core_rates() -> dict[str, float]:
    """One run of benchmarks/core_throughput.sh (pinned to one CPU if taskset exists): states/s by path."""
    command = [str(HERE / "core_throughput.sh")]
    if subprocess.run(["sh", "-c", "command -v taskset"], capture_output=True).returncode == 0:
        command = ["taskset", "-c", "0", *command]
    output = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    rates = {
        match.group(1): float(match.group(2)) for match in map(CORE_LINE.match, output.splitlines()) if match
    }
    if set(rates) != set(PATHS):
        raise RuntimeError(f"core_throughput.sh printed no rates for {set(PATHS) - set(rates)}:\n{output}")
    return rates


def python_rates(states: int, repeats: int) -> dict[str, float]:
    """One round of python_throughput.measure for both paths: states/s by path."""
    return {path: measure(states, repeats, div_u) for path, div_u in zip(PATHS, (False, True), strict=True)}


def main() -> None:
    """Alternate the two benchmarks, print medians and ratios, optionally write CSV."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3, help="alternating rounds (C++, Python); median")
    parser.add_argument("--states", type=int, default=1_000_000, help="Python states per evaluation")
    parser.add_argument("--repeats", type=int, default=3, help="Python repeats within a round (median)")
    parser.add_argument("--csv", help="write the figures to this CSV file")
    args = parser.parse_args()
    samples: dict[tuple[str, str], list[float]] = {}
    load_before = os.getloadavg()[0]
    for _ in range(args.rounds):
        for code, rates in (("cpp", core_rates()), ("python", python_rates(args.states, args.repeats))):
            for path, rate in rates.items():
                samples.setdefault((code, path), []).append(rate)
    load = f"{load_before:.2f}..{os.getloadavg()[0]:.2f}"
    rows = []
    print(
        f"1-minute load average before..after: {load} on {os.cpu_count()} CPUs (other work slows both paths)"
    )
    print(
        f"{'path':14s} {'C++ core':>12s} {'Python ref':>12s} {'C++/Python':>11s}   (median of {args.rounds})"
    )
    for path in PATHS:
        cpp = statistics.median(samples[("cpp", path)])
        python = statistics.median(samples[("python", path)])
        ratio = cpp / python
        print(f"{path:14s} {cpp:12.3e} {python:12.3e} {ratio:11.1f}")
        rows.append(
            {
                "path": path,
                "cpp_states_per_second": f"{cpp:.4g}",
                "python_states_per_second": f"{python:.4g}",
                "ratio": f"{ratio:.3g}",
                "cpp_target_met": cpp >= TARGETS["cpp"],
                "python_target_met": python >= TARGETS["python"],
                "rounds": args.rounds,
                "load_average": load,
            }
        )
    print(f"targets: C++ >= {TARGETS['cpp']:.0e} states/s, Python >= {TARGETS['python']:.0e} states/s")
    for row in rows:
        print(f"  {row['path']:14s} C++ met: {row['cpp_target_met']}, Python met: {row['python_target_met']}")
    if args.csv:
        with open(args.csv, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)


if __name__ == "__main__":
    main()
