#pragma once
/// @file
/// @brief Run-time selection of the built-in norms, hedges and defuzzifiers (variants and enums
/// over the compile-time types of norms.hpp, hedges.hpp and defuzzifiers.hpp).

#include <proxemics/fuzzy/defuzzifiers.hpp>
#include <proxemics/fuzzy/hedges.hpp>
#include <proxemics/fuzzy/norms.hpp>
#include <proxemics/fuzzy/rule_parser.hpp>

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

namespace proxemics::fuzzy {

/// @brief A t-norm chosen at run time (conjunction, implication).
using RuntimeTNorm = std::variant<Minimum, AlgebraicProduct, BoundedDifference, DrasticProduct,
                                  EinsteinProduct, HamacherProduct, NilpotentMinimum>;

/// @brief An s-norm chosen at run time (disjunction, aggregation).
using RuntimeSNorm = std::variant<Maximum, AlgebraicSum, BoundedSum, DrasticSum, EinsteinSum,
                                  HamacherSum, NilpotentMaximum, NormalizedSum, UnboundedSum>;

namespace detail {
template <class V, std::size_t... I>
std::optional<V> norm_by_name(std::string_view name, std::index_sequence<I...>) {
  std::optional<V> out;
  (void)((std::string_view(std::variant_alternative_t<I, V>::fll_name) == name &&
          (out.emplace(std::in_place_index<I>), true)) ||
         ...);
  return out;
}
}  // namespace detail

/// @brief The t-norm named `name` in FLL ("Minimum", "AlgebraicProduct", …), or nullopt.
/// (A template of nothing, as make_snorm: only a file that calls it compiles it.)
template <class Unused = void>
[[nodiscard]] std::optional<RuntimeTNorm> make_tnorm(std::string_view name) {
  return detail::norm_by_name<RuntimeTNorm>(
      name, std::make_index_sequence<std::variant_size_v<RuntimeTNorm>>{});
}

/// @brief The s-norm named `name` in FLL ("Maximum", "AlgebraicSum", …), or nullopt.
template <class Unused = void>
[[nodiscard]] std::optional<RuntimeSNorm> make_snorm(std::string_view name) {
  return detail::norm_by_name<RuntimeSNorm>(
      name, std::make_index_sequence<std::variant_size_v<RuntimeSNorm>>{});
}

/// @brief The FLL name of a run-time norm.
template <class... N>
[[nodiscard]] const char* norm_name(const std::variant<N...>& n) {
  return std::visit([](const auto& f) { return std::decay_t<decltype(f)>::fll_name; }, n);
}

/// @brief Applies a run-time norm to (a, b).
template <class T, class... N>
[[nodiscard]] T apply_norm(const std::variant<N...>& n, T a, T b) {
  return std::visit([&](const auto& f) { return static_cast<T>(f(a, b)); }, n);
}

/// @brief Applies the hedge `h` (hedges.hpp) to the degree `mu`.
template <class T>
[[nodiscard]] T apply_hedge(HedgeKind h, T mu) {
  switch (h) {
    case HedgeKind::Not: return Not{}(mu);
    case HedgeKind::Very: return Very{}(mu);
    case HedgeKind::Somewhat: return Somewhat{}(mu);
    case HedgeKind::Extremely: return Extremely{}(mu);
    case HedgeKind::Seldom: return Seldom{}(mu);
    case HedgeKind::Any: return Any{}(mu);
  }
  return mu;
}

/// @brief The defuzzifiers selectable at run time.
enum class DefuzzifierKind {
  Centroid,
  Bisector,
  MeanOfMaximum,
  SmallestOfMaximum,
  LargestOfMaximum,
  WeightedAverage,
  WeightedSum
};

/// @brief A run-time defuzzifier: its kind and, for the integral ones, the resolution.
struct RuntimeDefuzzifier {
  DefuzzifierKind kind = DefuzzifierKind::Centroid;
  std::size_t resolution = 100;  ///< samples over the range (integral defuzzifiers)
};

/// @brief True for the defuzzifiers that sample the aggregate (all but the weighted ones).
[[nodiscard]] constexpr bool is_integral(DefuzzifierKind k) noexcept {
  return k != DefuzzifierKind::WeightedAverage && k != DefuzzifierKind::WeightedSum;
}

/// @brief The FLL name of a defuzzifier kind.
[[nodiscard]] constexpr const char* defuzzifier_name(DefuzzifierKind k) noexcept {
  switch (k) {
    case DefuzzifierKind::Centroid: return "Centroid";
    case DefuzzifierKind::Bisector: return "Bisector";
    case DefuzzifierKind::MeanOfMaximum: return "MeanOfMaximum";
    case DefuzzifierKind::SmallestOfMaximum: return "SmallestOfMaximum";
    case DefuzzifierKind::LargestOfMaximum: return "LargestOfMaximum";
    case DefuzzifierKind::WeightedAverage: return "WeightedAverage";
    case DefuzzifierKind::WeightedSum: return "WeightedSum";
  }
  return "?";
}

/// @brief The defuzzifier kind named `name` in FLL, or nullopt.
[[nodiscard]] inline std::optional<DefuzzifierKind> defuzzifier_by_name(
    std::string_view name) noexcept {
  for (DefuzzifierKind k :
       {DefuzzifierKind::Centroid, DefuzzifierKind::Bisector, DefuzzifierKind::MeanOfMaximum,
        DefuzzifierKind::SmallestOfMaximum, DefuzzifierKind::LargestOfMaximum,
        DefuzzifierKind::WeightedAverage, DefuzzifierKind::WeightedSum})
    if (name == defuzzifier_name(k)) return k;
  return std::nullopt;
}

/// @brief Defuzzifies the aggregate sampled at the `d.resolution` midpoints of [minimum, maximum]
/// with the integral defuzzifier `d.kind` (defuzzifiers.hpp).
/// @pre `is_integral(d.kind)`.
template <class T>
[[nodiscard]] T defuzzify_samples(const RuntimeDefuzzifier& d, const T* samples, T minimum,
                                  T maximum) {
  const std::size_t n = d.resolution;
  switch (d.kind) {
    case DefuzzifierKind::Centroid: return Centroid{}.from_samples(samples, n, minimum, maximum);
    case DefuzzifierKind::Bisector: return Bisector{}.from_samples(samples, n, minimum, maximum);
    case DefuzzifierKind::MeanOfMaximum:
      return MeanOfMaximum{}.from_samples(samples, n, minimum, maximum);
    case DefuzzifierKind::SmallestOfMaximum:
      return SmallestOfMaximum{}.from_samples(samples, n, minimum, maximum);
    case DefuzzifierKind::LargestOfMaximum:
      return LargestOfMaximum{}.from_samples(samples, n, minimum, maximum);
    case DefuzzifierKind::WeightedAverage:
    case DefuzzifierKind::WeightedSum: break;
  }
  return std::numeric_limits<T>::quiet_NaN();
}

/// @brief Defuzzifies fired (degree w, term value z) pairs with the weighted defuzzifier `kind`.
/// @pre `!is_integral(kind)`.
template <class T>
[[nodiscard]] T defuzzify_weighted(DefuzzifierKind kind, const T* w, const T* z, std::size_t n) {
  return kind == DefuzzifierKind::WeightedSum ? WeightedSum{}.from_weights(w, z, n)
                                              : WeightedAverage{}.from_weights(w, z, n);
}

/// @brief aggregate[i] = aggregation(aggregate[i], implication(term_samples[i], degree)) for
/// i < n: one fired consequent added to an output's sampled aggregate, in firing order (as
/// fuzzylite's Aggregated term). The norms are resolved once, outside the loop.
template <class T>
void aggregate_clipped(const RuntimeTNorm& implication, const RuntimeSNorm& aggregation,
                       const T* term_samples, T degree, T* aggregate, std::size_t n) {
  std::visit(
      [&](const auto& imp, const auto& agg) {
        using I = std::decay_t<decltype(imp)>;
        using A = std::decay_t<decltype(agg)>;
        if (std::is_same_v<I, Minimum> && std::is_same_v<A, Maximum> && !detail::is_nan(degree)) {
          // The common Mamdani case. With a non-NaN degree and an aggregate that never holds
          // NaN, plain min/max (which the compiler vectorises) equal the NaN-aware norms.
          for (std::size_t i = 0; i < n; ++i) {
            const T clipped = term_samples[i] < degree ? term_samples[i] : degree;
            aggregate[i] = aggregate[i] < clipped ? clipped : aggregate[i];
          }
        } else {
          for (std::size_t i = 0; i < n; ++i)
            aggregate[i] = agg(aggregate[i], imp(term_samples[i], degree));
        }
      },
      implication, aggregation);
}

namespace detail {

/// fuzzylite's `a > b` with its 1e-6 tolerance (a rule fires when its strength is "> 0").
template <class T>
bool fl_is_gt(T a, T b) {
  return fl_gt(a, b);
}

/// fuzzylite's bound to [lo, hi] with its tolerance; NaN stays NaN.
template <class T>
T fl_bound(T x, T lo, T hi) {
  if (fl_gt(x, hi)) return hi;
  if (fl_lt(x, lo)) return lo;
  return x;
}

}  // namespace detail

}  // namespace proxemics::fuzzy
