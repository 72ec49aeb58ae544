// fis_compare OUT REF: checks fis_eval's output OUT against a reference REF written by
// scripts/fuzzy_reference.sh ("# tolerance t1 t2 ..." then one line of values per row). Values
// agree when both are NaN, equal, or within the output's tolerance. Exit status 0 when all agree.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {
std::vector<double> values(const std::string& line) {
  std::istringstream ls(line);
  std::vector<double> v;
  for (std::string t; ls >> t;) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fis_compare OUT REF\n";
    return 2;
  }
  std::ifstream out(argv[1]), ref(argv[2]);
  std::string a, b;
  if (!out || !ref || !std::getline(ref, b) || b.rfind("# tolerance", 0) != 0) {
    std::cerr << "fis_compare: cannot read " << argv[1] << " or the tolerance line of " << argv[2]
              << "\n";
    return 1;
  }
  const std::vector<double> tolerance = values(b.substr(11));
  std::size_t row = 0, bad = 0;
  while (std::getline(ref, b)) {
    ++row;
    if (!std::getline(out, a)) {
      std::cerr << "fis_compare: output has " << row - 1 << " rows, the reference more\n";
      return 1;
    }
    const std::vector<double> x = values(a), y = values(b);
    if (x.size() != y.size() || y.size() != tolerance.size()) {
      std::cerr << "fis_compare: row " << row << ": " << x.size() << " values, reference "
                << y.size() << "\n";
      return 1;
    }
    for (std::size_t o = 0; o < x.size(); ++o) {
      const bool same = (std::isnan(x[o]) && std::isnan(y[o])) || x[o] == y[o] ||
                        std::fabs(x[o] - y[o]) <= tolerance[o];
      if (!same && ++bad <= 10)
        std::fprintf(stderr, "fis_compare: row %zu output %zu: fis_eval %.17g, fuzzylite %.17g\n",
                     row, o, x[o], y[o]);
    }
  }
  if (std::getline(out, a)) {
    std::cerr << "fis_compare: output has more rows than the reference (" << row << ")\n";
    return 1;
  }
  if (bad) {
    std::cerr << "fis_compare: " << bad << " values differ\n";
    return 1;
  }
  std::cout << "fis_compare: " << row << " rows agree\n";
  return 0;
}
