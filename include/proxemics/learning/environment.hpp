#pragma once
/// @file
/// @brief The Environment concept (see docs/concepts.md "Environment") and a small driver loop
/// for users who do not want to write their own.

#include <proxemics/learning/detail/validate.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::learning {

/// @brief What an environment's step() may return: the reward and the next state.
template <class Scalar = double>
struct Transition {
  Scalar reward;           ///< the reward of the transition
  std::size_t next_state;  ///< the state reached
};

namespace detail {
template <class T, class = void>
struct has_reset : std::false_type {};
template <class T>
struct has_reset<T, std::void_t<decltype(std::declval<T&>().reset())>>
    : std::is_convertible<decltype(std::declval<T&>().reset()), std::size_t> {};

template <class T, class = void>
struct has_actions : std::false_type {};
template <class T>
struct has_actions<T, std::void_t<decltype(std::declval<const T&>().actions(std::size_t{}))>>
    : std::is_convertible<decltype(std::declval<const T&>().actions(std::size_t{})), std::size_t> {
};

template <class R, class = void>
struct is_transition : std::false_type {};
template <class R>
struct is_transition<R, std::void_t<decltype(std::declval<const R&>().reward),
                                    decltype(std::declval<const R&>().next_state)>>
    : std::bool_constant<
          std::is_convertible_v<decltype(std::declval<const R&>().reward), double> &&
          std::is_convertible_v<decltype(std::declval<const R&>().next_state), std::size_t>> {};

template <class T, class = void>
struct has_step : std::false_type {};
template <class T>
struct has_step<T, std::void_t<decltype(std::declval<T&>().step(std::size_t{}, std::size_t{}))>>
    : is_transition<std::decay_t<decltype(std::declval<T&>().step(std::size_t{}, std::size_t{}))>> {
};
}  // namespace detail

/// @brief True when T models Environment: `reset()` → state, `actions(state) const` → number of
/// actions, `step(state, action)` → {reward, next_state}. See docs/concepts.md "Environment".
template <class T>
inline constexpr bool is_environment_v =
    detail::has_reset<T>::value&& detail::has_actions<T>::value&& detail::has_step<T>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// C++20 spelling of is_environment_v.
template <class T>
concept Environment = is_environment_v<T>;
#endif

/// @brief Everything the driver knows about one step, passed to the observer.
template <class Scalar = double>
struct StepRecord {
  std::uint64_t t;         ///< step number, from 0
  std::size_t state;       ///< s
  std::size_t action;      ///< a
  Scalar reward;           ///< r
  std::size_t next_state;  ///< s′
  Scalar delta;            ///< the learner's temporal difference
};

/// An observer that does nothing.
struct NoObserver {
  template <class Record>
  void operator()(const Record&) const noexcept {}
};

/// @brief The per-state action counts of an environment with states 0 … states − 1, to size a
/// QTable or a learner.
template <class Env>
std::vector<std::size_t> action_counts(const Env& env, std::size_t states) {
  static_assert(detail::has_actions<Env>::value,
                "Environment: missing `std::size_t actions(std::size_t state) const` "
                "(see docs/concepts.md \"Environment\")");
  std::vector<std::size_t> counts(states);
  for (std::size_t s = 0; s < states; ++s) {
    counts[s] = static_cast<std::size_t>(env.actions(s));
  }
  return counts;
}

/// @brief The driver loop: s = env.reset(); then `steps` times a = policy.select(q, s, rng),
/// {r, s′} = env.step(s, a), learner.step(s, a, r, s′), observer(record), s = s′.
/// @tparam Env models Environment
/// @tparam Learner has `q()` (a QTable) and `step(s, a, r, s′)` (RLearner, QLearner)
/// @tparam Policy has `select(q, s, rng)` (GreedyPolicy, EpsilonGreedyPolicy)
/// @return the last state reached. Throws std::logic_error when the environment's action count
/// of a state differs from the learner's table.
template <class Env, class Learner, class Policy, class Rng, class Observer = NoObserver>
std::size_t run(Env& env, Learner& learner, Policy& policy, std::uint64_t steps, Rng& rng,
                Observer&& observer = Observer{}) {
  static_assert(
      detail::has_reset<Env>::value,
      "Environment: missing `std::size_t reset()` (see docs/concepts.md \"Environment\")");
  static_assert(detail::has_actions<Env>::value,
                "Environment: missing `std::size_t actions(std::size_t state) const` "
                "(see docs/concepts.md \"Environment\")");
  static_assert(detail::has_step<Env>::value,
                "Environment: missing `step(std::size_t state, std::size_t action)` returning "
                "{reward, next_state} (see docs/concepts.md \"Environment\")");
  using Scalar = std::decay_t<decltype(learner.q()(std::size_t{}, std::size_t{}))>;
  std::size_t s = static_cast<std::size_t>(env.reset());
  for (std::uint64_t t = 0; t < steps; ++t) {
    const std::size_t n = static_cast<std::size_t>(env.actions(s));
    if (s >= learner.q().num_states() || n != learner.q().num_actions(s)) {
      detail::fail<std::logic_error>("run",
                                     "the environment's state " + std::to_string(s) +
                                         " must be in the learner's table with as many actions",
                                     n);
    }
    const std::size_t a = policy.select(learner.q(), s, rng);
    const auto transition = env.step(s, a);
    const auto r = static_cast<Scalar>(transition.reward);
    const auto s_next = static_cast<std::size_t>(transition.next_state);
    const Scalar delta = learner.step(s, a, r, s_next);
    observer(StepRecord<Scalar>{t, s, a, r, s_next, delta});
    s = s_next;
  }
  return s;
}

}  // namespace proxemics::learning
