#!/usr/bin/env bash
# What compiling the library costs a user, as ratios to a file that includes only <Eigen/Dense>,
# compiled in the same run: CPU seconds (user + system, /usr/bin/time) of `g++ -std=c++17 -O2 -c`
# on (a) the README's opening program (its first ```cpp block), (b) a file that includes
# <proxemics/proxemics.hpp> and does nothing, (c) a program that instantiates the fuzzy
# relationship model's engine, the social field and T-RRT for double. Each file is compiled
# PROXEMICS_COMPILE_REPEAT times (default 5), interleaved, and the median is reported (the
# <Eigen/Dense> file's over all its compiles, whatever the include directory).
# PROXEMICS_COMPILE_PARTS=1 adds the README program's parts: its three headers and an empty
# main (headers), its field with a fixed lateral spread instead of the fuzzy model (field_fixed),
# that field and its T-RRT query (fixed_trrt), and the fuzzy relationship model alone, built and
# asked one σ_si (model). The differences split the README program's cost.
# PROXEMICS_COMPILE_COUNT=instructions counts the compiler's instructions instead (valgrind's
# cachegrind, every process of the driver summed): the same on every run whatever the machine's
# load, so one compile each is enough (PROXEMICS_COMPILE_REPEAT=1) and small changes show.
# Usage: scripts/compile_time.sh [INCLUDE_DIR ...] (default: this tree's include/); several
# directories (e.g. an older checkout's include/) are measured in the same run, side by side,
# each with the README program of the tree it belongs to (INCLUDE_DIR/../README.md, else this
# tree's).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cxx="${CXX:-g++}"
repeat="${PROXEMICS_COMPILE_REPEAT:-5}"
count="${PROXEMICS_COMPILE_COUNT:-seconds}"
case "$count" in
  seconds) unit="s" ;;
  instructions)
    unit="G instructions"
    command -v valgrind >/dev/null ||
      { echo "compile_time.sh: PROXEMICS_COMPILE_COUNT=instructions needs valgrind (apt-get install valgrind)" >&2; exit 2; } ;;
  *) echo "compile_time.sh: PROXEMICS_COMPILE_COUNT must be seconds or instructions, got '$count'" >&2; exit 2 ;;
esac
includes=("$@")
[ ${#includes[@]} -eq 0 ] && includes=("$root/include")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

printf '#include <Eigen/Dense>\n\nint main() { return 0; }\n' >"$work/eigen_dense.cpp"
printf '#include <proxemics/proxemics.hpp>\n\nint main() { return 0; }\n' >"$work/umbrella.cpp"
for i in "${!includes[@]}"; do
  readme="${includes[$i]}/../README.md"
  [ -f "$readme" ] || readme="$root/README.md"
  awk '/^```cpp$/ { if (seen++) exit; inside = 1; next } /^```$/ { if (inside) exit } inside' \
    "$readme" >"$work/readme_$i.cpp"
done
cat >"$work/instantiate.cpp" <<'CPP'
#include <proxemics/proxemics.hpp>

#include <cstdio>

int main() {
  using namespace proxemics;
  const social::RelationshipModel<double> model;  // the fuzzy engine (Eq. 5-8)
  const double sigma = model.sigma_si(social::Gender::female, 200.0, 0.5);
  const std::vector<social::Person<double>> people{
      social::Person<double>(Eigen::Vector2d(2.0, 2.2), pi, social::Gender::female, 0.4)};
  const social::SocialField<double> field(people, {}, Eigen::Vector2d(0.5, 0.5));
  const planning::Trrt planner(field, planning::Box<2>{Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 5)});
  const auto result = planner.solve(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(4.5, 4.5));
  std::printf("%g %g %zu\n", sigma, field.cost(Eigen::Vector2d(1, 1)), result.path.size());
  return result.solved() ? 0 : 1;
}
CPP

files=(eigen_dense readme umbrella instantiate)
if [ "${PROXEMICS_COMPILE_PARTS:-0}" = 1 ]; then
  files+=(headers field_fixed fixed_trrt model)
  # The parts are cut from this tree's README program (the same files for every tree measured),
  # so that they follow it; a README program they no longer fit stops the script.
  awk '/^```cpp$/ { if (seen++) exit; inside = 1; next } /^```$/ { if (inside) exit } inside' \
    "$root/README.md" >"$work/program.cpp"
  field_line='const social::SocialField<> field(people, {}, robot);'
  grep -qF "$field_line" "$work/program.cpp" && grep -q '^int main() {$' "$work/program.cpp" || {
    echo "compile_time.sh: the README program has no '$field_line' in main(); update the parts" >&2
    exit 1
  }
  { sed '/^int main() {$/,$d' "$work/program.cpp"; echo 'int main() { return 0; }'; } \
    >"$work/headers.cpp"
  sed "s|$field_line|const social::SocialField<> field(people, {}, robot, social::FixedLateralSpread<>{});|" \
    "$work/program.cpp" >"$work/fixed_trrt.cpp"
  {
    sed '/social::SocialField<> field(/q' "$work/fixed_trrt.cpp"
    echo '  std::printf("%g\n", field.cost(goal));'
    echo '}'
  } >"$work/field_fixed.cpp"
  cat >"$work/model.cpp" <<'CPP'
#include <proxemics/social/relationship_model.hpp>

#include <cstdio>

int main() {
  const proxemics::social::RelationshipModel<> model;
  std::printf("%g\n", model.sigma_si(proxemics::social::Gender::female, 200.0, 0.4));
}
CPP
fi

eigen_flags=$(pkg-config --cflags eigen3 2>/dev/null || echo "-I/usr/include/eigen3")
for ((r = 0; r < repeat; ++r)); do
  for i in "${!includes[@]}"; do
    for f in "${files[@]}"; do
      src="$work/$f.cpp"
      [ "$f" = readme ] && src="$work/readme_$i.cpp"
      if [ "$count" = instructions ]; then
        rm -f "$work"/cg.*
        valgrind --tool=cachegrind --cache-sim=no --trace-children=yes \
          --cachegrind-out-file="$work/cg.%p" "$cxx" -std=c++17 -O2 -I"${includes[$i]}" \
          $eigen_flags -c "$src" -o "$work/$f.o" 2>"$work/valgrind.log"
        echo "$i $f $(cat "$work"/cg.* | awk '/^summary:/ { s += $2 } END { printf "%.4f", s / 1e9 }')" \
          >>"$work/times"
      else
        /usr/bin/time -f "%U %S" -o "$work/t" "$cxx" -std=c++17 -O2 -I"${includes[$i]}" $eigen_flags \
          -c "$src" -o "$work/$f.o"
        echo "$i $f $(awk '{ print $1 + $2 }' "$work/t")" >>"$work/times"
      fi
    done
  done
done
if [ "$count" = instructions ]; then
  echo "$cxx -std=c++17 -O2 -c, instructions (cachegrind, all processes), median of $repeat"
else
  echo "$cxx -std=c++17 -O2 -c, CPU seconds (user + sys), median of $repeat; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
fi
for i in "${!includes[@]}"; do
  echo "-- ${includes[$i]}"
  # The <Eigen/Dense> file includes nothing of the library: its median is over all its compiles.
  awk -v i="$i" '$1 == i || $2 == "eigen_dense" { t[$2] = t[$2] " " $3 }
    END {
      n = split(list, names, " ")
      for (k = 1; k <= n; ++k) {
        m = split(substr(t[names[k]], 2), v, " ")
        for (a = 1; a <= m; ++a) for (b = a + 1; b <= m; ++b) if (v[b] < v[a]) { x = v[a]; v[a] = v[b]; v[b] = x }
        med[names[k]] = (m % 2) ? v[(m + 1) / 2] : (v[m / 2] + v[m / 2 + 1]) / 2
      }
      for (k = 1; k <= n; ++k)
        printf "%-12s %6.2f %s  %5.2f x <Eigen/Dense>\n", names[k], med[names[k]], unit, med[names[k]] / med["eigen_dense"]
    }' unit="$unit" list="${files[*]}" "$work/times"
done
