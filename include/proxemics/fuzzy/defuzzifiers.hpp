#pragma once
/// @file
/// @brief Defuzzifiers with the algorithms of fuzzylite 6, and the `IntegralDefuzzifier` /
/// `WeightedDefuzzifier` concepts.
///
/// **Integral defuzzifiers** (Mamdani outputs: Centroid, Bisector, MeanOfMaximum,
/// SmallestOfMaximum, LargestOfMaximum) look at a membership function only at the `resolution`
/// midpoints of [minimum, maximum], as fuzzylite does:
///
///     dx = (maximum − minimum) / resolution,
///     x_i = minimum + (i + 0.5) dx,   i = 0 … resolution − 1.
///
/// Each offers two entry points that give identical results:
/// - `d(f, minimum, maximum, resolution)` samples a callable `f` (any `MembershipFunction`);
/// - `d.from_samples(mu, resolution, minimum, maximum)` takes the samples `mu[i] = f(x_i)` already
///   computed, e.g. by an engine that keeps its aggregated output as an array of samples (see
///   `sample_points`). This is the fast path.
/// A membership that is 0 at every sample has no centroid: Centroid and Bisector return NaN (0/0,
/// as fuzzylite); the maximum-based ones then see a plateau of zeros covering the whole range.
///
/// **Weighted defuzzifiers** (Takagi–Sugeno outputs: WeightedAverage, WeightedSum) combine fired
/// rules' (degree w_k, term value z_k) pairs: Σ w z / Σ w and Σ w z; `from_weights(w, z, n)`. With
/// no pair the result is NaN (the engine then uses the output's default).

#include <proxemics/fuzzy/detail/scalar.hpp>
#include <proxemics/fuzzy/membership.hpp>
#include <proxemics/fuzzy/norms.hpp>

#include <cstddef>
#include <type_traits>
#include <utility>

namespace proxemics::fuzzy {

/// @brief Default number of samples of an integral defuzzifier (fuzzylite's default).
inline constexpr std::size_t default_resolution = 100;

/// @brief The `i`-th sampling midpoint of [minimum, maximum] at `resolution` samples.
template <class T>
T sample_point(T minimum, T maximum, std::size_t resolution, std::size_t i) {
  const T dx = (maximum - minimum) / static_cast<T>(resolution);
  return minimum + (static_cast<T>(i) + T(0.5)) * dx;
}

/// @brief Writes the `resolution` sampling midpoints of [minimum, maximum] to `out`.
template <class T>
void sample_points(T minimum, T maximum, std::size_t resolution, T* out) {
  for (std::size_t i = 0; i < resolution; ++i)
    out[i] = sample_point(minimum, maximum, resolution, i);
}

/// @brief Base of the integral defuzzifiers (CRTP; the concept they model is
/// `IntegralDefuzzifier`), written once against an accessor `mu(i)`: the derived class provides
/// `static T run(Mu&& mu, std::size_t n, T minimum, T maximum)` and gets `operator()` over a
/// membership function and `from_samples` (docs/concepts.md, "Defuzzifier").
template <class Derived>
struct IntegralDefuzzifierBase {
  /// @brief Defuzzifies the membership `f` sampled at the `resolution` midpoints of [minimum,
  /// maximum].
  /// @pre `resolution ≥ 1`, minimum < maximum, both finite.
  template <class T, class F>
  T operator()(const F& f, T minimum, T maximum,
               std::size_t resolution = default_resolution) const {
    static_assert(
        is_membership_function_v<F, T>,
        "proxemics::fuzzy: a defuzzifier needs a membership function: `T operator()(T x) const` "
        "(see docs/concepts.md, \"Membership function\")");
    const T dx = (maximum - minimum) / static_cast<T>(resolution);
    return Derived::run(
        [&](std::size_t i) {
          return static_cast<T>(f(minimum + (static_cast<T>(i) + T(0.5)) * dx));
        },
        resolution, minimum, maximum);
  }
  /// @brief Defuzzifies precomputed samples `mu[i]` = membership at `sample_point(minimum, maximum,
  /// resolution, i)`.
  /// @pre `mu` holds `resolution ≥ 1` values.
  template <class T>
  T from_samples(const T* mu, std::size_t resolution, T minimum, T maximum) const {
    return Derived::run([mu](std::size_t i) { return mu[i]; }, resolution, minimum, maximum);
  }
};

namespace detail {
/// The sampling point where the sampled membership `mu(i)` is largest: of maxima equal within
/// fuzzylite's 1e-6 tolerance, the first or (`last_of_ties`) the last (SmallestOfMaximum,
/// LargestOfMaximum).
template <bool last_of_ties, class Mu, class T>
T point_of_maximum(Mu&& mu, std::size_t n, T minimum, T maximum) {
  const T dx = (maximum - minimum) / static_cast<T>(n);
  T y_max = T(-1), x_max = last_of_ties ? maximum : minimum;
  for (std::size_t i = 0; i < n; ++i) {
    const T y = mu(i);
    if (fl_gt(y, y_max) || (last_of_ties && fl_eq(y, y_max))) {
      y_max = y;
      x_max = minimum + (static_cast<T>(i) + T(0.5)) * dx;
    }
  }
  return x_max;
}

}  // namespace detail

/// @brief Centroid Σ x_i μ_i / Σ μ_i over the sampling midpoints (NaN when every μ_i is 0).
///
/// The sums run in 8 interleaved partial sums (the compiler turns them into vector adds; one serial
/// chain of 2 × resolution dependent additions would dominate an engine evaluation). The result
/// differs from fuzzylite's left-to-right sums by rounding only (~1e-16 relative).
struct Centroid : IntegralDefuzzifierBase<Centroid> {
  static constexpr const char* fll_name = "Centroid";
  template <class Mu, class T>
  static T run(Mu&& mu, std::size_t n, T minimum, T maximum) {
    constexpr std::size_t lanes = 8;
    const T dx = (maximum - minimum) / static_cast<T>(n);
    T area[lanes] = {}, moment[lanes] = {};
    std::size_t i = 0;
    for (; i + lanes <= n; i += lanes) {
      for (std::size_t j = 0; j < lanes; ++j) {
        const T y = mu(i + j);
        area[j] += y;
        moment[j] += y * (minimum + (static_cast<T>(i + j) + T(0.5)) * dx);
      }
    }
    for (std::size_t j = 0; i < n; ++i, ++j) {
      const T y = mu(i);
      area[j] += y;
      moment[j] += y * (minimum + (static_cast<T>(i) + T(0.5)) * dx);
    }
    for (std::size_t w = lanes / 2; w > 0; w /= 2) {
      for (std::size_t j = 0; j < w; ++j) {
        area[j] += area[j + w];
        moment[j] += moment[j + w];
      }
    }
    return moment[0] / area[0];
  }
};

/// @brief Bisector: the x splitting the sampled area in two halves, found as fuzzylite does
/// (samples taken alternately from the left and the right end, whichever side has the smaller area
/// so far, then the last left and right sampling points averaged inversely weighted by their side's
/// area).
struct Bisector : IntegralDefuzzifierBase<Bisector> {
  static constexpr const char* fll_name = "Bisector";
  template <class Mu, class T>
  static T run(Mu&& mu, std::size_t n, T minimum, T maximum) {
    const T dx = (maximum - minimum) / static_cast<T>(n);
    std::size_t left = 0, right = 0;
    T left_area = T(0), right_area = T(0);
    T x_left = minimum, x_right = maximum;
    for (std::size_t k = 0; k < n; ++k) {
      if (detail::fl_eq(left_area, right_area) || left_area < right_area) {
        x_left = minimum + (static_cast<T>(left) + T(0.5)) * dx;
        left_area += mu(left);
        ++left;
      } else {
        x_right = maximum - (static_cast<T>(right) + T(0.5)) * dx;
        right_area += mu(n - 1 - right);
        ++right;
      }
    }
    return (left_area * x_right + right_area * x_left) / (left_area + right_area);
  }
};

/// @brief Smallest sampling point where the sampled membership reaches its maximum (ties within
/// fuzzylite's 1e-6 tolerance keep the first).
struct SmallestOfMaximum : IntegralDefuzzifierBase<SmallestOfMaximum> {
  static constexpr const char* fll_name = "SmallestOfMaximum";
  template <class Mu, class T>
  static T run(Mu&& mu, std::size_t n, T minimum, T maximum) {
    return detail::point_of_maximum<false>(mu, n, minimum, maximum);
  }
};

/// @brief Largest sampling point where the sampled membership reaches its maximum (ties within
/// fuzzylite's 1e-6 tolerance move to the later point).
struct LargestOfMaximum : IntegralDefuzzifierBase<LargestOfMaximum> {
  static constexpr const char* fll_name = "LargestOfMaximum";
  template <class Mu, class T>
  static T run(Mu&& mu, std::size_t n, T minimum, T maximum) {
    return detail::point_of_maximum<true>(mu, n, minimum, maximum);
  }
};

/// @brief Mean of the first and last sampling points of the first plateau at the maximum
/// (fuzzylite's MeanOfMaximum: a later, separate plateau of the same height is not included).
struct MeanOfMaximum : IntegralDefuzzifierBase<MeanOfMaximum> {
  static constexpr const char* fll_name = "MeanOfMaximum";
  template <class Mu, class T>
  static T run(Mu&& mu, std::size_t n, T minimum, T maximum) {
    const T dx = (maximum - minimum) / static_cast<T>(n);
    T y_max = T(-1), x_smallest = minimum, x_largest = maximum;
    bool same_plateau = false;
    for (std::size_t i = 0; i < n; ++i) {
      const T y = mu(i);
      const T x = minimum + (static_cast<T>(i) + T(0.5)) * dx;
      if (detail::fl_gt(y, y_max)) {
        y_max = y;
        x_smallest = x;
        x_largest = x;
        same_plateau = true;
      } else if (same_plateau && detail::fl_eq(y, y_max)) {
        x_largest = x;
      } else if (detail::fl_lt(y, y_max)) {
        same_plateau = false;
      }
    }
    return (x_largest + x_smallest) / T(2);
  }
};

/// @brief Takagi–Sugeno weighted average Σ w_k z_k / Σ w_k of fired rules (NaN when none fired).
struct WeightedAverage {
  static constexpr const char* fll_name = "WeightedAverage";
  /// @param w fired degrees; @param z term values (Constant value, Linear value at the inputs).
  template <class T>
  T from_weights(const T* w, const T* z, std::size_t n) const {
    if (n == 0) return detail::quiet_nan<T>();
    T sum = T(0), weights = T(0);
    for (std::size_t k = 0; k < n; ++k) {
      sum += w[k] * z[k];
      weights += w[k];
    }
    return sum / weights;
  }
};

/// @brief Takagi–Sugeno weighted sum Σ w_k z_k of fired rules (NaN when none fired).
struct WeightedSum {
  static constexpr const char* fll_name = "WeightedSum";
  template <class T>
  T from_weights(const T* w, const T* z, std::size_t n) const {
    if (n == 0) return detail::quiet_nan<T>();
    T sum = T(0);
    for (std::size_t k = 0; k < n; ++k) sum += w[k] * z[k];
    return sum;
  }
};

/// @brief Detection trait: `D` defuzzifies sampled memberships over `T` (`d.from_samples(const T*,
/// std::size_t, T, T)` returning a `T`); see docs/concepts.md, "Defuzzifier".
template <class D, class T, class = void>
struct is_integral_defuzzifier : std::false_type {};
template <class D, class T>
struct is_integral_defuzzifier<
    D, T,
    std::void_t<decltype(std::declval<const D&>().from_samples(
        std::declval<const T*>(), std::size_t{}, std::declval<T>(), std::declval<T>()))>>
    : std::is_convertible<decltype(std::declval<const D&>().from_samples(
                              std::declval<const T*>(), std::size_t{}, std::declval<T>(),
                              std::declval<T>())),
                          T> {};
template <class D, class T = double>
inline constexpr bool is_integral_defuzzifier_v = is_integral_defuzzifier<D, T>::value;

/// @brief Detection trait: `D` combines Takagi–Sugeno (degree, value) pairs (`d.from_weights(const
/// T*, const T*, std::size_t)` returning a `T`).
template <class D, class T, class = void>
struct is_weighted_defuzzifier : std::false_type {};
template <class D, class T>
struct is_weighted_defuzzifier<
    D, T,
    std::void_t<decltype(std::declval<const D&>().from_weights(
        std::declval<const T*>(), std::declval<const T*>(), std::size_t{}))>>
    : std::is_convertible<decltype(std::declval<const D&>().from_weights(
                              std::declval<const T*>(), std::declval<const T*>(), std::size_t{})),
                          T> {};
template <class D, class T = double>
inline constexpr bool is_weighted_defuzzifier_v = is_weighted_defuzzifier<D, T>::value;

/// @brief Either kind of defuzzifier.
template <class D, class T = double>
inline constexpr bool is_defuzzifier_v =
    is_integral_defuzzifier_v<D, T> || is_weighted_defuzzifier_v<D, T>;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// @brief C++20 spelling of `is_integral_defuzzifier_v`.
template <class D, class T = double>
concept IntegralDefuzzifier = is_integral_defuzzifier_v<D, T>;
/// @brief C++20 spelling of `is_weighted_defuzzifier_v`.
template <class D, class T = double>
concept WeightedDefuzzifier = is_weighted_defuzzifier_v<D, T>;
/// @brief C++20 spelling of `is_defuzzifier_v`.
template <class D, class T = double>
concept Defuzzifier = is_defuzzifier_v<D, T>;
#endif

}  // namespace proxemics::fuzzy
