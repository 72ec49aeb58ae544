#!/usr/bin/env bash
# ThreadSanitizer build of the concurrent paths: table2 running two seeds at once (--threads 2,
# the scenario's shared outcome store) and one social field shared by two planners in two
# threads (tests/concurrency/shared_field.cpp). A data race fails the run. Called by
# scripts/test.sh; runs alone too. Installs missing Debian packages first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_BUILD_DEPS[@]}"

jobs="${PROXEMICS_JOBS:-$(nproc)}"
start=$(date +%s)
# -O1 -g1: TSan's reports need line numbers; -O1 keeps the runs short.
cmake -S . -B build/tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DPROXEMICS_BUILD_BENCHMARKS=OFF -DPROXEMICS_WITH_OMPL=OFF >/dev/null
cmake --build build/tsan -j "$jobs" --target table2 test_concurrency
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
build/tsan/tests/test_concurrency
build/tsan/examples/table2 --seeds 2 --iterations 200 --threads 2 \
  --scenario examples/scenarios/people3.json >/dev/null
echo "== ThreadSanitizer: no data race in $(( $(date +%s) - start )) s"
