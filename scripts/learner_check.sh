#!/usr/bin/env bash
# Checks the default learner and band reading of the reproduction beyond the paper's ground truth:
# it writes copies of the 3-, 4- and 5-person scenarios with other ground-truth means, with the
# learner as first tried (docs/reproduction.md: beta 0.01, non-strict order, random ties) for comparison, and with
# the resampled band reading (band_quadrature "points") on the paper's ground truth, and runs
# `table2` on them. The learner never sees the ground truth; settings that only worked for
# (0.2, 0.5, 0.8) would show here as a drop in the converged fraction.
#
# Usage: scripts/learner_check.sh [SEEDS]   (default 100; needs build/release/examples/table2)
# Prints one line per (learner, scenario, ground truth): the converged fraction.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seeds="${1:-100}"
bin=build/release/examples/table2
[[ -x "$bin" ]] || { echo "build table2 first: cmake --build build/release --target table2" >&2; exit 1; }
out=build/learner_check
mkdir -p "$out"

/usr/bin/python3 - "$out" <<'EOF'
import json, sys
out = sys.argv[1]
truths = {"paper": [0.2, 0.5, 0.8], "a": [0.1, 0.4, 0.7], "b": [0.3, 0.6, 0.9],
          "c": [0.2, 0.4, 0.7], "d": [0.1, 0.5, 0.9]}
spec8 = {"beta": 0.01, "strict_order": False, "ties": "random"}
points = {"band_quadrature": "points"}
# name: (learning overrides, feedback overrides, ground truths)
configs = {"default": ({}, {}, truths), "spec8": (spec8, {}, truths),
           "points": ({}, points, {"paper": truths["paper"]}),
           "spec8-points": (spec8, points, {"paper": truths["paper"]})}
for n in (3, 4, 5):
    base = json.load(open(f"examples/scenarios/people{n}.json"))
    for lname, (learning, feedback, gts) in configs.items():
        for tname, gt in gts.items():
            d = json.loads(json.dumps(base))
            d["experiment"]["means"]["ground_truth"] = gt
            d["experiment"]["learning"].update(learning)
            d["experiment"]["feedback"].update(feedback)
            d["experiment"]["name"] = f"{lname} {n} people, ground truth {gt}"
            json.dump(d, open(f"{out}/{lname}_{n}_{tname}.json", "w"), indent=1)
EOF

for f in "$out"/*.json; do
  "$bin" --seeds "$seeds" --scenario "$f" | awk -v name="$(basename "$f" .json)" \
    '/converged \(final greedy/ { sub(/,$/, "", $9); print name ": converged", $9 }'
done
