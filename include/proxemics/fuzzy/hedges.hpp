#pragma once
/// @file
/// @brief Linguistic hedges with the formulas of fuzzylite 6: Not, Very, Somewhat, Extremely,
/// Seldom, Any.
///
/// A hedge is an empty functor `template <class T> T operator()(T mu) const` applied to a
/// membership degree, with `static constexpr const char* fll_name` (the keyword in rule text).

#include <cmath>

namespace proxemics::fuzzy {

/// @brief not: 1 − μ.
struct Not {
  static constexpr const char* fll_name = "not";
  template <class T>
  T operator()(T mu) const {
    return T(1) - mu;
  }
};

/// @brief very: μ².
struct Very {
  static constexpr const char* fll_name = "very";
  template <class T>
  T operator()(T mu) const {
    return mu * mu;
  }
};

/// @brief somewhat: √μ.
struct Somewhat {
  static constexpr const char* fll_name = "somewhat";
  template <class T>
  T operator()(T mu) const {
    using std::sqrt;
    return sqrt(mu);
  }
};

/// @brief extremely: 2μ² for μ ≤ 0.5, else 1 − 2(1 − μ)² (a contrast intensifier).
struct Extremely {
  static constexpr const char* fll_name = "extremely";
  template <class T>
  T operator()(T mu) const {
    return mu <= T(0.5) ? T(2) * mu * mu : T(1) - T(2) * (T(1) - mu) * (T(1) - mu);
  }
};

/// @brief seldom: √(μ/2) for μ ≤ 0.5, else 1 − √((1 − μ)/2) (a contrast diluter).
struct Seldom {
  static constexpr const char* fll_name = "seldom";
  template <class T>
  T operator()(T mu) const {
    using std::sqrt;
    return mu <= T(0.5) ? sqrt(mu / T(2)) : T(1) - sqrt((T(1) - mu) / T(2));
  }
};

/// @brief any: 1 whatever μ (in rules, `x is any` holds for every input value).
struct Any {
  static constexpr const char* fll_name = "any";
  template <class T>
  T operator()(T /*mu*/) const {
    return T(1);
  }
};

}  // namespace proxemics::fuzzy
