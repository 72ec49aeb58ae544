#pragma once
/// @file
/// @brief The lattice of membership means the learners move on: μ_Fam, μ_Acq, μ_Str each on
/// 0, step, …, 1 (the paper's grid of 0.1, Sec. 3.2.2; docs/model.md, "Learning"). One definition
/// of the grid, and of the rule a grid step obeys, for the personal memory (ApproachGeometry), the
/// experiment (MeansGrid) and the files that carry a step.

#include <proxemics/learning/grid_space.hpp>
#include <proxemics/social/relationship_model.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::personal {

/// @brief Three axes of size() values from 0 by `step`; a grid point (indices) is a means state.
///
/// The strictly increasing states (μ_Fam < μ_Acq < μ_Str, the only ones a learner proposes) are
/// also numbered densely, 0 … valid_states() − 1 (valid_index / valid_state), so that a table
/// over them holds 165 entries at a step of 0.1 instead of 1,331.
struct MeansLattice {
  double step = 0.1;  ///< grid step on [0, 1]; see validate()

  /// The fewest and the most steps 1/step may give: at most 51 values per mean, so no file can
  /// make more than 51³ = 132,651 states (C(51, 3) = 20,825 strictly increasing).
  static constexpr std::size_t min_steps = 2;
  static constexpr std::size_t max_steps = 50;
  static constexpr double min_step = 1.0 / static_cast<double>(max_steps);  ///< 0.02
  static constexpr double max_step = 1.0 / static_cast<double>(min_steps);  ///< 0.5
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  /// @brief The one rule of a grid step: finite, and 1/step an integer (within a relative 1e-9)
  /// in [min_steps, max_steps].
  static bool valid_step(double step) {
    if (!(std::isfinite(step) && step > 0.0)) return false;
    const double k = 1.0 / step;
    return k >= static_cast<double>(min_steps) - 1e-9 &&
           k <= static_cast<double>(max_steps) + 1e-9 && std::abs(k - std::round(k)) < 1e-9 * k;
  }
  /// @throws std::invalid_argument naming `who` (e.g. "means.grid_step") unless valid_step(step).
  void validate(const std::string& who = "grid_step") const {
    if (!valid_step(step))
      throw std::invalid_argument(who + " must divide 1 into an integer number of steps between " +
                                  std::to_string(min_steps) + " and " + std::to_string(max_steps) +
                                  " (a step in [0.02, 0.5], e.g. 0.1), got " +
                                  std::to_string(step));
  }

  /// Values per mean (11 for a step of 0.1).
  std::size_t size() const { return static_cast<std::size_t>(std::lround(1.0 / step)) + 1; }
  /// The state space of the three means.
  learning::GridSpace space() const {
    return learning::GridSpace::uniform(3, learning::GridAxis{0.0, step, size()});
  }
  /// The value of grid index i: step · i.
  double value_of(std::size_t index) const { return step * static_cast<double>(index); }
  /// The means at grid indices `p` (three indices).
  social::RelationshipMeans<double> means_of(const learning::GridPoint& p) const {
    return {value_of(p.at(0)), value_of(p.at(1)), value_of(p.at(2))};
  }
  /// @brief The grid indices of flat state `flat` < n³ of a grid of `n` values per mean (space()'s
  /// order: familiar the fastest), without building the space.
  static std::array<std::size_t, 3> indices_of(std::size_t flat, std::size_t n) {
    return {flat % n, (flat / n) % n, flat / (n * n)};
  }
  /// @brief The means of flat state `s` of space(). @throws std::out_of_range for a state past
  /// the grid.
  social::RelationshipMeans<double> means_of_state(std::size_t s) const {
    const std::size_t n = size();
    if (s >= n * n * n)
      throw std::out_of_range("proxemics::personal::MeansLattice: state must be below " +
                              std::to_string(n * n * n) + ", got " + std::to_string(s));
    const std::array<std::size_t, 3> i = indices_of(s, n);
    return {value_of(i[0]), value_of(i[1]), value_of(i[2])};
  }
  /// @brief The grid index of a value in [0, 1] that lies on the grid (within 1e-9 of step · i),
  /// npos otherwise: the one test of "on the grid".
  std::size_t index_of(double v) const {
    if (!(std::isfinite(v) && v >= 0.0 && v <= 1.0)) return npos;
    const double k = std::round(v / step);
    if (!(k < static_cast<double>(size())) || std::abs(v - step * k) >= 1e-9) return npos;
    return static_cast<std::size_t>(k);
  }

  /// Number of strictly increasing states: C(size(), 3) (165 for a step of 0.1).
  std::size_t valid_states() const {
    const std::size_t n = size();
    return n < 3 ? 0 : n * (n - 1) * (n - 2) / 6;
  }
  /// @brief The dense number of a flat state whose means are strictly increasing (the
  /// combinatorial number system: C(a, 1) + C(b, 2) + C(c, 3) for indices a < b < c), npos for any
  /// other flat state. Numbers grow with the flat state of the same c, b; a bijection onto
  /// [0, valid_states()).
  std::size_t valid_index(std::size_t flat) const { return valid_index(flat, size()); }
  /// valid_index on a grid of `n` values per mean (size()), for callers that keep n.
  static std::size_t valid_index(std::size_t flat, std::size_t n) {
    if (flat >= n * n * n) return npos;
    const auto [a, b, c] = indices_of(flat, n);
    if (!(a < b && b < c)) return npos;
    return a + b * (b - 1) / 2 + c * (c - 1) * (c - 2) / 6;
  }
  /// @brief The strictly increasing states in ascending flat order (the k-th has valid_index k):
  /// their three indices (a < b < c) and their flat states a + n (b + n c). Built once per grid
  /// size, on first use (safely from several threads), and kept.
  struct IncreasingStates {
    std::vector<std::array<std::size_t, 3>> index;
    std::vector<std::size_t> flat;
  };
  const IncreasingStates& increasing_states() const {
    constexpr std::size_t sizes = max_steps + 2;
    static std::array<std::once_flag, sizes> once;
    static std::array<IncreasingStates, sizes> tables;
    const std::size_t n = size();
    if (n >= sizes)
      throw std::out_of_range("proxemics::personal::MeansLattice: " + std::to_string(n) +
                              " values per mean (a step below " + std::to_string(min_step) + ")");
    std::call_once(once[n], [n] {
      IncreasingStates& t = tables[n];
      for (std::size_t c = 2; c < n; ++c)
        for (std::size_t b = 1; b < c; ++b)
          for (std::size_t a = 0; a < b; ++a) {
            t.index.push_back({a, b, c});
            t.flat.push_back(a + n * (b + n * c));
          }
    });
    return tables[n];
  }
  /// @brief The flat state of dense number `index` (< valid_states()): the inverse of
  /// valid_index.
  std::size_t valid_state(std::size_t index) const {
    if (index >= valid_states())
      throw std::out_of_range("proxemics::personal::MeansLattice: state number " +
                              std::to_string(index) + " is not below " +
                              std::to_string(valid_states()));
    std::size_t c = 2;
    while ((c + 1) * c * (c - 1) / 6 <= index) ++c;
    index -= c * (c - 1) * (c - 2) / 6;
    std::size_t b = 1;
    while ((b + 1) * b / 2 <= index) ++b;
    const std::size_t a = index - b * (b - 1) / 2;
    const std::size_t n = size();
    return a + n * (b + n * c);
  }
};

}  // namespace proxemics::personal
