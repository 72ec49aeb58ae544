#pragma once
/// @file
/// @brief Internal helpers shared by the areas: scalar-generic NaN/finite tests and the one
/// error-message style (docs/model.md, "Errors"):
/// "proxemics::<area>::<Name>: <what is wrong>, got <value>".

#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace proxemics::detail {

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
struct is_streamable<
    T, std::void_t<decltype(std::declval<std::ostream&>() << std::declval<const T&>())>>
    : std::true_type {};

/// Formats a number for an error message ("-1", "0.15", "inf", "nan"). Not a template, so that
/// a program builds one string stream for its messages, not one per type of value.
///
/// The library's message builders and one-time parameter checks are `[[gnu::cold]]`: optimized
/// for size, they take less of the compile of every program that includes them
/// (docs/benchmarks.md, "A user's program"), and they run once per construction or on an error.
[[gnu::cold]] inline std::string format_number(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

/// Formats a value for an error message ("-1", "0.15", "inf", "nan").
template <class T>
std::string format_value(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return format_number(static_cast<double>(x));
  } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
    return std::string(std::string_view(x));  // what a stream would write
  } else {
    std::ostringstream os;
    os.precision(10);
    if constexpr (is_streamable<T>::value) {
      os << x;
    } else {
      os << "(value)";
    }
    return os.str();
  }
}

/// "proxemics::<area>::<name>: <what>" (the prefix of every library message).
[[gnu::cold]] inline std::string error_message(std::string_view area, std::string_view name,
                                               std::string_view what) {
  std::string msg = "proxemics::";
  msg.append(area).append("::").append(name).append(": ").append(what);
  return msg;
}

/// "proxemics::<area>::<name>: <what>, got <value>".
template <class T>
[[gnu::cold]] std::string error_message(std::string_view area, std::string_view name,
                                        std::string_view what, const T& value) {
  return error_message(area, name, what).append(", got ").append(format_value(value));
}

/// Throws `std::invalid_argument("proxemics::<area>::<name>: <what>, got <value>")`.
template <class T>
[[noreturn]] void fail(std::string_view area, std::string_view name, std::string_view what,
                       const T& value) {
  throw std::invalid_argument(error_message(area, name, what, value));
}

/// Throws `std::invalid_argument("proxemics::<area>::<name>: <what>")`.
[[noreturn]] inline void fail(std::string_view area, std::string_view name, std::string_view what) {
  throw std::invalid_argument(error_message(area, name, what));
}

}  // namespace proxemics::detail
