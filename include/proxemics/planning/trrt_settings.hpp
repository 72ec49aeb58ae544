#pragma once
/// @file
/// @brief Settings, bounds and result types of the T-RRT planner (docs/model.md, Planner).

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace proxemics::planning {

/// @brief Which transition test the planner applies to uphill moves.
enum class TransitionTest {
  /// Jaillet et al. 2008/2010: accept c_j > c_i with probability exp(−(c_j − c_i)/(K·T));
  /// T /= α after an accepted uphill move, T *= α after nFail_max consecutive rejections.
  jaillet,
  /// (The default.) Devaurs et al. 2013 as in OMPL 1.5's TRRT: deterministic test on the
  /// mechanical-work motion cost w = max(0, c_j − c_i) + ε·d: accept if w < 1e-4 or
  /// exp(−w/T) > 0.5 (then
  /// T /= exp(w / (0.1·(c_worst − c_best))), the range over the tree's nodes), otherwise
  /// T *= exp(temp_change_factor).
  devaurs,
  /// No transition test and no minimum-expansion control: plain RRT (the baseline).
  none,
};

/// @brief The axis-aligned box the planner samples in.
/// @tparam Dim the dimension of the configuration space.
template <int Dim>
struct Box {
  using Point = Eigen::Matrix<double, Dim, 1>;
  Point lower;  ///< lower corner (inclusive)
  Point upper;  ///< upper corner (inclusive); every upper[i] > lower[i]
  /// @brief True if `p` lies inside the box (borders included).
  bool contains(const Point& p) const {
    // Coordinate loops here and in validate(): the same tests as Eigen's array comparisons, with
    // far less for the compiler to instantiate in every program that plans.
    for (int i = 0; i < Dim; ++i)
      if (!(p[i] >= lower[i] && p[i] <= upper[i])) return false;
    return true;
  }
  /// @brief Length of the diagonal.
  double extent() const { return (upper - lower).norm(); }
  /// @brief Throws std::invalid_argument unless both corners are finite and upper > lower in
  /// every dimension.
  [[gnu::cold]] void validate() const {
    bool valid = true;
    for (int i = 0; i < Dim; ++i)
      valid = valid && std::isfinite(lower[i]) && std::isfinite(upper[i]) && upper[i] > lower[i];
    if (valid) return;
    const auto text = [](const Point& p) {
      std::string s = "(";
      for (int i = 0; i < Dim; ++i) s += (i > 0 ? ", " : "") + std::to_string(p[i]);
      return s + ")";
    };
    throw std::invalid_argument(
        "proxemics::planning::Box: lower and upper must be finite with upper > lower in "
        "every dimension, got lower " +
        text(lower) + ", upper " + text(upper));
  }
};

/// @brief Every setting of the T-RRT planner, with its default and valid range.
///
/// Mapping to OMPL (for comparisons): `step` = TRRT "range", `goal_tolerance` = the goal region's
/// threshold, `max_time` = a timed PlannerTerminationCondition, `goal_bias` = "goal_bias",
/// `cost_max` ≈ "cost_threshold" (here on the state cost), `frontier_threshold` and
/// `refinement_ratio` = "frontier_threshold" and "frontier_node_ratio",
/// `initial_temperature_devaurs` = "init_temperature", `temp_change_factor` = "temp_change_factor",
/// `path_length_weight` = MechanicalWorkOptimizationObjective's pathLengthWeight;
/// `ancestor_parents` = 0 gives OMPL's TRRT, which always connects to the nearest node.
struct TrrtSettings {
  /// Steering step δ (distance units): a new node is at most δ from the nearest node (and at
  /// most ancestor_reach·δ from its parent, see the parent choice). > 0.
  double step = 0.5;
  /// The query is solved when a node is within this distance of the goal. ≥ 0.
  double goal_tolerance = 0.5;
  /// Probability of sampling the goal instead of a uniform point. In [0, 1].
  double goal_bias = 0.05;
  /// Iteration budget (one sample per iteration). ≥ 1.
  std::size_t max_iterations = 100000;
  /// Wall-clock budget in seconds (infinite: no time budget). > 0. Results under a finite time
  /// budget depend on the machine's speed; the iteration budget keeps runs deterministic.
  double max_time = std::numeric_limits<double>::infinity();
  /// Seed of the random number generator used by solve(start, goal).
  std::uint64_t seed = 0;
  /// The transition test (see TransitionTest). Default devaurs: its absolute threshold (motion
  /// cost < 1e-4 passes) lets negligible climbs through on nearly flat fields, where the jaillet
  /// test — which divides climbs by the mean cost K — cannot tell noise from a real climb and
  /// refuses most of them; it also refuses fewer moves, so it needs fewer iterations, and it is
  /// OMPL's TRRT, so results compare directly. The jaillet test finds cheaper paths where the
  /// field has a zero-cost way round (docs/benchmarks.md), at several times the iterations.
  TransitionTest transition = TransitionTest::devaurs;

  // ---- Jaillet et al. (TransitionTest::jaillet)
  /// Initial temperature T₀ (dimensionless: cost differences are divided by K). > 0.
  double initial_temperature = 1e-3;
  /// Temperature factor α: T /= α after an accepted uphill move, T *= α after nFail_max
  /// rejections in a row. > 1.
  double temperature_factor = 2.0;
  /// nFail_max: consecutive rejections before the temperature rises. ≥ 1.
  std::size_t max_failures = 10;
  /// Divide the cost difference by the step length (a slope instead of a difference). Off by
  /// default: the steps are δ long except near the samples, so it mostly rescales T by 1/δ.
  bool divide_by_step_length = false;

  // ---- Devaurs et al. / OMPL (TransitionTest::devaurs)
  /// Initial temperature (in cost units, not normalized: OMPL's init_temperature). > 0.
  double initial_temperature_devaurs = 100.0;
  /// T *= exp(temp_change_factor) after a failed test (OMPL's temp_change_factor). > 0.
  double temp_change_factor = 0.1;
  /// ε in the mechanical-work motion cost max(0, Δc) + ε·d (OMPL's pathLengthWeight). ≥ 0.
  double path_length_weight = 1e-5;

  // ---- Both transition tests
  /// c_max: states with a higher cost are rejected (infinite: no limit). Any value, NaN excluded.
  double cost_max = std::numeric_limits<double>::infinity();
  /// Minimum-expansion control: a sample closer to its nearest node than this makes a refinement
  /// node. 0 means the variant's own default: δ for the jaillet test (Jaillet's choice), 1% of the
  /// box diagonal for the devaurs test (OMPL's TRRT default). ≥ 0.
  double frontier_threshold = 0.0;
  /// ρ: refinement nodes may make up at most this fraction of the tree (jaillet: refinement /
  /// nodes ≤ ρ; devaurs: refinement / frontier ≤ ρ, counts starting at 1 as in OMPL). In [0, 1];
  /// 1 disables the control in the jaillet test.
  double refinement_ratio = 0.1;

  // ---- Parent choice (both transition tests; not with TransitionTest::none)
  /// How many ancestors of the nearest node may become the new node's parent instead of it:
  /// the candidate giving the least mechanical work from the root, counted on node costs
  /// (max(0, Δc) + ε·d per edge, the transition test's motion cost), wins. No field evaluation:
  /// the nodes, iterations and statistics are classic T-RRT's, only the edges differ, and no
  /// branch costs more by that count. 0: classic T-RRT (and OMPL's TRRT). Default 2 with reach 2:
  /// on the benchmark fields' held-out seeds the first solution's median mechanical work falls
  /// by 1.5–24 %; more and longer edges (4 within 2.5δ, 6 within 3δ) save more work but raise
  /// the integral cost in two rooms, because the field is seen only at the nodes
  /// (docs/model.md, "Parent choice"). ≥ 0.
  std::size_t ancestor_parents = 2;
  /// Reach of the parent choice in steps δ: no edge is longer than ancestor_reach·δ. ≥ 1.
  double ancestor_reach = 2.0;

  // ---- Collision checking and the path
  /// Spacing of the validity checks along an edge; 0 means δ/10. ≥ 0. Obstacles thinner than
  /// this can be crossed.
  double collision_resolution = 0.0;
  /// When solved, end the path exactly at the goal if the last segment to it is valid (else the
  /// path ends at the tree node within the tolerance, as OMPL's does).
  bool append_goal = true;

  /// @brief Throws std::invalid_argument naming the first setting out of its range and its value
  /// ("proxemics::planning::TrrtSettings: step must be finite and > 0, got -1").
  [[gnu::cold]] void validate() const {
    auto fail = [](const char* name, const char* range, double value) {
      std::ostringstream got;
      got << value;
      throw std::invalid_argument(std::string("proxemics::planning::TrrtSettings: ") + name +
                                  " must be " + range + ", got " + got.str());
    };
    auto finite = [](double v) { return std::isfinite(v); };
    if (!(step > 0.0) || !finite(step)) fail("step", "finite and > 0", step);
    if (!(goal_tolerance >= 0.0) || !finite(goal_tolerance))
      fail("goal_tolerance", "finite and >= 0", goal_tolerance);
    if (!(goal_bias >= 0.0 && goal_bias <= 1.0)) fail("goal_bias", "in [0, 1]", goal_bias);
    if (max_iterations < 1) fail("max_iterations", ">= 1", static_cast<double>(max_iterations));
    if (!(max_time > 0.0)) fail("max_time", "> 0 (infinity: no time budget)", max_time);
    if (!(initial_temperature > 0.0) || !finite(initial_temperature))
      fail("initial_temperature", "finite and > 0", initial_temperature);
    if (!(temperature_factor > 1.0) || !finite(temperature_factor))
      fail("temperature_factor", "finite and > 1", temperature_factor);
    if (max_failures < 1) fail("max_failures", ">= 1", static_cast<double>(max_failures));
    if (!(initial_temperature_devaurs > 0.0) || !finite(initial_temperature_devaurs))
      fail("initial_temperature_devaurs", "finite and > 0", initial_temperature_devaurs);
    if (!(temp_change_factor > 0.0) || !finite(temp_change_factor))
      fail("temp_change_factor", "finite and > 0", temp_change_factor);
    if (!(path_length_weight >= 0.0) || !finite(path_length_weight))
      fail("path_length_weight", "finite and >= 0", path_length_weight);
    if (std::isnan(cost_max)) fail("cost_max", "a number (infinity: no limit)", cost_max);
    if (!(frontier_threshold >= 0.0) || !finite(frontier_threshold))
      fail("frontier_threshold", "finite and >= 0 (0: the variant's default)", frontier_threshold);
    if (!(refinement_ratio >= 0.0 && refinement_ratio <= 1.0))
      fail("refinement_ratio", "in [0, 1]", refinement_ratio);
    if (!(ancestor_reach >= 1.0) || !finite(ancestor_reach))
      fail("ancestor_reach", "finite and >= 1", ancestor_reach);
    if (!(collision_resolution >= 0.0) || !finite(collision_resolution))
      fail("collision_resolution", "finite and >= 0 (0: step / 10)", collision_resolution);
  }
};

/// @brief Outcome of a planning query.
enum class PlanStatus {
  solved,         ///< a path from the start to within goal_tolerance of the goal
  no_solution,    ///< the iteration or time budget ran out (the reason says which)
  start_invalid,  ///< the start is outside the box, in an obstacle, or has a non-finite cost
  goal_invalid,   ///< the goal is outside the box, in an obstacle, or has a non-finite cost
};

/// @brief Name of a status, for printing.
inline const char* to_string(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::solved: return "solved";
    case PlanStatus::no_solution: return "no_solution";
    case PlanStatus::start_invalid: return "start_invalid";
    case PlanStatus::goal_invalid: return "goal_invalid";
  }
  return "unknown";
}

/// @brief Counters of one planning query.
struct PlanStatistics {
  std::size_t iterations = 0;             ///< samples drawn
  std::size_t nodes = 0;                  ///< nodes in the tree(s), roots included
  double time_seconds = 0.0;              ///< wall-clock time of solve()
  double final_temperature = 0.0;         ///< T at the end (of the start tree for BiT-RRT)
  double cost_normalization = 0.0;        ///< K at the end (jaillet test)
  std::size_t transition_rejections = 0;  ///< extensions refused by the transition test
  std::size_t expansion_rejections = 0;   ///< refinement nodes refused by minimum-expansion control
  std::size_t invalid_rejections = 0;     ///< extensions into obstacles, non-finite cost or > c_max
  std::size_t cost_evaluations = 0;       ///< calls of the cost field (start and goal included)
};

/// @brief The result of solve(): status, reason, path and statistics.
/// @tparam Dim the dimension of the configuration space.
template <int Dim>
struct PlanResult {
  using Point = Eigen::Matrix<double, Dim, 1>;
  PlanStatus status = PlanStatus::no_solution;
  std::string reason;       ///< human-readable explanation of the status
  std::vector<Point> path;  ///< start … goal (empty unless solved)
  /// Distance from the path's last point to the goal (distance units): 0 when the path ends at
  /// the goal, at most goal_tolerance when solved (the exact goal is not appended if the last
  /// segment to it is invalid, or without append_goal); NaN when the path is empty.
  double goal_distance = std::numeric_limits<double>::quiet_NaN();
  PlanStatistics stats;
  /// @brief True if status == solved.
  bool solved() const noexcept { return status == PlanStatus::solved; }
};

}  // namespace proxemics::planning
