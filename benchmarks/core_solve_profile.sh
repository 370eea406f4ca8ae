#!/bin/sh
# Build and run the C++ core T-solve profile (branches, Newton iterations) (plain g++, -O3, one core).
#   benchmarks/core_solve_profile.sh [states]   # uses $CXX or g++; $CXXFLAGS adds flags (e.g. -g)
#   PROFILE="valgrind --tool=callgrind" benchmarks/core_solve_profile.sh 20000
case "${1:-}" in
    -h|--help) sed -n '2,4s/^# \{0,1\}//p' "$0"; exit 0 ;;
esac
cd "$(dirname "$0")/.." || exit 1
build="${TMPDIR:-/tmp}/core_solve_profile.$$"
"${CXX:-g++}" -std=c++11 -O3 ${CXXFLAGS:-} -Wall -Wextra -Werror -Isrc/compliantSpheres \
    benchmarks/core_solve_profile.C -o "$build" || exit 1
${PROFILE:-} "$build" "$@"
status=$?
rm -f "$build"
exit $status
