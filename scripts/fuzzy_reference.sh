#!/usr/bin/env bash
# Regenerates the fuzzylite reference data of the fuzzy tests, which do not need fuzzylite:
#   - tests/data/fuzzy/*.ref: outputs of the `fuzzylite` 6 binary on the FLL engines
#     (tests/fuzzy/fuzzylite_reference.cpp, static_engine.cpp and tests/cli/fis_eval.cmake);
#   - tests/fuzzy/fl_*.inc: rows printed by the programs scripts/fuzzy_reference/*.cpp, compiled
#     here against fuzzylite 6 (libfuzzylite-dev) (fl_defuzzifier_rows.inc: the integral
#     defuzzifiers on a Mamdani aggregate, tests/fuzzy/defuzzifiers.cpp). The library never
#     links fuzzylite: only these generators do.
#
# When: after changing an engine (tests/data/fuzzy/*.fll, examples/data/paper_social_relationship.fll),
# its input rows (tests/data/fuzzy/*.rows) or a generator. Commit the files it writes.
# How:  scripts/fuzzy_reference.sh           writes the files
#       scripts/fuzzy_reference.sh --check   writes nothing; fails unless every committed file is
#                                            byte-identical to what fuzzylite gives (CI's tier 2)
# Needs Debian's fuzzylite 6 (the `fuzzylite` binary and libfuzzylite-dev) and g++: installs them
# when missing. Last run: `scripts/fuzzy_reference.sh --check` on Debian bookworm with fuzzylite
# 6.0+dfsg-6 and g++ 12: every .ref and .inc file byte-identical to the committed one.
#
# For each NAME.rows (one value per ENABLED input variable, as fis_eval reads them) the engine is
# tests/data/fuzzy/NAME.fll, or examples/data/NAME.fll when that exists. The rows become an FLD
# file with a value for every input variable (NaN for disabled ones, as fis_eval passes them), and
# fuzzylite evaluates it: `fuzzylite -i NAME.fll -of fld -d NAME.fld -decimals 17 -dheader false
# -dinputs false`. NAME.ref holds a "# tolerance" line (1e-9 x each output's range) and then one
# line of output values per row.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source scripts/deps.sh
proxemics_install_deps "${PROXEMICS_REFERENCE_DEPS[@]}"
check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: scripts/fuzzy_reference.sh [--check]" >&2; exit 2 ;;
esac
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
differ=0
# publish GENERATED COMMITTED: writes COMMITTED, or with --check compares it byte for byte.
publish() {
  if [ "$check" = 1 ]; then
    if cmp -s "$1" "$2"; then echo "$2: identical"; else echo "$2: DIFFERS from fuzzylite's" >&2; differ=1; fi
  else
    mv "$1" "$2"
    echo "$2: written"
  fi
}

for rows in tests/data/fuzzy/*.rows; do
  name="$(basename "$rows" .rows)"
  fll="tests/data/fuzzy/$name.fll"
  [ -f "examples/data/$name.fll" ] && fll="examples/data/$name.fll"
  if [ ! -f "$fll" ]; then echo "warning: no engine for $rows, skipped" >&2; continue; fi
  # Input variables in file order, with their enabled flag; output ranges for the tolerances.
  awk '
    function flush() { if (kind == "in") print "in", name, enabled; if (kind == "out") print "out", name, lo, hi }
    { sub(/#.*/, "") }
    /^[ \t]*(InputVariable|OutputVariable|RuleBlock|Engine):/ {
      flush(); kind = ""; enabled = "true"
      if ($1 == "InputVariable:") { kind = "in"; name = $2 }
      if ($1 == "OutputVariable:") { kind = "out"; name = $2 }
      next
    }
    $1 == "enabled:" { enabled = $2 }
    $1 == "range:" { lo = $2; hi = $3 }
    END { flush() }' "$fll" > "$tmp/vars"
  # FLD: a header of every input name, then the rows with "nan" inserted for disabled inputs.
  awk -v vars="$tmp/vars" '
    BEGIN { n = 0; while ((getline l < vars) > 0) { split(l, f, " "); if (f[1] == "in") { n++; nm[n] = f[2]; en[n] = f[3] } }
            h = ""; for (i = 1; i <= n; i++) h = h (i > 1 ? " " : "") nm[i]; print h }
    /^[ \t]*#/ || NF == 0 { next }
    !seen++ && $1 !~ /^[-+.0-9]/ && tolower($1) !~ /^[-+]?(nan|inf)/ { next }  # the header of names
    { k = 1; s = ""; for (i = 1; i <= n; i++) { v = (en[i] == "true") ? $(k++) : "nan"; s = s (i > 1 ? " " : "") v } print s }' \
    "$rows" > "$tmp/$name.fld"
  {
    printf '# tolerance'
    awk '$1 == "out" { printf " %.17g", 1e-9 * ($4 - $3) }' "$tmp/vars"
    printf '\n'
    fuzzylite -i "$fll" -of fld -d "$tmp/$name.fld" -decimals 17 -dheader false -dinputs false
  } > "$tmp/$name.ref"
  # fuzzylite reports errors on stdout with status 0: check that every line holds numbers only.
  expected=$(($(wc -l < "$tmp/$name.fld") - 1))
  got=$(($(wc -l < "$tmp/$name.ref") - 1))
  if [ "$got" != "$expected" ] || tail -n +2 "$tmp/$name.ref" | grep -qvE '^([-+]?([0-9.]+(e[-+]?[0-9]+)?|nan|inf)( |$))+$'; then
    echo "fuzzylite failed on $fll:" >&2
    head -n 5 "$tmp/$name.ref" >&2
    exit 1
  fi
  echo "$name.ref: $got rows from $fll"
  publish "$tmp/$name.ref" "tests/data/fuzzy/$name.ref"
done

# The rows of tests/fuzzy/fl_NAME.inc from scripts/fuzzy_reference/NAME.cpp.
for src in scripts/fuzzy_reference/*.cpp; do
  name="$(basename "$src" .cpp)"
  g++ -std=c++17 -O1 -o "$tmp/$name" "$src" -lfuzzylite
  "$tmp/$name" > "$tmp/fl_$name.inc"
  publish "$tmp/fl_$name.inc" "tests/fuzzy/fl_$name.inc"
done
[ "$differ" = 0 ] || { echo "fuzzy_reference.sh: the committed reference data differs from fuzzylite's" >&2; exit 1; }
