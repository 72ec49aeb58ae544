#pragma once
/// @file
/// @brief The learners over the three relationship membership means (μ_Fam, μ_Acq, μ_Str), built
/// from the R-learner, policies and grid spaces of proxemics/learning.
///
/// A learner is constructed from parameters alone and is told nothing but rewards: `propose`
/// picks the next means, `learn(reward)` learns from the reward those means earned. It never sees
/// a scenario, a field or a map (tests check this at compile time).

#include <proxemics/experiment/protocol.hpp>
#include <proxemics/learning/grid_space.hpp>
#include <proxemics/learning/policies.hpp>
#include <proxemics/learning/r_learning.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::experiment {

namespace detail {
inline learning::GridConstraint means_constraint(bool order, bool strict) {
  if (!order) return {};
  if (strict) return [](const learning::GridPoint& p) { return learning::increasing(p); };
  return [](const learning::GridPoint& p) { return learning::non_decreasing(p); };
}
}  // namespace detail

/// @brief The default learner (docs/model.md, Experiment protocol): one R-learner per membership
/// mean (each over that mean's grid values × {stay, +step, −step}), all three learning from the
/// same reward; ε_t decays; moves breaking μ_Fam < μ_Acq < μ_Str (or ≤, see LearningParameters) are
/// no-ops (parameter by parameter); greedy ties stay (or are broken at random).
class FactoredMeansLearner {
 public:
  /// @param means the grid and the initial means
  /// @param p learning parameters (validated)
  /// @param rho0 the initial average-reward estimate (the reward of the initial means)
  FactoredMeansLearner(const MeansGrid& means, const LearningParameters& p, double rho0)
      : moves_(means.space(), detail::means_constraint(p.order_constraint, p.strict_order),
               learning::ConstraintMode::per_parameter),
        state_(means.initial_index()),
        schedule_(learning::EpsilonSchedule::exponential(p.epsilon_start, p.epsilon_decay,
                                                         p.epsilon_min)),
        ties_stay_(p.ties_stay) {
    p.validate();
    learning::RLearningParameters<double> rp;
    rp.alpha = p.alpha;
    rp.beta = p.beta;
    rp.rho0 = rho0;
    const auto count = static_cast<std::size_t>(means.grid_size());
    for (auto& l : learners_) l = learning::RLearner<double>(count, 3, rp);
  }

  /// The current means.
  const MeansIndex& state() const noexcept { return state_; }

  /// @brief Chooses a move of every mean (ε-greedy, one shared ε schedule) and returns the means
  /// they lead to. Call `learn` with the reward of the returned means before proposing again.
  template <class Rng>
  MeansIndex propose(Rng& rng) {
    const double eps = schedule_.at(t_++);
    std::vector<learning::Move> m(3);
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& q = learners_[k].q();
      std::size_t a;
      if (eps > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng) < eps)
        a = std::uniform_int_distribution<std::size_t>(0, 2)(rng);
      else if (ties_stay_)
        a = q.first_greedy_action(state_[k]);  // the lowest action is stay: ties stay
      else
        a = greedy_.select(q, state_[k], rng);
      actions_[k] = a;
      m[k] = static_cast<learning::Move>(a);
    }
    next_ = moves_.apply(state_, m);
    return next_;
  }

  /// @brief Learns from the reward of the means `propose` returned, and moves there.
  /// @throws std::logic_error without a proposal to learn about (propose first).
  void learn(double reward) {
    require_proposal("learn");
    for (std::size_t k = 0; k < 3; ++k) learners_[k].step(state_[k], actions_[k], reward, next_[k]);
    state_ = next_;
    next_.clear();
  }

  /// @brief Moves to the proposed means without learning (the fixed model never calls this).
  void follow() {
    require_proposal("follow");
    state_ = next_;
    next_.clear();
  }

  /// @brief The greedy fixed point from the current means: follow greedy moves (ties → stay) until
  /// every learner prefers to stay, at most `max_steps` steps.
  MeansIndex greedy_state(std::size_t max_steps = 64) const {
    MeansIndex s = state_;
    for (std::size_t t = 0; t < max_steps; ++t) {
      std::vector<learning::Move> m(3);
      for (std::size_t k = 0; k < 3; ++k)
        m[k] = static_cast<learning::Move>(learners_[k].q().first_greedy_action(s[k]));
      const MeansIndex n = moves_.apply(s, m);
      if (n == s) break;
      s = n;
    }
    return s;
  }

  double rho(std::size_t k) const { return learners_.at(k).rho(); }

 private:
  void require_proposal(const char* what) const {
    if (next_.size() != 3)
      throw std::logic_error(std::string("proxemics::experiment::FactoredMeansLearner: ") + what +
                             " without a pending proposal (call propose first)");
  }

 public:
  /// Sets every learner's average-reward estimate.
  void set_rho(double rho) {
    for (auto& l : learners_) l.set_rho(rho);
  }

 private:
  learning::JointMoves moves_;
  std::array<learning::RLearner<double>, 3> learners_{{learning::RLearner<double>(1, 1),
                                                       learning::RLearner<double>(1, 1),
                                                       learning::RLearner<double>(1, 1)}};
  MeansIndex state_;
  MeansIndex next_;
  std::array<std::size_t, 3> actions_{{0, 0, 0}};
  learning::EpsilonSchedule schedule_;
  bool ties_stay_ = true;
  std::uint64_t t_ = 0;
  learning::GreedyPolicy greedy_;
};

/// @brief The paper-literal learner (Sec. 3.2.2 read literally): one R-learner over all 11³ means ×
/// 27 joint actions, constant ε, zero initial values, off-grid moves clamp, no order constraint.
class JointMeansLearner {
 public:
  JointMeansLearner(const MeansGrid& means, const LiteralLearningParameters& p, double rho0 = 0.0)
      : moves_(means.space()),
        learner_(moves_.space().num_states(), moves_.num_actions(), parameters(p, rho0)),
        state_(moves_.space().encode(means.initial_index())),
        policy_(p.epsilon) {}

  MeansIndex state() const { return moves_.space().decode(state_); }

  template <class Rng>
  MeansIndex propose(Rng& rng) {
    action_ = policy_.select(learner_.q(), state_, rng);
    next_ = moves_.apply(state_, action_);
    pending_ = true;
    return moves_.space().decode(next_);
  }

  /// @throws std::logic_error without a proposal to learn about (propose first).
  void learn(double reward) {
    require_proposal("learn");
    learner_.step(state_, action_, reward, next_);
    state_ = next_;
    pending_ = false;
  }

  void follow() {
    require_proposal("follow");
    state_ = next_;
    pending_ = false;
  }

  double rho() const { return learner_.rho(); }
  void set_rho(double rho) { learner_.set_rho(rho); }

  MeansIndex greedy_state(std::size_t max_steps = 64) const {
    std::size_t s = state_;
    for (std::size_t t = 0; t < max_steps; ++t) {
      const auto& q = learner_.q();
      const std::size_t a = q.first_greedy_action(s);  // action 0 is "all stay": ties stay
      const std::size_t n = moves_.apply(s, a);
      if (n == s) break;
      s = n;
    }
    return moves_.space().decode(s);
  }

 private:
  static learning::RLearningParameters<double> parameters(const LiteralLearningParameters& p,
                                                          double rho0) {
    p.validate();
    learning::RLearningParameters<double> rp;
    rp.alpha = p.alpha;
    rp.beta = p.beta;
    rp.rho0 = rho0;
    return rp;
  }

  learning::JointMoves moves_;
  learning::RLearner<double> learner_;
  std::size_t state_;
  std::size_t next_ = 0;
  std::size_t action_ = 0;
  learning::EpsilonGreedyPolicy policy_;
  bool pending_ = false;

  void require_proposal(const char* what) const {
    if (!pending_)
      throw std::logic_error(std::string("proxemics::experiment::JointMeansLearner: ") + what +
                             " without a pending proposal (call propose first)");
  }
};

}  // namespace proxemics::experiment
