#!/usr/bin/env python3
"""Print the Python reference's throughput (states/second) for 1e6 states, median of repeats.

Usage: .venv/bin/python benchmarks/python_throughput.py [--states N] [--repeats R] [--csv FILE]
"""

from __future__ import annotations

import argparse
import csv
import statistics
import time

import numpy as np

from compliant_spheres.model import dimensionless_model


def measure(states: int, repeats: int, div_u: bool) -> float:
    """Median states/second of the full model over random dense states."""
    rng = np.random.default_rng(1)
    phi = rng.uniform(0.0, 0.7, states)
    shear = 10 ** rng.uniform(-2, 2, states)
    div = rng.uniform(-10, 10, states) if div_u else np.zeros(states)
    model = dimensionless_model(1e5, 0.7, 0.5)
    timings = []
    for _ in range(repeats):
        start = time.perf_counter()
        model.evaluate(phi, shear, div)
        timings.append(time.perf_counter() - start)
    return states / statistics.median(timings)


def main() -> None:
    """Parse arguments, measure both paths, print and optionally write CSV."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=1_000_000, help="states per evaluation (default 1e6)")
    parser.add_argument("--repeats", type=int, default=5, help="repeats; the median is reported")
    parser.add_argument("--csv", help="also write the figures to this CSV file")
    args = parser.parse_args()
    rows = []
    for label, div_u in (("simple shear (closed form)", False), ("div_u != 0 (quadratic/cubic)", True)):
        rate = measure(args.states, args.repeats, div_u)
        rows.append({"path": label, "states": args.states, "states_per_second": f"{rate:.4g}"})
        print(f"python reference, {label:30s}: {rate:.3e} states/s")
    if args.csv:
        with open(args.csv, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)


if __name__ == "__main__":
    main()
