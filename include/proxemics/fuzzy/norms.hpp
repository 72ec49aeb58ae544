#pragma once
/// @file
/// @brief T-norms (fuzzy AND, implication) and s-norms (fuzzy OR, aggregation) with the formulas of
/// fuzzylite 6, and the `TNorm` / `SNorm` concepts.
///
/// Each norm is an empty functor with `template <class T> T operator()(T a, T b) const` and
/// `static constexpr const char* fll_name`. Where fuzzylite compares with a tolerance (its
/// `Op::isEq`, |a − b| < 1e-6) the same tolerance is used (`tolerance`), so that results agree at
/// the edges; Minimum and Maximum ignore a NaN argument, as fuzzylite's `Op::min` / `Op::max` do.

#include <proxemics/fuzzy/detail/scalar.hpp>

#include <type_traits>
#include <utility>

namespace proxemics::fuzzy {

/// @brief The comparison tolerance of fuzzylite 6 (`fuzzylite::macheps`).
template <class T>
inline T tolerance() {
  return T(1e-6);
}

namespace detail {
template <class T>
bool fl_eq(T a, T b) {
  using std::abs;
  return a == b || abs(a - b) < tolerance<T>();
}
template <class T>
bool fl_gt(T a, T b) {
  return !fl_eq(a, b) && a > b;
}
template <class T>
bool fl_lt(T a, T b) {
  return !fl_eq(a, b) && a < b;
}
}  // namespace detail

/// @brief Base of the built-in t-norms. Empty; a user t-norm needs no base (docs/concepts.md).
struct TNormTag {};
/// @brief Base of the built-in s-norms: what `is_snorm_v` detects, besides a user norm's
/// `static constexpr bool is_snorm = true`.
struct SNormTag {};

// ---------------------------------------------------------------------------------------- t-norms

/// @brief min(a, b) (NaN arguments are ignored, as fuzzylite).
struct Minimum : TNormTag {
  static constexpr const char* fll_name = "Minimum";
  template <class T>
  T operator()(T a, T b) const {
    if (detail::is_nan(a)) return b;
    if (detail::is_nan(b)) return a;
    return b < a ? b : a;
  }
};

/// @brief a · b.
struct AlgebraicProduct : TNormTag {
  static constexpr const char* fll_name = "AlgebraicProduct";
  template <class T>
  T operator()(T a, T b) const {
    return a * b;
  }
};

/// @brief max(0, a + b − 1) (Łukasiewicz t-norm).
struct BoundedDifference : TNormTag {
  static constexpr const char* fll_name = "BoundedDifference";
  template <class T>
  T operator()(T a, T b) const {
    const T d = a + b - T(1);
    return d > T(0) ? d : T(0);
  }
};

/// @brief min(a, b) when max(a, b) = 1 (within the tolerance), else 0.
struct DrasticProduct : TNormTag {
  static constexpr const char* fll_name = "DrasticProduct";
  template <class T>
  T operator()(T a, T b) const {
    return detail::fl_eq(Maximum_(a, b), T(1)) ? Minimum{}(a, b) : T(0);
  }

 private:
  template <class T>
  static T Maximum_(T a, T b) {
    return a < b ? b : a;
  }
};

/// @brief a b / (2 − (a + b − a b)).
struct EinsteinProduct : TNormTag {
  static constexpr const char* fll_name = "EinsteinProduct";
  template <class T>
  T operator()(T a, T b) const {
    return (a * b) / (T(2) - (a + b - a * b));
  }
};

/// @brief a b / (a + b − a b), 0 when a + b = 0 (within the tolerance).
struct HamacherProduct : TNormTag {
  static constexpr const char* fll_name = "HamacherProduct";
  template <class T>
  T operator()(T a, T b) const {
    if (detail::fl_eq(a + b, T(0))) return T(0);
    return (a * b) / (a + b - a * b);
  }
};

/// @brief min(a, b) when a + b > 1 (beyond the tolerance), else 0.
struct NilpotentMinimum : TNormTag {
  static constexpr const char* fll_name = "NilpotentMinimum";
  template <class T>
  T operator()(T a, T b) const {
    return detail::fl_gt(a + b, T(1)) ? Minimum{}(a, b) : T(0);
  }
};

// ---------------------------------------------------------------------------------------- s-norms

/// @brief max(a, b) (NaN arguments are ignored, as fuzzylite).
struct Maximum : SNormTag {
  static constexpr const char* fll_name = "Maximum";
  template <class T>
  T operator()(T a, T b) const {
    if (detail::is_nan(a)) return b;
    if (detail::is_nan(b)) return a;
    return a < b ? b : a;
  }
};

/// @brief a + b − a b (probabilistic OR).
struct AlgebraicSum : SNormTag {
  static constexpr const char* fll_name = "AlgebraicSum";
  template <class T>
  T operator()(T a, T b) const {
    return a + b - a * b;
  }
};

/// @brief min(1, a + b).
struct BoundedSum : SNormTag {
  static constexpr const char* fll_name = "BoundedSum";
  template <class T>
  T operator()(T a, T b) const {
    const T s = a + b;
    return s < T(1) ? s : T(1);
  }
};

/// @brief max(a, b) when min(a, b) = 0 (within the tolerance), else 1.
struct DrasticSum : SNormTag {
  static constexpr const char* fll_name = "DrasticSum";
  template <class T>
  T operator()(T a, T b) const {
    return detail::fl_eq(b < a ? b : a, T(0)) ? Maximum{}(a, b) : T(1);
  }
};

/// @brief (a + b) / (1 + a b).
struct EinsteinSum : SNormTag {
  static constexpr const char* fll_name = "EinsteinSum";
  template <class T>
  T operator()(T a, T b) const {
    return (a + b) / (T(1) + a * b);
  }
};

/// @brief (a + b − 2 a b) / (1 − a b), 1 when a b = 1 (within the tolerance).
struct HamacherSum : SNormTag {
  static constexpr const char* fll_name = "HamacherSum";
  template <class T>
  T operator()(T a, T b) const {
    if (detail::fl_eq(a * b, T(1))) return T(1);
    return (a + b - T(2) * a * b) / (T(1) - a * b);
  }
};

/// @brief max(a, b) when a + b < 1 (beyond the tolerance), else 1.
struct NilpotentMaximum : SNormTag {
  static constexpr const char* fll_name = "NilpotentMaximum";
  template <class T>
  T operator()(T a, T b) const {
    return detail::fl_lt(a + b, T(1)) ? Maximum{}(a, b) : T(1);
  }
};

/// @brief (a + b) / max(1, a + b), as fuzzylite 6.
struct NormalizedSum : SNormTag {
  static constexpr const char* fll_name = "NormalizedSum";
  template <class T>
  T operator()(T a, T b) const {
    const T s = a + b;
    return s / (s > T(1) ? s : T(1));
  }
};

/// @brief a + b (not bounded by 1).
struct UnboundedSum : SNormTag {
  static constexpr const char* fll_name = "UnboundedSum";
  template <class T>
  T operator()(T a, T b) const {
    return a + b;
  }
};

// ---------------------------------------------------------------------------------------- traits

/// @brief Detection trait: `N` is a norm over `T` when `const N` is callable as `n(a, b)` with two
/// `T` and the result converts to `T` (see docs/concepts.md, "Norm (t-norm, s-norm)").
template <class N, class T, class = void>
struct is_norm : std::false_type {};
template <class N, class T>
struct is_norm<
    N, T, std::void_t<decltype(std::declval<const N&>()(std::declval<T>(), std::declval<T>()))>>
    : std::is_convertible<decltype(std::declval<const N&>()(std::declval<T>(), std::declval<T>())),
                          T> {};
template <class N, class T = double>
inline constexpr bool is_norm_v = is_norm<N, T>::value;

/// @brief A t-norm: a norm that is not one of the built-in s-norms. A user type is a t-norm when it
/// is a norm and may declare `static constexpr bool is_snorm = true` to be an s-norm instead.
template <class N, class = void>
struct declares_snorm : std::is_base_of<SNormTag, N> {};
template <class N>
struct declares_snorm<N, std::void_t<decltype(N::is_snorm)>> : std::bool_constant<N::is_snorm> {};

/// @brief Detection trait for t-norms (conjunction, implication).
template <class N, class T = double>
inline constexpr bool is_tnorm_v = is_norm_v<N, T> && !declares_snorm<N>::value;
/// @brief Detection trait for s-norms (disjunction, aggregation): a norm deriving from the built-in
/// s-norm tag or declaring `static constexpr bool is_snorm = true`.
template <class N, class T = double>
inline constexpr bool is_snorm_v = declares_snorm<N>::value&& is_norm_v<N, T>;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// @brief C++20 spelling of `is_norm_v`.
template <class N, class T = double>
concept Norm = is_norm_v<N, T>;
/// @brief C++20 spelling of `is_tnorm_v`.
template <class N, class T = double>
concept TNorm = is_tnorm_v<N, T>;
/// @brief C++20 spelling of `is_snorm_v`.
template <class N, class T = double>
concept SNorm = is_snorm_v<N, T>;
#endif

}  // namespace proxemics::fuzzy
