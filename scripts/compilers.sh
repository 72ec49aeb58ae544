#!/usr/bin/env bash
# The library under other standards and compilers: for each compiler:standard pair of
# PROXEMICS_COMPILERS (default: GCC and clang-14, each in C++17 and C++20) a small build of only
# the compile checks (tests/CMakeLists.txt): every public header on its own, the C++20 concept
# tests (tests/concepts/, C++20 only), the fail tests (tests/fail/) and the consumer tests
# (tests/consumer/: find_package and add_subdirectory projects, the README's programs). No unit
# test, example or benchmark is built, and nothing is optimized: these builds prove that the code
# compiles (warnings as errors) and is rejected where it must be. CI's second tier runs this
# (scripts/ci_tier2.sh); the README's test command covers GCC in C++17 with everything else.
# CMAKE_CXX_COMPILER_LAUNCHER=ccache in the environment makes CMake use ccache.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${PROXEMICS_JOBS:-$(nproc)}"
matrix="${PROXEMICS_COMPILERS:-g++:17 g++:20 clang++-14:17 clang++-14:20}"
start=$(date +%s)
for entry in $matrix; do
  cxx="${entry%%:*}"
  standard="${entry##*:}"
  if ! command -v "$cxx" >/dev/null; then
    echo "scripts/compilers.sh: compiler '$cxx' (from PROXEMICS_COMPILERS entry '$entry') not found" >&2
    exit 1
  fi
  dir="build/std-${cxx}-c++${standard}"
  echo "== $cxx -std=c++$standard: headers, concepts, fail and consumer tests ($dir)"
  t0=$(date +%s)
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_CXX_STANDARD="$standard" -DCMAKE_CXX_STANDARD_REQUIRED=ON \
    -DPROXEMICS_BUILD_EXAMPLES=OFF -DPROXEMICS_BUILD_BENCHMARKS=OFF -DPROXEMICS_WITH_ROS=OFF \
    -DPROXEMICS_WITH_PYTHON=OFF >/dev/null
  cmake --build "$dir" -j "$jobs" --target proxemics_compile_checks
  ctest --test-dir "$dir" -j "$jobs" --output-on-failure -R '^(build|fail): '
  echo "-- $cxx -std=c++$standard passed in $(( $(date +%s) - t0 )) s"
done
echo "== scripts/compilers.sh: $matrix passed in $(( $(date +%s) - start )) s"
