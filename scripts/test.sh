#!/usr/bin/env bash
# Builds and runs every test: the normal build (tests, examples, benchmarks compiled with
# warnings as errors; build-system and fail tests; the ROS node against a real rosmaster), the
# AddressSanitizer + UBSan build and a bounded libFuzzer run, in under 15 minutes on 2 cores
# (978 s with the ThreadSanitizer step, the examples, the ROS node and the OMPL adapter in the
# sanitizer build: those now run elsewhere, see below). Installs missing Debian packages first.
# The ThreadSanitizer build of the concurrent paths is scripts/tsan.sh (52–53 s on a clean clone), run by CI
# after this script (.ci/run).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_BUILD_DEPS[@]}" "${PROXEMICS_FUZZ_DEPS[@]}"

jobs="${PROXEMICS_JOBS:-$(nproc)}"
fuzz_seconds="${PROXEMICS_FUZZ_SECONDS:-30}"  # a smoke run; PROXEMICS_FUZZ_SECONDS=600 for a real one
start=$(date +%s)

echo "== [1/3] release build and tests"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$jobs"
ctest --test-dir build/release -j "$jobs" --output-on-failure --timeout 600

echo "== [2/3] AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# -Og -g1: line numbers in reports; with the sanitizers -Og compiles in half the time of -O1
# (18 s against 36 s for tests/experiment/experiment_loop.cpp), and the tests run slower but
# still in about a minute (-O0 compiles a little faster still, but its tests take 2.5 minutes).
# The sanitizer build runs the unit, concurrency and personal-memory tests of the library; the
# example programs (and their CLI tests), the ROS node and the OMPL adapter are tested in the
# Release build only: with them this script took 966-978 s, over its 15-minute budget.
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-Og -g1" \
  -DPROXEMICS_SANITIZE=ON -DPROXEMICS_BUILD_BENCHMARKS=OFF -DPROXEMICS_BUILD_EXAMPLES=OFF \
  -DPROXEMICS_WITH_ROS=OFF -DPROXEMICS_WITH_OMPL=OFF
cmake --build build/asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 900

echo "== [3/3] fuzzers (${fuzz_seconds} s in all)"
fuzz_sources=(tests/fuzz/*.cpp)
if [ -e "${fuzz_sources[0]}" ]; then
  cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPROXEMICS_BUILD_TESTS=OFF -DPROXEMICS_BUILD_EXAMPLES=OFF -DPROXEMICS_BUILD_BENCHMARKS=OFF \
    -DPROXEMICS_BUILD_FUZZERS=ON -DPROXEMICS_WITH_OMPL=OFF -DPROXEMICS_WITH_PYTHON=OFF
  cmake --build build/fuzz -j "$jobs"
  per=$(( fuzz_seconds / ${#fuzz_sources[@]} ))
  [ "$per" -lt 5 ] && per=5
  for src in "${fuzz_sources[@]}"; do
    name="$(basename "$src" .cpp)"
    corpus="build/fuzz/corpus/$name"
    mkdir -p "$corpus"
    seeds=()
    [ -d "tests/fuzz/corpus/$name" ] && seeds=("tests/fuzz/corpus/$name")
    echo "-- fuzz_$name for ${per} s"
    log="build/fuzz/$name.log"
    if ! ASAN_OPTIONS=detect_leaks=1 "build/fuzz/tests/fuzz/fuzz_$name" -max_total_time="$per" \
        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$corpus" "${seeds[@]}" >"$log" 2>&1; then
      tail -n 60 "$log"
      echo "fuzz_$name found a failure (log: $log)" >&2
      exit 1
    fi
    tail -n 8 "$log"
  done
fi

echo "== all tests passed in $(( $(date +%s) - start )) s"
