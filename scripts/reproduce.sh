#!/usr/bin/env bash
# The main job: builds the examples in Release, then reproduces the paper's experiments:
# Table 2 (3, 4, 5 people), Table 3 (4 people facing in / out), the robot study in simulation,
# and Figs. 5-10 and 13-17 (docs/figures/*.png). Installs missing Debian packages first.
# 100 learning seeds per scenario (PROXEMICS_SEEDS=N to change; the programs default to 20): the
# converged fraction over 20 seeds has a standard error of 0.05-0.07, too coarse for its 0.9 target.
# Data files go to build/reproduction/ (tables as JSON, curves as CSV, maps as JSON).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_BUILD_DEPS[@]}" "${PROXEMICS_PLOT_DEPS[@]}"

jobs="${PROXEMICS_JOBS:-$(nproc)}"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$jobs" --target fis_eval table2 table3 robot_study personal_casts
bin=build/release/examples
data=build/reproduction
mkdir -p "$data" docs/figures

seconds() { date +%s.%N; }
t0=$(seconds)
echo "== the paper's fuzzy social-relationship model (docs/model.md, Fuzzy social-relationship model; Eq. 5–8, Table 1) on a few inputs"
echo "# gender(0=M,1=Fe) distance_cm relationship -> sigma_si (fuzzy output)"
printf '0 150 0.2\n1 450 0.4\n0 300 0.7\n' | tee /dev/stderr | "$bin/fis_eval" examples/data/paper_social_relationship.fll
t1=$(seconds)
"$bin/table2" --seeds "${PROXEMICS_SEEDS:-100}" --json "$data/table2.json" --data "$data"
t2=$(seconds)
"$bin/table3" --seeds "${PROXEMICS_SEEDS:-100}" --json "$data/table3.json" --data "$data"
t3=$(seconds)
"$bin/robot_study" --data "$data/robot_study.csv"
# Learning curves on random casts 1-20 (docs/reproduction.md, "Learning a person in a handful of
# meetings"): the memory and the random baseline, 20 seeds, 50 meetings.
for answer in reaction yes-no flipped reward; do
  args=(--answer "$answer")
  [ "$answer" = flipped ] && args=(--answer yes-no --flip 0.1)
  for learner in memory random; do
    extra=()
    [ "$learner" = random ] && extra=(--baseline random)
    "$bin/personal_casts" --seeds 20 --tours 50 --curve "${args[@]}" "${extra[@]}" > "$data/curve_${answer}_${learner}.txt"
  done
done
t4=$(seconds)
/usr/bin/python3 scripts/plot_figures.py "$data" docs/figures
t5=$(seconds)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" -v e="$t4" -v f="$t5" 'BEGIN {
  printf "\n== time (wall): fis_eval %.1f s, table2 %.1f s, table3 %.1f s, robot_study and curves %.1f s, figures %.1f s, total %.1f s\n",
         b - a, c - b, d - c, e - d, f - e, f - a }'
