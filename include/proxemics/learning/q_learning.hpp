#pragma once
/// @file
/// @brief Discounted tabular Q-learning (Watkins 1989), beside R-learning for comparison.

#include <proxemics/learning/detail/validate.hpp>
#include <proxemics/learning/q_table.hpp>
#include <proxemics/learning/tabular_learner.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::learning {

/// @brief Named parameters of QLearner. Defaults: α = 0.1, γ = 0.9, Q0 = 0.
template <class Scalar = double>
struct QLearningParameters {
  Scalar alpha = Scalar(0.1);    ///< step size, in (0, 1]
  Scalar gamma = Scalar(0.9);    ///< discount factor, in [0, 1)
  Scalar initial_q = Scalar(0);  ///< initial Q(s, a) when the learner creates the table (finite)

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    detail::require_unit_open_closed(alpha, "QLearningParameters", "alpha");
    const double g = static_cast<double>(gamma);
    if (!(g >= 0.0 && g < 1.0)) {
      detail::fail("QLearningParameters", "gamma must be in [0, 1)", g);
    }
    detail::require_finite(initial_q, "QLearningParameters", "initial_q");
  }
};

/// @brief Tabular Q-learning: δ = r + γ max_a′ Q(s′, a′) − Q(s, a); Q(s, a) += α δ.
/// Same pieces and calling convention as RLearner.
template <class Scalar = double>
class QLearner : public TabularLearner<Scalar, QLearningParameters<Scalar>> {
  using Base = TabularLearner<Scalar, QLearningParameters<Scalar>>;
  using Base::params_;
  using Base::q_;

 public:
  using Parameters = QLearningParameters<Scalar>;

  /// The constructors of TabularLearner: (states, actions[, params]), (actions_per_state, params),
  /// (initial table, params).
  using Base::Base;

  /// Learns from one transition (s, a, r, s′); returns δ. Throws as RLearner::step.
  Scalar step(std::size_t s, std::size_t a, Scalar r, std::size_t s_next) {
    detail::check_step(q_, s, a, r, s_next, "QLearner");
    const Scalar delta = r + params_.gamma * q_.max_value(s_next) - q_(s, a);
    q_(s, a) += params_.alpha * delta;
    return delta;
  }

  /// Learns from a transition into a terminal state (no bootstrap): δ = r − Q(s, a).
  Scalar step_terminal(std::size_t s, std::size_t a, Scalar r) {
    detail::check_step(q_, s, a, r, s, "QLearner");
    const Scalar delta = r - q_(s, a);
    q_(s, a) += params_.alpha * delta;
    return delta;
  }
};

}  // namespace proxemics::learning
