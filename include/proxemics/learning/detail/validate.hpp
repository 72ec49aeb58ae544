#pragma once
/// @file
/// @brief Parameter checks shared by the learning area (messages name the parameter).

#include <cmath>
#include <stdexcept>
#include <string>

namespace proxemics::learning::detail {

/// Throws std::invalid_argument unless `value` is finite.
template <class Scalar>
void require_finite(Scalar value, const char* what, const char* name) {
  if (!std::isfinite(static_cast<double>(value))) {
    throw std::invalid_argument(std::string(what) + ": " + name + " must be finite");
  }
}

/// Throws std::invalid_argument unless `value` lies in (0, 1].
template <class Scalar>
void require_unit_open_closed(Scalar value, const char* what, const char* name) {
  const double v = static_cast<double>(value);
  if (!(v > 0.0 && v <= 1.0)) {
    throw std::invalid_argument(std::string(what) + ": " + name + " must be in (0, 1], got " +
                                std::to_string(v));
  }
}

/// Throws std::invalid_argument unless `value` lies in [0, 1].
template <class Scalar>
void require_unit_closed(Scalar value, const char* what, const char* name) {
  const double v = static_cast<double>(value);
  if (!(v >= 0.0 && v <= 1.0)) {
    throw std::invalid_argument(std::string(what) + ": " + name + " must be in [0, 1], got " +
                                std::to_string(v));
  }
}

}  // namespace proxemics::learning::detail
