#pragma once
/// @file
/// @brief Average-reward R-learning (Schwartz 1993), with the corrected update of the paper's
/// Eq. 10 / Algorithm 1 (which print "R + R̄" where R − ρ is meant).

#include <proxemics/learning/detail/validate.hpp>
#include <proxemics/learning/q_table.hpp>
#include <proxemics/learning/tabular_learner.hpp>

#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace proxemics::learning {

/// How the average-reward estimate ρ is updated.
enum class RhoUpdate {
  /// Schwartz's R-learning: only after a greedy action (tested before the Q update),
  /// ρ += β (r − ρ + max Q(s′,·) − max Q(s,·)).
  greedy_gated,
  /// Differential Q-learning (Wan, Naik, Sutton 2021): after every step, ρ += β δ.
  differential
};

/// @brief Named parameters of RLearner. Defaults: α = 0.1, β = 0.01, ρ0 = 0, Q0 = 0, gated ρ.
template <class Scalar = double>
struct RLearningParameters {
  Scalar alpha = Scalar(0.1);    ///< step size of Q, in (0, 1]
  Scalar beta = Scalar(0.01);    ///< step size of ρ, in (0, 1]
  Scalar rho0 = Scalar(0);       ///< initial average-reward estimate (finite)
  Scalar initial_q = Scalar(0);  ///< initial Q(s, a) when the learner creates the table (finite)
  RhoUpdate rho_update = RhoUpdate::greedy_gated;  ///< gated (R-learning) or differential

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const {
    detail::require_unit_open_closed(alpha, "RLearningParameters", "alpha");
    detail::require_unit_open_closed(beta, "RLearningParameters", "beta");
    detail::require_finite(rho0, "RLearningParameters", "rho0");
    detail::require_finite(initial_q, "RLearningParameters", "initial_q");
  }
};

/// @brief Tabular R-learning: owns Q and ρ; the caller owns the loop and calls step().
///
/// One step on the transition (s, a, r, s′), with every quantity taken before the update:
///
///     δ = r − ρ + max_a′ Q(s′, a′) − Q(s, a)
///     Q(s, a) += α δ
///     greedy_gated:  if Q(s, a) = max_a Q(s, a) (before the update)
///                        ρ += β (r − ρ + max_a′ Q(s′, a′) − max_a Q(s, a))
///     differential:  ρ += β δ
///
/// (On a greedy step the gated increment equals β δ: the two variants differ only in the gate.)
/// @tparam Scalar float or double
template <class Scalar = double>
class RLearner : public TabularLearner<Scalar, RLearningParameters<Scalar>> {
  using Base = TabularLearner<Scalar, RLearningParameters<Scalar>>;
  using Base::params_;
  using Base::q_;

 public:
  using Parameters = RLearningParameters<Scalar>;

  /// The constructors of TabularLearner: (states, actions[, params]), (actions_per_state, params),
  /// (initial table, params); ρ starts at params.rho0.
  using Base::Base;

  /// @brief Learns from one transition; returns the temporal difference δ.
  /// @param s the state, @param a the action taken in it, @param r the reward,
  /// @param s_next the next state. Throws std::out_of_range / std::invalid_argument for a state or
  /// action outside the table or a non-finite reward (nothing is changed then).
  Scalar step(std::size_t s, std::size_t a, Scalar r, std::size_t s_next) {
    detail::check_step(q_, s, a, r, s_next, "RLearner");
    const Scalar max_next = q_.max_value(s_next);
    const Scalar max_here = q_.max_value(s);
    const Scalar q_sa = q_(s, a);
    const bool greedy = q_sa == max_here;  // before the Q update
    const Scalar delta = r - rho_ + max_next - q_sa;
    q_(s, a) = q_sa + params_.alpha * delta;
    if (params_.rho_update == RhoUpdate::differential) {
      rho_ += params_.beta * delta;
    } else if (greedy) {
      rho_ += params_.beta * (r - rho_ + max_next - max_here);
    }
    return delta;
  }

  /// The average-reward estimate ρ.
  Scalar rho() const noexcept { return rho_; }
  /// Overrides ρ (e.g. ρ0 = the reward of the initial state, known only after a first evaluation).
  void set_rho(Scalar rho) {
    detail::require_finite(rho, "RLearner", "rho");
    rho_ = rho;
  }

 private:
  Scalar rho_ = params_.rho0;  // after the base has validated the parameters
};

}  // namespace proxemics::learning
