#pragma once
/// @file
/// @brief A flat table of action values Q(s, a), states × actions, with per-state action counts.

#include <proxemics/learning/detail/validate.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::learning {

/// @brief Action values Q(s, a) in a dense row-major Eigen matrix (one row per state).
///
/// Action sets may vary by state: state s has the actions 0 … num_actions(s) − 1, and the entries
/// beyond them are never read. Every state has at least one action.
/// A value type: copyable; const members are safe for concurrent readers.
/// @tparam Scalar the value type (float or double).
template <class Scalar = double>
class QTable {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// @brief A table where every state has the same `actions` actions.
  /// @param states number of states (≥ 1)
  /// @param actions number of actions per state (≥ 1)
  /// @param initial the initial value of every entry (finite)
  QTable(std::size_t states, std::size_t actions, Scalar initial = Scalar(0))
      : QTable(std::vector<std::size_t>(states, actions), initial) {}

  /// @brief A table whose state s has `actions_per_state[s]` actions.
  /// @param actions_per_state one count per state, each ≥ 1
  /// @param initial the initial value of every entry (finite)
  explicit QTable(std::vector<std::size_t> actions_per_state, Scalar initial = Scalar(0))
      : counts_(std::move(actions_per_state)) {
    if (counts_.empty()) {
      detail::fail("QTable", "states must be at least 1", counts_.size());
    }
    for (std::size_t s = 0; s < counts_.size(); ++s) {
      if (counts_[s] == 0) {
        detail::fail("QTable", "actions of state " + std::to_string(s) + " must be at least 1",
                     counts_[s]);
      }
    }
    detail::require_finite(initial, "QTable", "initial");
    const std::size_t width = *std::max_element(counts_.begin(), counts_.end());
    values_ = Matrix::Constant(static_cast<Eigen::Index>(counts_.size()),
                               static_cast<Eigen::Index>(width), initial);
  }

  /// Number of states.
  std::size_t num_states() const noexcept { return counts_.size(); }
  /// The largest number of actions of any state (the matrix width).
  std::size_t num_actions() const noexcept { return static_cast<std::size_t>(values_.cols()); }
  /// Number of actions of state `s`. @pre s < num_states()
  std::size_t num_actions(std::size_t s) const noexcept { return counts_[s]; }

  /// Q(s, a), unchecked. @pre s < num_states(), a < num_actions(s)
  Scalar operator()(std::size_t s, std::size_t a) const noexcept {
    return values_(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a));
  }
  /// Q(s, a), unchecked. @pre s < num_states(), a < num_actions(s)
  Scalar& operator()(std::size_t s, std::size_t a) noexcept {
    return values_(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a));
  }
  /// Q(s, a); throws std::out_of_range for a state or action outside the table.
  Scalar at(std::size_t s, std::size_t a) const {
    check(s, a);
    return (*this)(s, a);
  }
  /// Q(s, a); throws std::out_of_range for a state or action outside the table.
  Scalar& at(std::size_t s, std::size_t a) {
    check(s, a);
    return (*this)(s, a);
  }

  /// max over the actions of s of Q(s, a). @pre s < num_states()
  Scalar max_value(std::size_t s) const noexcept { return (*this)(s, first_greedy_action(s)); }

  /// The lowest-numbered action of s with the largest value (deterministic greedy choice).
  /// A plain loop: action sets are small, and Eigen's vectorized reduction over a row segment
  /// trips GCC 12's -Wmaybe-uninitialized under -march=native.
  std::size_t first_greedy_action(std::size_t s) const noexcept {
    const Scalar* row = values_.data() + static_cast<Eigen::Index>(s) * values_.cols();
    std::size_t best = 0;
    for (std::size_t a = 1; a < counts_[s]; ++a) {
      if (row[a] > row[best]) {
        best = a;
      }
    }
    return best;
  }

  /// True when Q(s, a) equals max Q(s, ·) (exact comparison: ties are all greedy).
  bool is_greedy(std::size_t s, std::size_t a) const noexcept {
    return (*this)(s, a) == max_value(s);
  }

  /// Throws std::out_of_range unless s is a state and a one of its actions.
  void check(std::size_t s, std::size_t a) const {
    if (s >= counts_.size()) {
      detail::fail<std::out_of_range>("QTable",
                                      "state must be below " + std::to_string(counts_.size()), s);
    }
    if (a >= counts_[s]) {
      detail::fail<std::out_of_range>(
          "QTable",
          "action of state " + std::to_string(s) + " must be below " + std::to_string(counts_[s]),
          a);
    }
  }

  /// Sets every entry to `value`.
  void fill(Scalar value) { values_.setConstant(value); }

  /// The raw matrix (entries beyond a state's action count are unused).
  const Matrix& values() const noexcept { return values_; }
  /// The per-state action counts.
  const std::vector<std::size_t>& action_counts() const noexcept { return counts_; }

 private:
  std::vector<std::size_t> counts_;
  Matrix values_;
};

}  // namespace proxemics::learning
