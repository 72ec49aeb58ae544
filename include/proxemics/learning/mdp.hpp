#pragma once
/// @file
/// @brief A finite tabular MDP, relative value iteration for its optimal average reward, and
/// exact average-reward evaluation of a deterministic policy — the reference the learners are
/// checked against.

#include <proxemics/learning/detail/validate.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::learning {

/// @brief A finite MDP: states 0 … S − 1, state s with actions 0 … num_actions(s) − 1, each (s, a)
/// with a distribution over next states and an expected reward.
class TabularMdp {
 public:
  /// One possible next state of (s, a).
  struct Outcome {
    std::size_t next_state;
    double probability;
  };

  /// @param actions_per_state one count per state, each ≥ 1
  explicit TabularMdp(std::vector<std::size_t> actions_per_state)
      : counts_(std::move(actions_per_state)) {
    if (counts_.empty()) {
      detail::fail("TabularMdp", "states must be at least 1", counts_.size());
    }
    offsets_.resize(counts_.size() + 1, 0);
    for (std::size_t s = 0; s < counts_.size(); ++s) {
      if (counts_[s] == 0) {
        detail::fail("TabularMdp", "actions of state " + std::to_string(s) + " must be at least 1",
                     counts_[s]);
      }
      offsets_[s + 1] = offsets_[s] + counts_[s];
    }
    outcomes_.resize(offsets_.back());
    rewards_.assign(offsets_.back(), 0.0);
  }

  std::size_t num_states() const noexcept { return counts_.size(); }
  std::size_t num_actions(std::size_t s) const { return counts_.at(s); }
  const std::vector<std::size_t>& action_counts() const noexcept { return counts_; }

  /// @brief Adds probability p of reaching `next` from (s, a) with reward r on that transition
  /// (the expected reward of (s, a) accumulates p · r). p ∈ (0, 1], r finite.
  void add_transition(std::size_t s, std::size_t a, std::size_t next, double p, double r = 0.0) {
    const std::size_t k = index(s, a);
    if (next >= counts_.size()) {
      detail::fail<std::out_of_range>(
          "TabularMdp", "next state must be below " + std::to_string(counts_.size()), next);
    }
    if (!(p > 0.0 && p <= 1.0)) {
      detail::fail("TabularMdp", "probability must be in (0, 1]", p);
    }
    detail::require_finite(r, "TabularMdp", "reward");
    outcomes_[k].push_back({next, p});
    rewards_[k] += p * r;
  }

  /// Adds r to the expected reward of (s, a) (a reward that does not depend on the next state).
  void add_reward(std::size_t s, std::size_t a, double r) {
    detail::require_finite(r, "TabularMdp", "reward");
    rewards_[index(s, a)] += r;
  }

  const std::vector<Outcome>& outcomes(std::size_t s, std::size_t a) const {
    return outcomes_[index(s, a)];
  }
  double expected_reward(std::size_t s, std::size_t a) const { return rewards_[index(s, a)]; }

  /// Throws std::invalid_argument unless every (s, a) has probabilities summing to 1 (± 1e-9).
  void validate() const {
    for (std::size_t s = 0; s < counts_.size(); ++s) {
      for (std::size_t a = 0; a < counts_[s]; ++a) {
        double sum = 0.0;
        for (const auto& o : outcomes_[offsets_[s] + a]) {
          sum += o.probability;
        }
        if (std::abs(sum - 1.0) > 1e-9) {
          detail::fail("TabularMdp",
                       "probabilities of state " + std::to_string(s) + " action " +
                           std::to_string(a) + " must sum to 1",
                       sum);
        }
      }
    }
  }

  /// Σ_s′ P(s′ | s, a) v(s′).
  double expectation(std::size_t s, std::size_t a, const Eigen::VectorXd& v) const {
    double e = 0.0;
    for (const auto& o : outcomes_[index(s, a)]) {
      e += o.probability * v(static_cast<Eigen::Index>(o.next_state));
    }
    return e;
  }

 private:
  std::size_t index(std::size_t s, std::size_t a) const {
    if (s >= counts_.size() || a >= counts_[s]) {
      detail::fail<std::out_of_range>("TabularMdp", "(state, action) must be in the MDP",
                                      "(" + std::to_string(s) + ", " + std::to_string(a) + ")");
    }
    return offsets_[s] + a;
  }

  std::vector<std::size_t> counts_;
  std::vector<std::size_t> offsets_;
  std::vector<std::vector<Outcome>> outcomes_;
  std::vector<double> rewards_;
};

/// @brief Named parameters of relative_value_iteration.
struct RelativeValueIterationParameters {
  double tolerance = 1e-12;              ///< stop when span(v_{n+1} − v_n) < tolerance (> 0)
  std::size_t max_iterations = 1000000;  ///< ≥ 1
  /// Aperiodicity transform P̃ = τ P + (1 − τ) I, τ ∈ (0, 1]: same gain and optimal policies,
  /// and convergence even for periodic chains (Puterman 1994, §8.5.4).
  double tau = 0.5;
  std::size_t reference_state = 0;  ///< the state whose bias is pinned to 0

  void validate() const {
    if (!(tolerance > 0.0 && std::isfinite(tolerance))) {
      detail::fail("RelativeValueIterationParameters", "tolerance must be positive", tolerance);
    }
    if (max_iterations == 0) {
      detail::fail("RelativeValueIterationParameters", "max_iterations must be at least 1",
                   max_iterations);
    }
    detail::require_unit_open_closed(tau, "RelativeValueIterationParameters", "tau");
  }
};

/// The result of relative_value_iteration.
struct RelativeValueIterationResult {
  double rho = 0.0;                 ///< the optimal average reward (gain)
  Eigen::VectorXd bias;             ///< relative values h, h(reference_state) = 0
  std::vector<std::size_t> policy;  ///< a greedy (optimal) action per state, lowest index on ties
  std::size_t iterations = 0;
  bool converged = false;
};

/// @brief Relative value iteration for a unichain (or communicating) MDP:
/// v_{n+1}(s) = max_a [r(s, a) + Σ P̃(s′|s, a) v_n(s′)] − that value at the reference state.
/// The gain is the midpoint of the bounds min/max_s (T v − v), exact to the tolerance.
/// @tparam Mdp always TabularMdp (deduced; a template so that it is compiled only where used).
template <class Mdp, class = std::enable_if_t<std::is_same_v<Mdp, TabularMdp>>>
RelativeValueIterationResult relative_value_iteration(
    const Mdp& mdp, const RelativeValueIterationParameters& params = {}) {
  params.validate();
  mdp.validate();
  const std::size_t n = mdp.num_states();
  if (params.reference_state >= n) {
    detail::fail(
        "RelativeValueIterationParameters",
        "reference_state must be below the number of states " + std::to_string(mdp.num_states()),
        params.reference_state);
  }
  const double tau = params.tau;
  // One Bellman backup of the transformed MDP at state s for action a.
  auto backup = [&](const Eigen::VectorXd& v, std::size_t s, std::size_t a) {
    return mdp.expected_reward(s, a) + tau * mdp.expectation(s, a, v) +
           (1.0 - tau) * v(static_cast<Eigen::Index>(s));
  };
  RelativeValueIterationResult res;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  Eigen::VectorXd tv(static_cast<Eigen::Index>(n));
  for (res.iterations = 1; res.iterations <= params.max_iterations; ++res.iterations) {
    for (std::size_t s = 0; s < n; ++s) {
      double best = -std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < mdp.num_actions(s); ++a) {
        best = std::max(best, backup(v, s, a));
      }
      tv(static_cast<Eigen::Index>(s)) = best;
    }
    const Eigen::VectorXd diff = tv - v;
    const double lo = diff.minCoeff();
    const double hi = diff.maxCoeff();
    res.rho = 0.5 * (lo + hi);
    v = tv.array() - tv(static_cast<Eigen::Index>(params.reference_state));
    if (hi - lo < params.tolerance) {
      res.converged = true;
      break;
    }
  }
  if (res.iterations > params.max_iterations) {
    res.iterations = params.max_iterations;
  }
  res.bias = tau * v;  // the transform scales the bias by 1/τ
  res.policy.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    std::size_t best_a = 0;
    double best = backup(v, s, 0);
    for (std::size_t a = 1; a < mdp.num_actions(s); ++a) {
      const double q = backup(v, s, a);
      // A relative margin, so that floating-point noise does not break ties arbitrarily.
      if (q > best + 1e-12 * (1.0 + std::abs(best))) {
        best = q;
        best_a = a;
      }
    }
    res.policy[s] = best_a;
  }
  return res;
}

/// @brief The exact long-run average reward of a deterministic policy with a single recurrent
/// class: Σ_s π(s) r(s, policy(s)), π the stationary distribution (solved with full-pivot LU).
/// Throws std::invalid_argument for a policy of the wrong size or an invalid action, and
/// std::domain_error when the stationary distribution is not unique (several recurrent classes).
/// @tparam Mdp always TabularMdp (deduced): a template only so that the LU solver is compiled
/// where this function is used, not in every file that includes the header.
template <class Mdp, class = std::enable_if_t<std::is_same_v<Mdp, TabularMdp>>>
double average_reward(const Mdp& mdp, const std::vector<std::size_t>& policy) {
  mdp.validate();
  const std::size_t n = mdp.num_states();
  if (policy.size() != n) {
    detail::fail("average_reward",
                 "the policy must have one action per state, " + std::to_string(n), policy.size());
  }
  const auto N = static_cast<Eigen::Index>(n);
  // A = Pᵀ − I with its last row replaced by ones; A π = e_last.
  Eigen::MatrixXd a = -Eigen::MatrixXd::Identity(N, N);
  Eigen::VectorXd r(N);
  for (std::size_t s = 0; s < n; ++s) {
    if (policy[s] >= mdp.num_actions(s)) {
      detail::fail("average_reward",
                   "the policy's action of state " + std::to_string(s) + " must be below " +
                       std::to_string(mdp.num_actions(s)),
                   policy[s]);
    }
    r(static_cast<Eigen::Index>(s)) = mdp.expected_reward(s, policy[s]);
    for (const auto& o : mdp.outcomes(s, policy[s])) {
      a(static_cast<Eigen::Index>(o.next_state), static_cast<Eigen::Index>(s)) += o.probability;
    }
  }
  a.row(N - 1).setOnes();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(N);
  b(N - 1) = 1.0;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  lu.setThreshold(1e-10);
  if (lu.rank() < N) {
    detail::fail<std::domain_error>("average_reward",
                                    "the policy's chain must have one recurrent class");
  }
  const Eigen::VectorXd pi = lu.solve(b);
  return pi.dot(r);
}

}  // namespace proxemics::learning
