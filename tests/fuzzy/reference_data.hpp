// Reads the fuzzylite reference data of tests/data/fuzzy/ (written by scripts/fuzzy_reference.sh):
// NAME.rows (input rows; '#' comments and a first line of names skipped) and NAME.ref (a
// "# tolerance t1 t2 ..." line, then one line of output values per row, "nan" allowed).
#pragma once

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics_test {

struct ReferenceData {
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<double>> outputs;
  std::vector<double> tolerance;
};

inline std::vector<double> parse_numbers(const std::string& line) {
  std::istringstream is(line);
  std::vector<double> v;
  std::string tok;
  while (is >> tok) v.push_back(std::strtod(tok.c_str(), nullptr));  // strtod reads "nan" and "inf"
  return v;
}

inline ReferenceData read_reference(const std::string& name) {
  const std::string base = std::string(PROXEMICS_SOURCE_DIR) + "/tests/data/fuzzy/" + name;
  ReferenceData d;
  std::ifstream rows(base + ".rows"), ref(base + ".ref");
  if (!rows || !ref) throw std::runtime_error("missing reference data " + base + ".rows/.ref");
  std::string line;
  bool first = true;
  while (std::getline(rows, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (first && line.find_first_of("abcdefghijklmnopqrstuvwxyz") != std::string::npos &&
        line.find("nan") == std::string::npos) {
      first = false;
      continue;
    }
    first = false;
    d.rows.push_back(parse_numbers(line));
  }
  while (std::getline(ref, line)) {
    if (line.rfind("# tolerance", 0) == 0) {
      d.tolerance = parse_numbers(line.substr(11));
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    d.outputs.push_back(parse_numbers(line));
  }
  if (d.rows.size() != d.outputs.size())
    throw std::runtime_error(base + ": rows and outputs differ in count");
  return d;
}

/// Equal within `tol`, or both NaN.
inline bool agrees(double value, double expected, double tol) {
  if (std::isnan(expected)) return std::isnan(value);
  return std::fabs(value - expected) <= tol;
}

}  // namespace proxemics_test
