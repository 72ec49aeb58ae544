#!/usr/bin/env bash
# The test command (CI's first tier): builds and runs every test, in at most 12 minutes on 2
# cores on a clean clone. Three steps: the Release build (tests and examples compiled with
# warnings as errors; the unit, CLI, build-system, fail, style and Python tests; the ROS node
# against a real rosmaster), the AddressSanitizer + UBSan build of the library's unit,
# concurrency and personal-memory tests, and a 30 s libFuzzer smoke run (scripts/fuzz.sh).
# CI's second tier (scripts/ci_tier2.sh, run by .ci/run after this script) adds what would not
# fit: the examples' CLI tests, the ROS node, the OMPL adapter and the Python module in the
# sanitizer build, the benchmarks' build (not part of `all`), the ThreadSanitizer build
# (scripts/tsan.sh), the fuzzers for 5 minutes and the other compilers and standards. Each step
# prints its wall time. Installs missing Debian packages first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_BUILD_DEPS[@]}" "${PROXEMICS_FUZZ_DEPS[@]}"

jobs="${PROXEMICS_JOBS:-$(nproc)}"
fuzz_seconds="${PROXEMICS_FUZZ_SECONDS:-30}"  # a smoke run; PROXEMICS_FUZZ_SECONDS=600 for a real one
start=$(date +%s)
step_start=$start
# Each step's wall time, so that a slow run shows which step grew.
step_done() {
  local now
  now=$(date +%s)
  echo "== $1 took $((now - step_start)) s (load average $(cut -d' ' -f1-3 /proc/loadavg))"
  step_start=$now
}

echo "== [1/3] release build and tests"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$jobs"
step_done "release build"
ctest --test-dir build/release -j "$jobs" --output-on-failure --timeout 600
step_done "release tests"

echo "== [2/3] AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# -Og -g1: line numbers in reports; with the sanitizers -Og compiles in half the time of -O1
# (18 s against 36 s for tests/experiment/experiment_loop.cpp), and the tests run slower but
# still in about a minute (-O0 compiles a little faster still, but its tests take 2.5 minutes).
# The sanitizer build runs the unit, concurrency and personal-memory tests of the library; the
# example programs (and their CLI tests), the ROS node, the OMPL adapter and the Python module
# run in the sanitizer build in CI's second tier (scripts/ci_tier2.sh, which reuses this
# build/asan tree): with them this script took 966-978 s.
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-Og -g1" \
  -DPROXEMICS_SANITIZE=ON -DPROXEMICS_BUILD_BENCHMARKS=OFF -DPROXEMICS_BUILD_EXAMPLES=OFF \
  -DPROXEMICS_WITH_ROS=OFF -DPROXEMICS_WITH_OMPL=OFF -DPROXEMICS_WITH_PYTHON=OFF --no-warn-unused-cli
cmake --build build/asan -j "$jobs"
step_done "sanitizer build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 900
step_done "sanitizer tests"

echo "== [3/3] fuzzers (${fuzz_seconds} s in all)"
bash scripts/fuzz.sh "$fuzz_seconds"
step_done "fuzzers (build and runs)"

echo "== all tests passed in $(( $(date +%s) - start )) s"
