#!/usr/bin/env bash
# Regenerates the fuzzylite reference outputs tests/data/fuzzy/*.ref used by the fuzzy tests
# (tests/fuzzy/fuzzylite_reference.cpp and tests/cli/fis_eval.cmake), which do not need fuzzylite.
#
# When: after changing an engine (tests/data/fuzzy/*.fll, examples/data/paper_social_relationship.fll)
# or its input rows (tests/data/fuzzy/*.rows). Commit the .ref files it writes.
# How:  scripts/fuzzy_reference.sh   (needs Debian's `fuzzylite` 6 binary: apt-get install -y fuzzylite)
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
command -v fuzzylite >/dev/null || { echo "fuzzy_reference.sh: needs the fuzzylite binary (apt-get install -y fuzzylite)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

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
  mv "$tmp/$name.ref" "tests/data/fuzzy/$name.ref"
  echo "tests/data/fuzzy/$name.ref: $(($(wc -l < "tests/data/fuzzy/$name.ref") - 1)) rows from $fll"
done
