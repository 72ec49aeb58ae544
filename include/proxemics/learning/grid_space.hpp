#pragma once
/// @file
/// @brief A grid state space (k discretized parameters, stored as integer indices) and action sets
/// over it: joint moves (3^k actions) and one-parameter-at-a-time moves (2k + 1 actions).

#include <proxemics/learning/detail/validate.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::learning {

/// @brief One discretized parameter: the values lower + i · step for i = 0 … count − 1.
/// Values are computed from the integer index, never accumulated.
struct GridAxis {
  double lower = 0.0;      ///< value at index 0 (finite)
  double step = 0.1;       ///< spacing (finite, > 0)
  std::size_t count = 11;  ///< number of values (≥ 1)

  /// lower + i · step. @pre i < count
  double value(std::size_t i) const noexcept { return lower + static_cast<double>(i) * step; }

  /// The index whose value is nearest to v; throws std::invalid_argument when v lies more than
  /// half a step outside the axis or is not finite.
  std::size_t index_of(double v) const {
    const double x = (v - lower) / step;
    if (!std::isfinite(x) || x < -0.5 || x > static_cast<double>(count - 1) + 0.5) {
      detail::fail("GridAxis", "the value must lie on the grid (within half a step)", v);
    }
    const double r = std::round(x);
    return r <= 0.0 ? 0 : std::min(count - 1, static_cast<std::size_t>(r));
  }
};

/// A point of a grid state space: one index per parameter.
using GridPoint = std::vector<std::size_t>;

/// @brief The product of k axes, with a flat state index: flat = Σ_i index_i · stride_i, where the
/// first parameter varies fastest (stride_0 = 1, stride_i = stride_{i−1} · count_{i−1}).
class GridSpace {
 public:
  /// @param axes one per parameter (k ≥ 1, each valid, product of counts representable)
  explicit GridSpace(std::vector<GridAxis> axes) : axes_(std::move(axes)) {
    if (axes_.empty()) {
      detail::fail("GridSpace", "axes must not be empty");
    }
    strides_.resize(axes_.size());
    std::size_t n = 1;
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      const GridAxis& ax = axes_[i];
      const std::string which = "axis " + std::to_string(i);
      if (ax.count == 0) {
        detail::fail("GridSpace", which + " count must be at least 1", ax.count);
      }
      if (!std::isfinite(ax.lower)) {
        detail::fail("GridSpace", which + " lower must be finite", ax.lower);
      }
      if (!(std::isfinite(ax.step) && ax.step > 0.0)) {
        detail::fail("GridSpace", which + " step must be finite and positive", ax.step);
      }
      if (n > std::numeric_limits<std::size_t>::max() / ax.count) {
        detail::fail("GridSpace", "the number of states must fit in std::size_t");
      }
      strides_[i] = n;
      n *= ax.count;
    }
    states_ = n;
  }

  /// k identical axes.
  static GridSpace uniform(std::size_t k, const GridAxis& axis) {
    return GridSpace(std::vector<GridAxis>(k, axis));
  }

  std::size_t dimensions() const noexcept { return axes_.size(); }
  std::size_t num_states() const noexcept { return states_; }
  const GridAxis& axis(std::size_t i) const { return axes_.at(i); }

  /// The flat index of a point; throws std::out_of_range for a wrong size or an index off the grid.
  std::size_t encode(const GridPoint& p) const {
    if (p.size() != axes_.size()) {
      detail::fail<std::out_of_range>(
          "GridSpace", "a point must have " + std::to_string(axes_.size()) + " indices", p.size());
    }
    std::size_t flat = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p[i] >= axes_[i].count) {
        detail::fail<std::out_of_range>("GridSpace",
                                        "index of axis " + std::to_string(i) + " must be below " +
                                            std::to_string(axes_[i].count),
                                        p[i]);
      }
      flat += p[i] * strides_[i];
    }
    return flat;
  }

  /// The point of a flat index; throws std::out_of_range for flat ≥ num_states().
  GridPoint decode(std::size_t flat) const {
    check_state(flat);
    GridPoint p(axes_.size());
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      p[i] = flat % axes_[i].count;
      flat /= axes_[i].count;
    }
    return p;
  }

  /// The index of parameter i at a flat state (no full decode).
  std::size_t index(std::size_t flat, std::size_t i) const {
    check_state(flat);
    return (flat / strides_.at(i)) % axes_[i].count;
  }

  /// The parameter values of a point.
  std::vector<double> values(const GridPoint& p) const {
    encode(p);  // validates
    std::vector<double> v(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      v[i] = axes_[i].value(p[i]);
    }
    return v;
  }

  /// The point nearest to the given values (see GridAxis::index_of).
  GridPoint point_of(const std::vector<double>& values) const {
    if (values.size() != axes_.size()) {
      detail::fail("GridSpace", "expected " + std::to_string(axes_.size()) + " values",
                   values.size());
    }
    GridPoint p(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      p[i] = axes_[i].index_of(values[i]);
    }
    return p;
  }

  void check_state(std::size_t flat) const {
    if (flat >= states_) {
      detail::fail<std::out_of_range>("GridSpace", "state must be below " + std::to_string(states_),
                                      flat);
    }
  }

 private:
  std::vector<GridAxis> axes_;
  std::vector<std::size_t> strides_;
  std::size_t states_ = 0;
};

/// A move of one parameter: the action of a single-parameter learner (3 actions).
enum class Move : std::uint8_t { stay = 0, up = 1, down = 2 };

/// A predicate on grid points; moves whose result violates it are no-ops.
using GridConstraint = std::function<bool(const GridPoint&)>;

/// How a constraint acts on a joint move.
enum class ConstraintMode {
  whole_move,    ///< if the moved point violates the constraint, nothing moves
  per_parameter  ///< parameters move in order 0 … k − 1; each one that would violate stays
};

namespace detail {
/// Moves index i one step, clamped: an off-grid move stays.
inline std::size_t moved(std::size_t i, Move m, std::size_t count) noexcept {
  if (m == Move::up) {
    return i + 1 < count ? i + 1 : i;
  }
  if (m == Move::down) {
    return i > 0 ? i - 1 : i;
  }
  return i;
}
}  // namespace detail

/// @brief Joint moves: every parameter stays, steps up or steps down at once — 3^k actions.
///
/// Action a encodes one Move per parameter in base 3, parameter 0 least significant:
/// a = Σ_i m_i · 3^i with stay = 0, up = 1, down = 2 (so action 0 is "all stay").
/// A component that would leave the grid stays (clamping); an optional constraint turns
/// violating moves into no-ops (see ConstraintMode). The k = 1 case is the 3-action set of one
/// single-parameter learner; k such learners choosing m_i each form the factored learner, whose
/// joint action is compose({m_0, …, m_{k−1}}).
class JointMoves {
 public:
  explicit JointMoves(GridSpace space, GridConstraint constraint = {},
                      ConstraintMode mode = ConstraintMode::whole_move)
      : space_(std::move(space)), constraint_(std::move(constraint)), mode_(mode) {
    actions_ = 1;
    for (std::size_t i = 0; i < space_.dimensions(); ++i) {
      if (actions_ > std::numeric_limits<std::size_t>::max() / 3) {
        detail::fail("JointMoves", "3^parameters actions must fit in std::size_t",
                     space_.dimensions());
      }
      actions_ *= 3;
    }
  }

  std::size_t num_actions() const noexcept { return actions_; }
  const GridSpace& space() const noexcept { return space_; }

  /// The per-parameter moves of a joint action; throws std::out_of_range for a ≥ num_actions().
  std::vector<Move> decompose(std::size_t a) const {
    check_action(a);
    std::vector<Move> m(space_.dimensions());
    for (auto& mi : m) {
      mi = static_cast<Move>(a % 3);
      a /= 3;
    }
    return m;
  }

  /// The joint action of per-parameter moves (one per parameter).
  std::size_t compose(const std::vector<Move>& moves) const {
    if (moves.size() != space_.dimensions()) {
      detail::fail("JointMoves", "expected " + std::to_string(space_.dimensions()) + " moves",
                   moves.size());
    }
    std::size_t a = 0;
    for (std::size_t i = moves.size(); i-- > 0;) {
      a = a * 3 + static_cast<std::size_t>(moves[i]);
    }
    return a;
  }

  /// The point reached from `p` by per-parameter moves.
  GridPoint apply(const GridPoint& p, const std::vector<Move>& moves) const {
    space_.encode(p);  // validates p
    if (moves.size() != p.size()) {
      detail::fail("JointMoves", "expected " + std::to_string(p.size()) + " moves", moves.size());
    }
    GridPoint q = p;
    if (mode_ == ConstraintMode::per_parameter && constraint_) {
      for (std::size_t i = 0; i < q.size(); ++i) {
        const std::size_t old = q[i];
        q[i] = detail::moved(old, moves[i], space_.axis(i).count);
        if (q[i] != old && !constraint_(q)) {
          q[i] = old;
        }
      }
      return q;
    }
    for (std::size_t i = 0; i < q.size(); ++i) {
      q[i] = detail::moved(q[i], moves[i], space_.axis(i).count);
    }
    if (constraint_ && q != p && !constraint_(q)) {
      return p;
    }
    return q;
  }

  /// The flat state reached from flat state s by joint action a.
  std::size_t apply(std::size_t s, std::size_t a) const {
    return space_.encode(apply(space_.decode(s), decompose(a)));
  }

  void check_action(std::size_t a) const {
    if (a >= actions_) {
      detail::fail<std::out_of_range>("JointMoves",
                                      "action must be below " + std::to_string(actions_), a);
    }
  }

 private:
  GridSpace space_;
  GridConstraint constraint_;
  ConstraintMode mode_;
  std::size_t actions_ = 1;
};

/// @brief One parameter at a time: 2k + 1 actions — 0 = stay, 2i + 1 = parameter i up,
/// 2i + 2 = parameter i down. Clamped at the edges; a move that violates the constraint is a no-op.
class SingleParameterMoves {
 public:
  explicit SingleParameterMoves(GridSpace space, GridConstraint constraint = {})
      : space_(std::move(space)), constraint_(std::move(constraint)) {}

  std::size_t num_actions() const noexcept { return 2 * space_.dimensions() + 1; }
  const GridSpace& space() const noexcept { return space_; }

  /// The parameter an action moves and how (action 0: parameter 0, Move::stay).
  std::pair<std::size_t, Move> decompose(std::size_t a) const {
    check_action(a);
    if (a == 0) {
      return {0, Move::stay};
    }
    return {(a - 1) / 2, (a - 1) % 2 == 0 ? Move::up : Move::down};
  }

  /// The point reached from p by action a.
  GridPoint apply(const GridPoint& p, std::size_t a) const {
    space_.encode(p);  // validates p
    const auto [i, m] = decompose(a);
    GridPoint q = p;
    q[i] = detail::moved(q[i], m, space_.axis(i).count);
    if (constraint_ && q != p && !constraint_(q)) {
      return p;
    }
    return q;
  }

  /// The flat state reached from flat state s by action a.
  std::size_t apply(std::size_t s, std::size_t a) const {
    return space_.encode(apply(space_.decode(s), a));
  }

  void check_action(std::size_t a) const {
    if (a >= num_actions()) {
      detail::fail<std::out_of_range>("SingleParameterMoves",
                                      "action must be below " + std::to_string(num_actions()), a);
    }
  }

 private:
  GridSpace space_;
  GridConstraint constraint_;
};

/// @brief The constraint "indices are non-decreasing": p_0 ≤ p_1 ≤ … (e.g. μ_Fam ≤ μ_Acq ≤ μ_Str
/// on a shared axis).
inline bool non_decreasing(const GridPoint& p) noexcept {
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i] < p[i - 1]) {
      return false;
    }
  }
  return true;
}

/// True if p[0] < p[1] < … (strictly increasing indices).
inline bool increasing(const GridPoint& p) noexcept {
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i] <= p[i - 1]) {
      return false;
    }
  }
  return true;
}

}  // namespace proxemics::learning
