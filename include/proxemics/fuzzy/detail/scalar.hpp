#pragma once
/// @file
/// @brief Internal helpers of the fuzzy area: parameter validation with messages in the
/// library's style, "proxemics::fuzzy::<Type>: <what>, got <value>" (docs/model.md, "Errors").

#include <proxemics/detail/scalar.hpp>

#include <stdexcept>
#include <string>
#include <string_view>

namespace proxemics::fuzzy::detail {

using proxemics::detail::format_value;
using proxemics::detail::infinity;
using proxemics::detail::is_finite;
using proxemics::detail::is_nan;
using proxemics::detail::quiet_nan;

/// Throws `std::invalid_argument("proxemics::fuzzy::<type>: <what>, got <value>")`.
template <class T>
[[noreturn]] void fail(std::string_view type, std::string_view what, const T& value) {
  proxemics::detail::fail("fuzzy", type, what, value);
}

/// Throws `std::invalid_argument("proxemics::fuzzy::<type>: <what>")`.
[[noreturn]] inline void fail_message(std::string_view type, std::string_view what) {
  proxemics::detail::fail("fuzzy", type, what);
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
void require_ordered(std::string_view type, std::string_view lo_name, const T& lo,
                     std::string_view hi_name, const T& hi) {
  if (!(lo <= hi)) {
    std::string what;
    what.append(lo_name)
        .append(" must be <= ")
        .append(hi_name)
        .append(" (")
        .append(format_value(hi))
        .append(")");
    fail(type, what, lo);
  }
}

/// Runs `make()` and, when `term_name` is not empty, names the term in any
/// `std::invalid_argument`: "proxemics::fuzzy::<Type>: …" becomes
/// "proxemics::fuzzy::<Type> '<name>': …" (other messages get the prefix "term '<name>': ").
template <class Make>
auto with_term_name(std::string_view term_name, Make&& make) -> decltype(make()) {
  if (term_name.empty()) return make();
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    std::string msg = e.what();
    const std::string quoted = " '" + std::string(term_name) + "'";
    const std::string_view prefix = "proxemics::fuzzy::";
    const auto colon = msg.find(": ");
    if (msg.compare(0, prefix.size(), prefix) == 0 && colon != std::string::npos) {
      msg.insert(colon, quoted);
    } else {
      msg.insert(0, "term" + quoted + ": ");
    }
    throw std::invalid_argument(msg);
  }
}

}  // namespace proxemics::fuzzy::detail
