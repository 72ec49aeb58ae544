#pragma once
/// @file
/// @brief The experiment's pluggable types as detection traits (C++17) and C++20 concepts: the
/// relationship model whose means the learner replaces (MeansModel), the planner of the legs
/// between pre-approach points (LegPlanner), the learner over the means (MeansLearner), what a
/// run evaluates (MeansEvaluator, in run.hpp beside Outcome) and one person's ground-truth field
/// (PersonField).
///
/// Each is checked by a `static_assert` at the template that takes it (Robot, run,
/// SimulatedHuman); docs/concepts.md describes them.

#include <proxemics/experiment/protocol.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/relationship_model.hpp>
#include <proxemics/social/spreads.hpp>

#include <cstdint>
#include <random>
#include <type_traits>
#include <utility>

namespace proxemics::experiment {

namespace detail {

template <class M, class = void>
struct has_with_means : std::false_type {};
template <class M>
struct has_with_means<M, std::void_t<decltype(std::declval<const M&>().with_means(
                             std::declval<const social::RelationshipMeans<double>&>()))>>
    : std::is_convertible<decltype(std::declval<const M&>().with_means(
                              std::declval<const social::RelationshipMeans<double>&>())),
                          M> {};

template <class L, class = void>
struct is_leg_planner : std::false_type {};
template <class L>
struct is_leg_planner<
    L, std::void_t<decltype(std::declval<const L&>()(
           std::declval<const social::SocialField<double>&>(), std::declval<const Point&>(),
           std::declval<const Point&>(), std::declval<std::uint64_t>()))>>
    : std::is_convertible<decltype(std::declval<const L&>()(
                              std::declval<const social::SocialField<double>&>(),
                              std::declval<const Point&>(), std::declval<const Point&>(),
                              std::declval<std::uint64_t>())),
                          LegResult> {};

template <class L, class Rng, class = void>
struct is_means_learner : std::false_type {};
template <class L, class Rng>
struct is_means_learner<L, Rng,
                        std::void_t<decltype(std::declval<const L&>().state()),
                                    decltype(std::declval<L&>().propose(std::declval<Rng&>())),
                                    decltype(std::declval<L&>().learn(std::declval<double>())),
                                    decltype(std::declval<const L&>().greedy_state()),
                                    decltype(std::declval<L&>().set_rho(std::declval<double>()))>>
    : std::bool_constant<
          std::is_convertible_v<decltype(std::declval<const L&>().state()), MeansIndex> &&
          std::is_convertible_v<decltype(std::declval<L&>().propose(std::declval<Rng&>())),
                                MeansIndex> &&
          std::is_convertible_v<decltype(std::declval<const L&>().greedy_state()), MeansIndex>> {};

template <class F, class = void>
struct is_person_field : std::false_type {};
template <class F>
struct is_person_field<
    F, std::void_t<decltype(std::declval<const F&>()(std::declval<const Point&>()))>>
    : std::is_convertible<decltype(std::declval<const F&>()(std::declval<const Point&>())),
                          double> {};

}  // namespace detail

/// @brief True if `M` is copy-constructible, has `with_means(const
/// social::RelationshipMeans<double>&) const` returning something convertible to `M` (the model
/// with its three membership means replaced) and `sigma_si(social::Gender, double distance_cm,
/// double relationship) const` returning something convertible to `double` (metres;
/// social::is_sigma_si_model_v) (MeansModel, docs/concepts.md).
template <class M>
inline constexpr bool is_means_model_v = std::is_copy_constructible_v<M>&&
    detail::has_with_means<M>::value&& social::is_sigma_si_model_v<M, double>;

/// @brief True if a const `L` is callable as `legs(estimated, from, to, seed)` with a
/// `const social::SocialField<double>&`, two `const Point&` and a `std::uint64_t`, returning
/// something convertible to LegResult (LegPlanner, docs/concepts.md).
template <class L>
inline constexpr bool is_leg_planner_v = detail::is_leg_planner<L>::value;

/// @brief True if `L` has `state() const`, `propose(Rng&)` and `greedy_state() const` returning
/// something convertible to MeansIndex, `learn(double)` and `set_rho(double)` (MeansLearner,
/// docs/concepts.md).
template <class L, class Rng = std::mt19937_64>
inline constexpr bool is_means_learner_v = detail::is_means_learner<L, Rng>::value;

/// @brief True if a const `F` is callable as `f(p)` with a `const Point&`, returning something
/// convertible to `double` (PersonField, docs/concepts.md).
template <class F>
inline constexpr bool is_person_field_v = detail::is_person_field<F>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// @brief C++20 spelling of is_means_model_v.
template <class M>
concept MeansModel = is_means_model_v<M>;
/// @brief C++20 spelling of is_leg_planner_v.
template <class L>
concept LegPlanner = is_leg_planner_v<L>;
/// @brief C++20 spelling of is_means_learner_v.
template <class L, class Rng = std::mt19937_64>
concept MeansLearner = is_means_learner_v<L, Rng>;
/// @brief C++20 spelling of is_person_field_v.
template <class F>
concept PersonField = is_person_field_v<F>;
#endif

}  // namespace proxemics::experiment
