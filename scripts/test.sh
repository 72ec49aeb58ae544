#!/usr/bin/env bash
# The test command (CI's first tier): builds and runs every test, in at most 12 minutes on 2
# cores on a clean clone. Three steps: the Release build of the programs (examples, the ROS node,
# the OMPL adapter, the Python module, compiled with warnings as errors) with their tests (CLI,
# build-system, fail, style, OMPL, ROS against a real rosmaster, Python); the AddressSanitizer +
# UBSan build of the library's unit tests (tests/<area>/, with the concurrency and
# personal-memory tests) and their run; and a 30 s libFuzzer smoke run (scripts/fuzz.sh). So each
# test runs once: the library's unit tests under the sanitizers, the programs' tests in Release.
# CI's second tier (scripts/ci_tier2.sh, run by .ci/run after this script) runs each the other
# way round (the unit tests in Release with the header-standalone check, the programs in the
# sanitizer build) and adds the benchmarks' build (not part of `all`), the ThreadSanitizer build
# (scripts/tsan.sh), the fuzzers for 4 minutes and the other compilers and standards. Each step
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

echo "== [1/3] release build and tests of the programs"
# The library's unit tests are the sanitizer step's (PROXEMICS_LIBRARY_TESTS=OFF here; CI's
# second tier switches them on in this tree and runs them in Release), and the check that every
# public header compiles on its own (98 CPU s) is the second tier's too: compiling both here as
# well took the test command over its 12 minutes (1009 s and 1053 s on clean clones).
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DPROXEMICS_LIBRARY_TESTS=OFF
cmake --build build/release -j "$jobs"
step_done "release build"
ctest --test-dir build/release -j "$jobs" --output-on-failure --timeout 600 --no-tests=error \
  -E '^build: every public header compiles on its own$'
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
  -DPROXEMICS_SANITIZE=ON -DPROXEMICS_LIBRARY_TESTS=ON -DPROXEMICS_BUILD_BENCHMARKS=OFF \
  -DPROXEMICS_BUILD_EXAMPLES=OFF -DPROXEMICS_WITH_ROS=OFF -DPROXEMICS_WITH_OMPL=OFF \
  -DPROXEMICS_WITH_PYTHON=OFF --no-warn-unused-cli
cmake --build build/asan -j "$jobs"
step_done "sanitizer build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 900 --no-tests=error
step_done "sanitizer tests"

echo "== [3/3] fuzzers (${fuzz_seconds} s in all)"
bash scripts/fuzz.sh "$fuzz_seconds"
step_done "fuzzers (build and runs)"

echo "== all tests passed in $(( $(date +%s) - start )) s"
