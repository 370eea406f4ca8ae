#!/bin/sh
# Build and run the effects-cost benchmark of the C++ core (plain g++, -O3, one core):
# states/s of each effects set side by side in one run (benchmarks/effects_cost.C).
#   benchmarks/effects_cost.sh            # uses $CXX or g++
cd "$(dirname "$0")/.." || exit 1
build="${TMPDIR:-/tmp}/effects_cost.$$"
"${CXX:-g++}" -std=c++11 -O3 -Wall -Wextra -Werror -Isrc/compliantSpheres \
    benchmarks/effects_cost.C -o "$build" || exit 1
"$build"
status=$?
rm -f "$build"
exit $status
