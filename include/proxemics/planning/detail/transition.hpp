#pragma once
/// @file
/// @brief The transition test, temperature adaptation, cost normalization and minimum-expansion
/// control of T-RRT (one instance per tree), and the tree itself.

#include <proxemics/planning/detail/kd_tree.hpp>
#include <proxemics/planning/trrt_settings.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

namespace proxemics::planning::detail {

/// @brief The positive part of a cost change from `ci` to `cj`: what a move climbs.
inline double climb(double ci, double cj) noexcept { return std::max(0.0, cj - ci); }

/// @brief The motion cost of mechanical work for a move from cost `ci` to `cj` over a distance
/// `d`, climb + ε·d (Devaurs et al. 2013; OMPL's MechanicalWorkOptimizationObjective): what the
/// devaurs test compares with the temperature and what the parent choice sums along a branch.
inline double motion_work(double ci, double cj, double d, double length_weight) noexcept {
  return climb(ci, cj) + length_weight * d;
}

/// @brief The state of the transition test of one tree (docs/model.md, Planner).
class TransitionControl {
 public:
  /// @param s the settings.
  /// @param box_extent the diagonal of the sampling box (for the default frontier threshold).
  TransitionControl(const TrrtSettings& s, double box_extent)
      : settings_(s),
        temperature_(s.transition == TransitionTest::devaurs ? s.initial_temperature_devaurs
                                                             : s.initial_temperature),
        frontier_threshold_(default_frontier_threshold(s, box_extent)),
        temp_change_multiplier_(std::exp(s.temp_change_factor)) {}

  /// @brief The frontier threshold in force: the setting, or when it is 0 the variant's own
  /// default — δ for the jaillet test (Jaillet et al. 2010), 1% of the box diagonal for the
  /// devaurs test (OMPL's TRRT::setup()).
  static double default_frontier_threshold(const TrrtSettings& s, double box_extent) noexcept {
    if (s.frontier_threshold > 0.0) return s.frontier_threshold;
    return s.transition == TransitionTest::devaurs ? 0.01 * box_extent : s.step;
  }
  double frontier_threshold() const noexcept { return frontier_threshold_; }

  /// @brief Records the cost of an evaluated state (query states included): updates K.
  void observe_cost(double c) {
    ++cost_count_;
    cost_sum_ += std::abs(c);
  }

  /// @brief Records the cost of a node added to the tree (the root first): updates the cost
  /// range of the devaurs test, which OMPL's TRRT takes over the tree's nodes only — from the
  /// cheapest to the costliest node (its bestCost_ and worstCost_) — not over every evaluated
  /// state.
  void record_node_cost(double c) noexcept {
    best_cost_ = std::min(best_cost_, c);
    worst_cost_ = std::max(worst_cost_, c);
  }
  /// @brief The devaurs test's cost range: costliest minus cheapest node (0 before any node).
  double cost_range() const noexcept {
    return worst_cost_ >= best_cost_ ? worst_cost_ - best_cost_ : 0.0;
  }

  /// @brief K: the mean absolute sampled cost; 1 if that is 0 (a flat zero field), so that the
  /// test never divides by zero.
  double normalization() const noexcept {
    const double k = cost_count_ > 0 ? cost_sum_ / static_cast<double>(cost_count_) : 0.0;
    return k > std::numeric_limits<double>::min() ? k : 1.0;
  }
  double temperature() const noexcept { return temperature_; }

  /// @brief Minimum-expansion control: may an extension whose sample lay `sample_distance` from
  /// the tree go on, in a tree of `nodes` nodes? Needs no cost, so it runs before the field is
  /// evaluated.
  ///
  /// jaillet (Jaillet et al. 2010): a refinement node is allowed while refinement nodes make up
  /// at most ρ of the tree; nodes are counted when added (record_node). devaurs (OMPL's
  /// TRRT::minExpansionControl): the attempts are counted here, whatever the transition test says
  /// next — frontier attempts always pass, a refinement attempt passes while refinement /
  /// frontier ≤ ρ, both counts starting at 1.
  bool expansion_allowed(double sample_distance, std::size_t nodes) noexcept {
    if (settings_.transition == TransitionTest::none) return true;
    const bool frontier = sample_distance > frontier_threshold_;
    if (settings_.transition == TransitionTest::devaurs) {
      if (frontier) {
        ++frontier_count_;
        return true;
      }
      if (static_cast<double>(refinement_count_ + 1) / static_cast<double>(frontier_count_ + 1) >
          settings_.refinement_ratio)
        return false;
      ++refinement_count_;
      return true;
    }
    return frontier ||
           static_cast<double>(refinement_count_ + 1) / static_cast<double>(nodes + 1) <=
               settings_.refinement_ratio;
  }

  /// @brief Counts an added node: its cost for the devaurs range, and for the jaillet control
  /// whether it is a frontier or a refinement node.
  void record_node(double sample_distance, double cost) noexcept {
    record_node_cost(cost);
    if (settings_.transition != TransitionTest::jaillet) return;
    if (sample_distance > frontier_threshold_)
      ++frontier_count_;
    else
      ++refinement_count_;
  }

  /// @brief The transition test for a move from cost `ci` to cost `cj` over a distance `d`.
  /// Draws a random number only for uphill moves of the jaillet test, so that on a flat field the
  /// random stream (and hence the tree) is that of plain RRT.
  template <class Rng>
  bool accept(double ci, double cj, double d, Rng& rng) {
    switch (settings_.transition) {
      case TransitionTest::none: return true;
      case TransitionTest::devaurs: return accept_devaurs(ci, cj, d);
      case TransitionTest::jaillet: break;
    }
    if (cj <= ci) return true;  // downhill and flat moves always pass
    double delta = cj - ci;
    if (settings_.divide_by_step_length) delta /= std::max(d, std::numeric_limits<double>::min());
    const double p = std::exp(-delta / (normalization() * temperature_));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    if (uniform(rng) < p) {
      temperature_ = std::max(temperature_ / settings_.temperature_factor, min_temperature);
      failures_ = 0;
      return true;
    }
    if (++failures_ >= settings_.max_failures) {
      temperature_ = std::min(temperature_ * settings_.temperature_factor, max_temperature);
      failures_ = 0;
    }
    return false;
  }

 private:
  // Devaurs et al. 2013, as OMPL 1.5's TRRT::transitionTest behaves.
  bool accept_devaurs(double ci, double cj, double d) {
    const double work = motion_work(ci, cj, d, settings_.path_length_weight);
    if (work < 1e-4) return true;
    // exp(−w/T) > 0.5 ⇔ w < T·ln 2: no exponential for the test itself.
    if (work < temperature_ * ln2) {
      const double range = cost_range();
      if (std::abs(range) > 1e-4)
        temperature_ = std::max(temperature_ / std::exp(work / (0.1 * range)), min_temperature);
      return true;
    }
    temperature_ = std::min(temperature_ * temp_change_multiplier_, max_temperature);
    return false;
  }

  // T stays in a range where K·T and Δc/(K·T) remain finite numbers.
  static constexpr double min_temperature = 1e-300;
  static constexpr double max_temperature = 1e300;
  static constexpr double ln2 = 0.69314718055994530942;

  TrrtSettings settings_;
  double temperature_;
  double frontier_threshold_;
  double temp_change_multiplier_;  // exp(temp_change_factor), as OMPL stores it
  std::size_t failures_ = 0;
  std::size_t cost_count_ = 0;
  double cost_sum_ = 0.0;
  double best_cost_ = std::numeric_limits<double>::infinity();  // no node yet: best > worst
  double worst_cost_ = -std::numeric_limits<double>::infinity();
  std::size_t frontier_count_ = 0;
  std::size_t refinement_count_ = 0;
};

/// @brief A search tree: points in a nearest-neighbour structure, parents, costs, and its
/// transition control.
template <int Dim>
struct SearchTree {
  using Point = Eigen::Matrix<double, Dim, 1>;
  static constexpr std::size_t no_parent = static_cast<std::size_t>(-1);

  SearchTree(const TrrtSettings& s, double box_extent) : control(s, box_extent) {
    // Room for the trees most queries build, so that they grow without reallocating.
    const std::size_t n = std::min<std::size_t>(s.max_iterations + 1, 1024);
    nn.reserve(n);
    parents.reserve(n);
    costs.reserve(n);
    work.reserve(n);
  }

  /// @brief Adds a node (the root with parent no_parent) and records its cost in the control.
  /// @param work_from_root the branch's mechanical work on node costs (0 for the root).
  std::size_t add(const Point& p, double cost, std::size_t parent, double sample_distance = 0.0,
                  double work_from_root = 0.0) {
    if (parent == no_parent)
      control.record_node_cost(cost);
    else
      control.record_node(sample_distance, cost);
    nn.insert(p);
    parents.push_back(parent);
    costs.push_back(cost);
    work.push_back(work_from_root);
    return parents.size() - 1;
  }
  std::size_t size() const noexcept { return parents.size(); }
  const Point& point(std::size_t i) const { return nn.point(i); }
  /// @brief Points from the root to node `i`.
  std::vector<Point> branch(std::size_t i) const {
    std::vector<Point> out;
    for (std::size_t k = i; k != no_parent; k = parents[k]) out.push_back(point(k));
    std::reverse(out.begin(), out.end());
    return out;
  }

  KdTree<Dim> nn;
  std::vector<std::size_t> parents;
  std::vector<double> costs;
  /// Mechanical work from the root to each node along its branch, counted on node costs
  /// (Σ max(0, Δc) + ε·d per edge, in the direction of travel): what the parent choice minimizes.
  std::vector<double> work;
  TransitionControl control;
};

}  // namespace proxemics::planning::detail
