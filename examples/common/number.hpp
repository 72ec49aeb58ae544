#pragma once
// A command-line value as a number, for the examples and benchmarks: the whole text and finite
// (std::stod alone takes "3x" as 3, throws a bare "stod" on "x", and accepts "inf" and "nan").
// Each caller reports a failure in its own words.

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace proxemics::examples {

inline std::optional<double> whole_number(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace proxemics::examples
