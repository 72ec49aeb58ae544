#!/usr/bin/env bash
# The main job: builds the examples in Release and runs the paper's model.
# Installs missing Debian packages first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_BUILD_DEPS[@]}" "${PROXEMICS_PLOT_DEPS[@]}"

jobs="${PROXEMICS_JOBS:-$(nproc)}"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$jobs"
bin=build/release/examples

echo "== the paper's fuzzy social-relationship model (SPEC §3, Table 1) on a few inputs"
echo "# gender(0=M,1=Fe) distance_cm relationship -> sigma_si (fuzzy output)"
printf '0 150 0.2\n0 450 0.8\n1 150 0.5\n1 450 0.4\n0 300 0.7\n' | tee /dev/stderr | "$bin/fis_eval" examples/data/paper_social_relationship.fll
