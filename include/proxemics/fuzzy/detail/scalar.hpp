#pragma once
/// @file
/// @brief Internal helpers shared by the fuzzy area: scalar-generic NaN/finite tests, parameter
/// validation with readable messages.

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace proxemics::fuzzy::detail {

/// NaN test that needs only `operator!=` (works for autodiff-like scalars).
template <class T>
constexpr bool is_nan(const T& x) {
  return x != x;
}

/// Finite test that needs only arithmetic and `operator==`: inf - inf and NaN - NaN are NaN.
template <class T>
constexpr bool is_finite(const T& x) {
  return (x - x) == (x - x);
}

template <class T>
T quiet_nan() {
  return std::numeric_limits<T>::quiet_NaN();
}

template <class T>
T infinity() {
  return std::numeric_limits<T>::infinity();
}

template <class T, class = void>
struct is_streamable : std::false_type {};
template <class T>
struct is_streamable<T, std::void_t<decltype(std::declval<std::ostream&>() << std::declval<const T&>())>>
    : std::true_type {};

/// Formats a parameter value for an error message ("-1", "0.15", "inf", "nan").
template <class T>
std::string format_value(const T& x) {
  std::ostringstream os;
  os.precision(10);
  if constexpr (std::is_arithmetic_v<T>) {
    os << static_cast<double>(x);
  } else if constexpr (is_streamable<T>::value) {
    os << x;
  } else {
    os << "(value)";
  }
  return os.str();
}

/// Throws `std::invalid_argument("<type>: <what>, got <value>")`.
template <class T>
[[noreturn]] void fail(std::string_view type, std::string_view what, const T& value) {
  std::string msg;
  msg.append(type).append(": ").append(what).append(", got ").append(format_value(value));
  throw std::invalid_argument(msg);
}

[[noreturn]] inline void fail_message(std::string_view type, std::string_view what) {
  std::string msg;
  msg.append(type).append(": ").append(what);
  throw std::invalid_argument(msg);
}

template <class T>
void require_not_nan(std::string_view type, std::string_view name, const T& value) {
  if (is_nan(value)) fail(type, std::string(name) + " must be a number", value);
}

template <class T>
void require_finite(std::string_view type, std::string_view name, const T& value) {
  if (!is_finite(value)) fail(type, std::string(name) + " must be finite", value);
}

template <class T>
void require_positive(std::string_view type, std::string_view name, const T& value) {
  require_finite(type, name, value);
  if (!(value > T(0))) fail(type, std::string(name) + " must be > 0", value);
}

/// Term heights are membership degrees: finite and in [0, 1].
template <class T>
void require_height(std::string_view type, const T& height) {
  if (!(height >= T(0) && height <= T(1))) fail(type, "height must be in [0, 1]", height);
}

/// Requires `lo <= hi` for two named parameters (both already checked against NaN).
template <class T>
void require_ordered(std::string_view type, std::string_view lo_name, const T& lo, std::string_view hi_name,
                     const T& hi) {
  if (!(lo <= hi)) {
    std::string what;
    what.append(lo_name).append(" must be <= ").append(hi_name).append(" (").append(format_value(hi)).append(")");
    fail(type, what, lo);
  }
}

/// Runs `make()` and, when `term_name` is not empty, prefixes any `std::invalid_argument` message
/// with "term '<name>': ".
template <class Make>
auto with_term_name(std::string_view term_name, Make&& make) -> decltype(make()) {
  if (term_name.empty()) return make();
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    std::string msg = "term '";
    msg.append(term_name).append("': ").append(e.what());
    throw std::invalid_argument(msg);
  }
}

}  // namespace proxemics::fuzzy::detail
