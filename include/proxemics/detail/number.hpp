#pragma once
/// @file
/// @brief Text as numbers, for command lines, parameters and message tags: the whole text, or
/// nothing. std::stod alone takes "3x" as 3, throws a bare "stod" on "x", and accepts "inf" and
/// "nan"; std::stoull takes "-1" as 2^64 − 1. Each caller reports a failure in its own words.

#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace proxemics::detail {

/// @brief The whole text as a finite number; nothing for anything else.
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

/// @brief The whole text as a non-negative integer: decimal digits only (no sign, no exponent),
/// at most `max`; nothing for anything else.
inline std::optional<unsigned long long> whole_count(const std::string& text,
                                                     unsigned long long max = ~0ULL) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  unsigned long long value = 0;
  try {
    value = std::stoull(text);
  } catch (const std::exception&) {  // above 2^64 − 1
    return std::nullopt;
  }
  if (value > max) return std::nullopt;
  return value;
}

}  // namespace proxemics::detail
