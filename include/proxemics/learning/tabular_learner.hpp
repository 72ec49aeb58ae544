#pragma once
/// @file
/// @brief What the tabular learners (QLearner, RLearner) share: the Q table, the validated
/// parameters, their constructors and the step check.

#include <proxemics/learning/detail/validate.hpp>
#include <proxemics/learning/q_table.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::learning {

namespace detail {

/// Throws unless (s, a) and s′ are in the table and r is finite.
template <class Scalar>
void check_step(const QTable<Scalar>& q, std::size_t s, std::size_t a, Scalar r, std::size_t s_next,
                const char* who) {
  q.check(s, a);
  if (s_next >= q.num_states()) {
    fail<std::out_of_range>(who, "next state must be below " + std::to_string(q.num_states()),
                            s_next);
  }
  require_finite(r, who, "reward");
}

}  // namespace detail

/// @brief The Q table and the parameters of a tabular learner, with the three constructors the
/// learners inherit (`using TabularLearner::TabularLearner`). The learner adds step().
/// @tparam Scalar float or double.
/// @tparam Parameters the learner's parameters: `initial_q` and `validate()` (which throws
/// std::invalid_argument naming the first bad parameter; the constructors call it).
template <class Scalar, class Parameters>
class TabularLearner {
 public:
  /// A learner over `states` × `actions`, Q filled with `params.initial_q`.
  TabularLearner(std::size_t states, std::size_t actions, const Parameters& params = Parameters{})
      : TabularLearner(QTable<Scalar>(states, actions, checked(params).initial_q), params) {}
  /// A learner whose state s has `actions_per_state[s]` actions.
  TabularLearner(std::vector<std::size_t> actions_per_state, const Parameters& params)
      : TabularLearner(QTable<Scalar>(std::move(actions_per_state), checked(params).initial_q),
                       params) {}
  /// A learner starting from the table `initial` (params.initial_q is not used).
  TabularLearner(QTable<Scalar> initial, const Parameters& params)
      : q_(std::move(initial)), params_(checked(params)) {}

  const QTable<Scalar>& q() const noexcept { return q_; }
  QTable<Scalar>& q() noexcept { return q_; }
  const Parameters& parameters() const noexcept { return params_; }

 protected:
  static const Parameters& checked(const Parameters& p) {
    p.validate();
    return p;
  }

  QTable<Scalar> q_;
  Parameters params_;
};

}  // namespace proxemics::learning
