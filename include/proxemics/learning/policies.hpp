#pragma once
/// @file
/// @brief Greedy (random tie-breaking) and ε-greedy action selection over a QTable, with an
/// explicit random number generator and an ε schedule.

#include <proxemics/learning/detail/validate.hpp>
#include <proxemics/learning/q_table.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>

namespace proxemics::learning {

/// @brief Picks an action of largest Q(s, ·); among tied actions, uniformly at random.
///
/// Stateless, so `select` is const and thread-safe (the generator is the caller's).
class GreedyPolicy {
 public:
  /// @brief A greedy action of state s.
  /// @tparam Rng a UniformRandomBitGenerator (e.g. std::mt19937_64)
  /// @param q the action values
  /// @param s the state, @pre s < q.num_states()
  /// @param rng consulted only when two or more actions tie
  template <class Scalar, class Rng>
  std::size_t select(const QTable<Scalar>& q, std::size_t s, Rng& rng) const {
    const std::size_t n = q.num_actions(s);
    const Scalar best = q.max_value(s);
    std::size_t ties = 0;
    for (std::size_t a = 0; a < n; ++a) {
      ties += q(s, a) == best ? 1 : 0;
    }
    if (ties == 1) {
      return q.first_greedy_action(s);
    }
    // The k-th tied action, k uniform in [0, ties).
    std::size_t k = std::uniform_int_distribution<std::size_t>(0, ties - 1)(rng);
    for (std::size_t a = 0; a < n; ++a) {
      if (q(s, a) == best && k-- == 0) {
        return a;
      }
    }
    return q.first_greedy_action(s);  // not reached
  }
};

/// @brief The exploration rate as a function of the number of selections t made so far:
/// constant ε, or ε_t = max(ε_min, ε0 · decay^t).
class EpsilonSchedule {
 public:
  /// A constant ε ∈ [0, 1].
  static EpsilonSchedule constant(double epsilon) { return EpsilonSchedule(epsilon, 1.0, epsilon); }

  /// @brief ε_t = max(epsilon_min, epsilon0 · decay^t).
  /// @param epsilon0 initial rate, in [0, 1]
  /// @param decay per-selection factor, in (0, 1]
  /// @param epsilon_min floor, in [0, epsilon0]
  static EpsilonSchedule exponential(double epsilon0, double decay, double epsilon_min) {
    return EpsilonSchedule(epsilon0, decay, epsilon_min);
  }

  /// ε at selection t (t = 0 for the first).
  double at(std::uint64_t t) const noexcept {
    if (decay_ == 1.0) {
      return epsilon0_;
    }
    return std::max(epsilon_min_, epsilon0_ * std::pow(decay_, static_cast<double>(t)));
  }

  double epsilon0() const noexcept { return epsilon0_; }
  double decay() const noexcept { return decay_; }
  double epsilon_min() const noexcept { return epsilon_min_; }

 private:
  EpsilonSchedule(double epsilon0, double decay, double epsilon_min)
      : epsilon0_(epsilon0), decay_(decay), epsilon_min_(epsilon_min) {
    detail::require_unit_closed(epsilon0, "EpsilonSchedule", "epsilon0");
    detail::require_unit_open_closed(decay, "EpsilonSchedule", "decay");
    detail::require_unit_closed(epsilon_min, "EpsilonSchedule", "epsilon_min");
    if (epsilon_min > epsilon0) {
      detail::fail("EpsilonSchedule",
                   "epsilon_min must not exceed epsilon0 (" +
                       proxemics::detail::format_value(epsilon0) + ")",
                   epsilon_min);
    }
  }

  double epsilon0_;
  double decay_;
  double epsilon_min_;
};

/// @brief With probability ε_t an action uniformly at random among all actions of s (the greedy
/// ones included), otherwise a greedy action with random tie-breaking.
///
/// The policy counts its selections: the t-th call of `select` (t from 0) uses ε_t of its
/// schedule. Copyable value; `select` mutates the counter, so one policy per thread.
class EpsilonGreedyPolicy {
 public:
  /// A constant ε ∈ [0, 1] (default 0.1).
  explicit EpsilonGreedyPolicy(double epsilon = 0.1)
      : schedule_(EpsilonSchedule::constant(epsilon)) {}
  /// ε from a schedule.
  explicit EpsilonGreedyPolicy(EpsilonSchedule schedule) : schedule_(schedule) {}

  /// @brief An action of state s; advances the selection counter.
  /// @tparam Rng a UniformRandomBitGenerator
  /// @pre s < q.num_states()
  template <class Scalar, class Rng>
  std::size_t select(const QTable<Scalar>& q, std::size_t s, Rng& rng) {
    const double epsilon = schedule_.at(t_++);
    if (epsilon > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < epsilon) {
      return std::uniform_int_distribution<std::size_t>(0, q.num_actions(s) - 1)(rng);
    }
    return greedy_.select(q, s, rng);
  }

  /// ε for the next selection.
  double epsilon() const noexcept { return schedule_.at(t_); }
  /// Selections made so far.
  std::uint64_t time() const noexcept { return t_; }
  /// Sets the selection counter (e.g. to resume a run).
  void set_time(std::uint64_t t) noexcept { t_ = t; }
  const EpsilonSchedule& schedule() const noexcept { return schedule_; }

 private:
  EpsilonSchedule schedule_;
  GreedyPolicy greedy_{};
  std::uint64_t t_ = 0;
};

}  // namespace proxemics::learning
