#pragma once
/// @file
/// @brief The CostField and ValidityChecker concepts: what the planner plans over.
///
/// A cost field maps a configuration (a point) to a scalar cost. Anything models it that has a
/// member `cost(const Point&) const` returning an arithmetic type, or that is callable as
/// `f(p)` on a const object returning one. A validity checker says whether a point is free of
/// obstacles: a member `bool is_valid(const Point&) const`, or a const callable returning a type
/// convertible to bool. See docs/concepts.md ("CostField", "ValidityChecker").

#include <type_traits>
#include <utility>

namespace proxemics::planning {

namespace detail {

template <class F, class Point, class = void>
struct cost_member_result {};
template <class F, class Point>
struct cost_member_result<
    F, Point, std::void_t<decltype(std::declval<const F&>().cost(std::declval<const Point&>()))>> {
  using type = std::decay_t<decltype(std::declval<const F&>().cost(std::declval<const Point&>()))>;
};

template <class F, class Point, class = void>
struct cost_call_result {};
template <class F, class Point>
struct cost_call_result<
    F, Point, std::void_t<decltype(std::declval<const F&>()(std::declval<const Point&>()))>> {
  using type = std::decay_t<decltype(std::declval<const F&>()(std::declval<const Point&>()))>;
};

template <class Result, class = void>
struct is_arithmetic_result : std::false_type {};
template <class Result>
struct is_arithmetic_result<Result, std::void_t<typename Result::type>>
    : std::is_arithmetic<typename Result::type> {};

template <class F, class Point, class = void>
struct has_is_valid_member : std::false_type {};
template <class F, class Point>
struct has_is_valid_member<
    F, Point,
    std::void_t<decltype(std::declval<const F&>().is_valid(std::declval<const Point&>()))>>
    : std::is_convertible<decltype(std::declval<const F&>().is_valid(std::declval<const Point&>())),
                          bool> {};

template <class F, class Point, class = void>
struct is_validity_callable : std::false_type {};
template <class F, class Point>
struct is_validity_callable<
    F, Point, std::void_t<decltype(std::declval<const F&>()(std::declval<const Point&>()))>>
    : std::is_convertible<decltype(std::declval<const F&>()(std::declval<const Point&>())), bool> {
};

}  // namespace detail

/// @brief True if `F` has a member `cost(const Point&) const` returning an arithmetic type.
template <class F, class Point>
inline constexpr bool has_cost_member_v =
    detail::is_arithmetic_result<detail::cost_member_result<F, Point>>::value;

/// @brief True if a const `F` is callable as `f(p)` with a `const Point&`, returning an arithmetic
/// type.
template <class F, class Point>
inline constexpr bool is_cost_callable_v =
    detail::is_arithmetic_result<detail::cost_call_result<F, Point>>::value;

/// @brief True if `F` models CostField over `Point` (member `cost` or callable; see
/// docs/concepts.md).
template <class F, class Point>
inline constexpr bool is_cost_field_v = has_cost_member_v<F, Point> || is_cost_callable_v<F, Point>;

/// @brief True if `F` models ValidityChecker over `Point` (member `is_valid` or callable to bool).
template <class F, class Point>
inline constexpr bool is_validity_checker_v =
    detail::has_is_valid_member<F, Point>::value || detail::is_validity_callable<F, Point>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// @brief C++20 spelling of is_cost_field_v.
template <class F, class Point>
concept CostField = is_cost_field_v<F, Point>;
/// @brief C++20 spelling of is_validity_checker_v.
template <class F, class Point>
concept ValidityChecker = is_validity_checker_v<F, Point>;
#endif

/// @brief Compile-time check with a readable message; use at entry points.
/// @tparam F the candidate cost field type.
/// @tparam Point the point type the planner evaluates it at.
template <class F, class Point>
constexpr bool assert_cost_field() {
  static_assert(is_cost_field_v<F, Point>,
                "proxemics::planning: the type does not model CostField: it needs a member "
                "`cost(const Point&) const` returning an arithmetic type, or a const call "
                "operator `operator()(const Point&) const` returning one "
                "(see docs/concepts.md, \"CostField\")");
  return is_cost_field_v<F, Point>;
}

/// @brief Compile-time check with a readable message; use at entry points.
/// @tparam F the candidate validity checker type.
/// @tparam Point the point type the planner checks.
template <class F, class Point>
constexpr bool assert_validity_checker() {
  static_assert(is_validity_checker_v<F, Point>,
                "proxemics::planning: the type does not model ValidityChecker: it needs a member "
                "`bool is_valid(const Point&) const`, or a const call operator "
                "`operator()(const Point&) const` returning a type convertible to bool "
                "(see docs/concepts.md, \"ValidityChecker\")");
  return is_validity_checker_v<F, Point>;
}

/// @brief The cost type a field returns at a `Point` (the member `cost` wins over the call
/// operator).
template <class F, class Point>
using cost_result_t =
    typename std::conditional_t<has_cost_member_v<F, Point>, detail::cost_member_result<F, Point>,
                                detail::cost_call_result<F, Point>>::type;

/// @brief Evaluates a cost field at `p`: `f.cost(p)` if that member exists, else `f(p)`.
/// @tparam F a type modelling CostField over `Point`.
/// @param f the field.
/// @param p the point.
/// @pre `is_cost_field_v<F, Point>` (checked at compile time with a readable message).
template <class F, class Point>
constexpr auto evaluate_cost(const F& f, const Point& p) {
  if constexpr (has_cost_member_v<F, Point>) {
    return f.cost(p);
  } else if constexpr (is_cost_callable_v<F, Point>) {
    return f(p);
  } else {
    assert_cost_field<F, Point>();
    return 0.0;
  }
}

/// @brief Checks a point with a validity checker: `v.is_valid(p)` if that member exists, else
/// `v(p)`.
/// @pre `is_validity_checker_v<V, Point>` (checked at compile time with a readable message).
template <class V, class Point>
constexpr bool check_validity(const V& v, const Point& p) {
  if constexpr (detail::has_is_valid_member<V, Point>::value) {
    return static_cast<bool>(v.is_valid(p));
  } else if constexpr (detail::is_validity_callable<V, Point>::value) {
    return static_cast<bool>(v(p));
  } else {
    assert_validity_checker<V, Point>();
    return false;
  }
}

/// @brief The validity checker with no obstacles: every point is valid.
struct AlwaysValid {
  /// @brief Always true.
  template <class Point>
  constexpr bool is_valid(const Point& /*p*/) const noexcept {
    return true;
  }
};

}  // namespace proxemics::planning
