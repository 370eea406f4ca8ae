#!/bin/sh
# Build and run the C++ core throughput benchmark (plain g++, -O3, one core).
#   benchmarks/core_throughput.sh            # uses $CXX or g++
cd "$(dirname "$0")/.." || exit 1
build="${TMPDIR:-/tmp}/core_throughput.$$"
"${CXX:-g++}" -std=c++11 -O3 -Wall -Wextra -Werror -Isrc/compliantSpheres \
    benchmarks/core_throughput.C -o "$build" || exit 1
"$build"
status=$?
rm -f "$build"
exit $status
