#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/*.cpp, clang-14, ASan + UBSan) in build/fuzz and runs
# each for its share of SECONDS (the first argument, default 30; at least 5 s each), on a corpus
# kept in build/fuzz/corpus/<name> and seeded from tests/fuzz/corpus/<name>. A crash, leak,
# timeout (10 s an input) or sanitizer report fails the run, with the log's tail.
#   scripts/fuzz.sh 30    the test command's smoke run (scripts/test.sh)
#   scripts/fuzz.sh 240   CI's second tier (scripts/ci_tier2.sh), on the corpus the smoke run grew
# Installs missing Debian packages first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_BUILD_DEPS[@]}" "${PROXEMICS_FUZZ_DEPS[@]}"

seconds="${1:-30}"
jobs="${PROXEMICS_JOBS:-$(nproc)}"
fuzz_sources=(tests/fuzz/*.cpp)
[ -e "${fuzz_sources[0]}" ] || { echo "== no fuzzers in tests/fuzz"; exit 0; }
cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPROXEMICS_BUILD_TESTS=OFF -DPROXEMICS_BUILD_EXAMPLES=OFF -DPROXEMICS_BUILD_BENCHMARKS=OFF \
  -DPROXEMICS_BUILD_FUZZERS=ON -DPROXEMICS_WITH_OMPL=OFF -DPROXEMICS_WITH_ROS=OFF \
  -DPROXEMICS_WITH_PYTHON=OFF --no-warn-unused-cli >/dev/null
cmake --build build/fuzz -j "$jobs"
per=$(( seconds / ${#fuzz_sources[@]} ))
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
