#pragma once
/// @file
/// @brief Mathematical constants shared by every area (one spelling of π for the library).

namespace proxemics {

/// @brief π in the scalar type `T` (C++17 has no `std::numbers`; C++20's `std::numbers::pi_v`
/// has the same value).
/// @tparam T a floating-point type, or any type constructible from `long double`.
template <class T>
inline constexpr T pi_v = T(3.141592653589793238462643383279502884L);

/// @brief π as a double.
inline constexpr double pi = pi_v<double>;

}  // namespace proxemics
