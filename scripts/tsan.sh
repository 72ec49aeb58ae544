#!/usr/bin/env bash
# ThreadSanitizer build of the concurrent paths; a data race fails the run. CI's second tier
# (scripts/ci_tier2.sh) calls it; it runs alone too. It runs:
#   - tests/concurrency (test_concurrency, whole): one social field shared by planners in threads;
#   - the engines' thread-safety tests: every test case with "thread" in its name in the areas
#     whose tests start threads (THREAD_AREAS below: the fuzzy engines evaluated from several
#     threads) and the threaded rasterizer's tests ([grid] of test_social, 1 and 3 threads);
#   - table2 running two seeds at once (--threads 2, the scenario's shared outcome store).
# A filter that matches no test case fails (Catch2's -w NoTests): a renamed test is not skipped
# silently. Installs missing Debian packages first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_BUILD_DEPS[@]}"

jobs="${PROXEMICS_JOBS:-$(nproc)}"
start=$(date +%s)
thread_areas=(fuzzy)
# -O1 -g1: TSan's reports need line numbers; -O1 keeps the runs short.
cmake -S . -B build/tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DPROXEMICS_BUILD_BENCHMARKS=OFF -DPROXEMICS_WITH_OMPL=OFF -DPROXEMICS_WITH_ROS=OFF \
  -DPROXEMICS_WITH_PYTHON=OFF --no-warn-unused-cli >/dev/null
targets=(table2 test_concurrency test_social)
for a in "${thread_areas[@]}"; do targets+=("test_$a"); done
cmake --build build/tsan -j "$jobs" --target "${targets[@]}"
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
echo "-- test_concurrency"
build/tsan/tests/test_concurrency -w NoTests
for a in "${thread_areas[@]}"; do
  echo "-- test_$a: the test cases about threads"
  "build/tsan/tests/test_$a" -w NoTests "*thread*"
done
echo "-- test_social [grid]: the threaded rasterizer"
build/tsan/tests/test_social -w NoTests "[grid]"
echo "-- table2 --threads 2"
build/tsan/examples/table2 --seeds 2 --iterations 200 --threads 2 \
  --scenario examples/scenarios/people3.json >/dev/null
echo "== ThreadSanitizer: no data race in $(( $(date +%s) - start )) s"
