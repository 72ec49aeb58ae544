#!/usr/bin/env bash
# CI's second tier (.ci/run runs it after scripts/test.sh): what the test command leaves out to
# stay within its 12 minutes on 2 cores, each step timed.
#   0. Release: the library's unit tests (PROXEMICS_LIBRARY_TESTS, which the test command leaves
#      out of its Release build and runs in its sanitizer build) and the check that every public
#      header compiles on its own, on the test command's build/release tree.
#   1. AddressSanitizer + UBSan: the example programs with their CLI tests (tests/cli), the ROS
#      node with its integration test and unit tests (ros/), the OMPL adapter's tests
#      (tests/ompl) and the Python module's tests (python/, when the tree has the
#      PROXEMICS_WITH_PYTHON option: run with libasan preloaded into the interpreter and leak
#      checks off for it). The same build/asan tree as the test command's sanitizer step, with
#      those components switched on: the unit tests it built are not compiled again, and the
#      tests it already ran are not run again.
#   1b. The memory file's long fault tests (PROXEMICS_LONG_TESTS=1), on the Release build.
#   1c. The benchmarks (benchmarks/, ros/bench/), compiled on the Release build.
#   2. ThreadSanitizer (scripts/tsan.sh): the concurrency tests and the engines' thread-safety
#      tests, table2 --threads 2.
#   3. The fuzzers for PROXEMICS_FUZZ_LONG_SECONDS (default 240 s in all; the test command's
#      smoke run is 30 s), on the corpus the smoke run grew (scripts/fuzz.sh).
#   4. The fuzzylite reference data regenerates byte-identically (scripts/fuzzy_reference.sh
#      --check, with Debian's fuzzylite 6).
#   5. Other standards and compilers: scripts/compilers.sh when the tree has it (C++20, clang-14).
# Exits non-zero at the first failure. Installs missing Debian packages first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
deps=("${PROXEMICS_BUILD_DEPS[@]}" "${PROXEMICS_FUZZ_DEPS[@]}")
deps+=("${PROXEMICS_REFERENCE_DEPS[@]}")
if declare -p PROXEMICS_PYTHON_DEPS >/dev/null 2>&1; then deps+=("${PROXEMICS_PYTHON_DEPS[@]}"); fi
proxemics_install_deps "${deps[@]}"

jobs="${PROXEMICS_JOBS:-$(nproc)}"
start=$(date +%s)
timings=()
step_start=0
begin() { echo "== [tier 2] $1"; step_start=$(date +%s); }
end() { timings+=("$1: $(( $(date +%s) - step_start )) s"); }

release_unit_tests() {
  begin "Release: the library's unit tests, every header on its own"
  cmake -S . -B build/release -DPROXEMICS_LIBRARY_TESTS=ON >/dev/null
  cmake --build build/release -j "$jobs"
  # The tests the test command ran in this tree (the programs') are not run again.
  ctest --test-dir build/release -j "$jobs" --output-on-failure --timeout 600 --no-tests=error \
    -R "$(library_areas)|^build: every public header compiles on its own\$"
  end "Release unit tests"
}

# The library's unit-test areas as a CTest regex (catch_discover_tests names them "<area>:<test
# case>": CMake drops TEST_PREFIX's space): every tests/<area>/ but the components' and the
# build checks'.
library_areas() {
  local areas=() d
  for d in tests/*/; do
    d="$(basename "$d")"
    case "$d" in cli|ompl|fail|consumer|fuzz|data|style|concepts) continue ;; esac
    areas+=("$d")
  done
  echo "^($(IFS='|'; echo "${areas[*]}")):"
}

sanitizer_components() {
  begin "AddressSanitizer + UBSan: examples and CLI tests, ROS node, OMPL adapter, Python module"
  local python=()
  grep -q 'PROXEMICS_WITH_PYTHON' CMakeLists.txt && python=(-DPROXEMICS_WITH_PYTHON=ON)
  # The test command's sanitizer configuration (scripts/test.sh) with the components on.
  cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-Og -g1" \
    -DPROXEMICS_SANITIZE=ON -DPROXEMICS_BUILD_BENCHMARKS=OFF -DPROXEMICS_BUILD_EXAMPLES=ON \
    -DPROXEMICS_WITH_ROS=ON -DPROXEMICS_WITH_OMPL=ON "${python[@]}" >/dev/null
  cmake --build build/asan -j "$jobs"
  # The unit tests of the library's areas ran in the test command; everything else runs here:
  # "cli: ", "ompl:", "ros:", "python: " and whatever a new component adds.
  local tier1
  tier1="$(library_areas)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 900 --no-tests=error -E "$tier1|^python:"
  if ctest --test-dir build/asan -N -R '^python:' | grep -q 'Total Tests: [1-9]'; then
    # The interpreter is not instrumented: libasan must be loaded first, and CPython's own
    # allocations at exit are not leaks of the module. libstdc++ is preloaded too: ASan's
    # __cxa_throw interceptor binds the real one when it starts, before Python loads libstdc++
    # (without it the first C++ exception the module throws aborts the interpreter).
    local libasan libstdcxx
    libasan="$(g++ -print-file-name=libasan.so)"
    libstdcxx="$(g++ -print-file-name=libstdc++.so)"
    LD_PRELOAD="$libasan:$libstdcxx" ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 900 -R '^python:'
  elif compgen -G 'python/tests/test_*.py' >/dev/null; then
    echo "error: python/tests has tests but the sanitizer build has no 'python:' test" \
         "(is python/ left out of the PROXEMICS_SANITIZE build?)" >&2
    return 1
  else
    echo "-- no Python module in this tree: no Python tests"
  fi
  end "ASan + UBSan components"
}

# The memory file's long fault tests (PROXEMICS_LONG_TESTS=1: 1,000 kills at random points of a
# save, two processes saving one file 500 times each; tier 1 runs 200 kills and 150 saves each),
# on the test command's Release build.
long_fault_tests() {
  begin "memory file: long fault tests"
  PROXEMICS_LONG_TESTS=1 build/release/tests/test_personal \
    "memory file: a save killed*,memory file: two processes saving*"
  end "memory file: long fault tests"
}

# The benchmarks (benchmarks/, ros/bench/), compiled with warnings as errors on the test
# command's Release build: not part of its `all` (docs/benchmarks.md, "Build").
benchmarks_build() {
  begin "benchmarks build"
  cmake --build build/release -j "$jobs" --target proxemics_benchmarks
  end "benchmarks build"
}

thread_sanitizer() {
  begin "ThreadSanitizer"
  bash scripts/tsan.sh
  end "ThreadSanitizer"
}

long_fuzz() {
  local seconds="${PROXEMICS_FUZZ_LONG_SECONDS:-240}"
  begin "fuzzers, ${seconds} s in all"
  bash scripts/fuzz.sh "$seconds"
  end "fuzzers"
}

fuzzy_reference() {
  begin "fuzzylite reference data"
  bash scripts/fuzzy_reference.sh --check
  end "fuzzylite reference data"
}

# The buildtime work's slot: the library's header-standalone, concept, fail and consumer tests
# with GCC and clang-14 in C++17 and C++20. scripts/compilers.sh fills it; until then a notice.
compilers() {
  begin "other standards and compilers"
  if [ -f scripts/compilers.sh ]; then
    # GCC in C++17 is the test command's own build (tier 1): not built again here.
    PROXEMICS_COMPILERS="${PROXEMICS_COMPILERS:-g++:20 clang++-14:17 clang++-14:20}" bash scripts/compilers.sh
  else
    echo "-- scripts/compilers.sh is not in this tree: no C++20 / clang builds"
  fi
  end "standards and compilers"
}

release_unit_tests
sanitizer_components
long_fault_tests
benchmarks_build
thread_sanitizer
long_fuzz
fuzzy_reference
compilers

echo "== [tier 2] passed in $(( $(date +%s) - start )) s:"
printf '   %s\n' "${timings[@]}"
