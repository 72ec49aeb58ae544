#pragma once
/// @file
/// @brief Parameter checks shared by the learning area, in the library's message style
/// "proxemics::learning::<Name>: <what is wrong>, got <value>" (docs/model.md, "Errors").

#include <proxemics/detail/scalar.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace proxemics::learning::detail {

/// Throws `Error("proxemics::learning::<name>: <what>, got <value>")`.
template <class Error = std::invalid_argument, class V>
[[noreturn]] void fail(std::string_view name, std::string_view what, const V& value) {
  throw Error(proxemics::detail::error_message("learning", name, what, value));
}

/// Throws `Error("proxemics::learning::<name>: <what>")`.
template <class Error = std::invalid_argument>
[[noreturn]] void fail(std::string_view name, std::string_view what) {
  throw Error(proxemics::detail::error_message("learning", name, what));
}

/// Throws std::invalid_argument unless `value` is finite.
template <class Scalar>
void require_finite(Scalar value, const char* what, const char* name) {
  if (!std::isfinite(static_cast<double>(value)))
    fail(what, std::string(name) + " must be finite", value);
}

/// Throws std::invalid_argument unless `value` lies in (0, 1].
template <class Scalar>
void require_unit_open_closed(Scalar value, const char* what, const char* name) {
  const double v = static_cast<double>(value);
  if (!(v > 0.0 && v <= 1.0)) fail(what, std::string(name) + " must be in (0, 1]", v);
}

/// Throws std::invalid_argument unless `value` lies in [0, 1].
template <class Scalar>
void require_unit_closed(Scalar value, const char* what, const char* name) {
  const double v = static_cast<double>(value);
  if (!(v >= 0.0 && v <= 1.0)) fail(what, std::string(name) + " must be in [0, 1]", v);
}

}  // namespace proxemics::learning::detail
