#pragma once
/// @file
/// @brief T-RRT (Jaillet, Cortés, Siméon 2008/2010) over any CostField, with OMPL's Devaurs
/// variant and plain RRT as options (docs/model.md, Planner).

#include <proxemics/planning/cost_field.hpp>
#include <proxemics/planning/detail/transition.hpp>
#include <proxemics/planning/trrt_settings.hpp>

#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::planning {

namespace detail {

/// @brief What the T-RRT and BiT-RRT planners share: the field, the box, the checker, the
/// settings, and the state and edge checks. Each planner holds one (composition: no detail type
/// is a base of a public one).
template <class Field, int Dim, class Validity>
class PlannerCore {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  PlannerCore(Field field, const Box<Dim>& bounds, const TrrtSettings& settings, Validity validity)
      : field_(std::move(field)),
        bounds_(bounds),
        settings_(settings),
        validity_(std::move(validity)) {
    static_assert(Dim > 0,
                  "proxemics::planning: the dimension must be a positive compile-time size");
    static_assert(assert_cost_field<Field, Point>(), "see docs/concepts.md");
    static_assert(assert_validity_checker<Validity, Point>(), "see docs/concepts.md");
    settings_.validate();
    bounds_.validate();
  }

  const TrrtSettings& settings() const noexcept { return settings_; }
  const Box<Dim>& bounds() const noexcept { return bounds_; }
  const Field& field() const noexcept { return field_; }
  const Validity& validity() const noexcept { return validity_; }

  /// @brief Replaces the settings (validated first).
  void set_settings(const TrrtSettings& s) {
    s.validate();
    settings_ = s;
  }

  /// @brief The field at `p`, counted in `stats`.
  double cost(const Point& p, PlanStatistics& stats) const {
    ++stats.cost_evaluations;
    return static_cast<double>(evaluate_cost(field_, p));
  }

  /// @brief Null if `p` is a valid query state, else what is wrong with it (the reason
  /// check_query gives follows "start" or "goal": one string built, and only for a bad query).
  /// @param[out] c the field at `p`, once evaluated (the planners keep it for the root).
  const char* query_problem(const Point& p, PlanStatistics& stats, double& c) const {
    for (int i = 0; i < Dim; ++i)
      if (!std::isfinite(p[i])) return " has a non-finite coordinate";
    if (!bounds_.contains(p)) return " lies outside the bounds";
    if (!check_validity(validity_, p))
      return " is in an obstacle (the validity checker rejects it)";
    c = cost(p, stats);
    if (!std::isfinite(c)) return " has a non-finite cost";
    if (c > settings_.cost_max) return " has a cost above cost_max";
    return nullptr;
  }

  /// @brief Validity of the inner points of the segment a→b, at the collision resolution.
  bool edge_valid(const Point& a, const Point& b) const {
    if constexpr (std::is_same_v<Validity, AlwaysValid>) {
      (void)a;
      (void)b;
      return true;
    } else {
      const double resolution = settings_.collision_resolution > 0.0
                                    ? settings_.collision_resolution
                                    : settings_.step / 10.0;
      const double length = (b - a).norm();
      const auto n = static_cast<std::size_t>(std::ceil(length / resolution));
      for (std::size_t k = 1; k < n; ++k) {
        const double t = static_cast<double>(k) / static_cast<double>(n);
        if (!check_validity(validity_, along(a, b, t))) return false;
      }
      return true;
    }
  }

  /// @brief a + t (b − a), coordinate by coordinate (Eigen's expression computes the same, but costs
  /// every program that plans many more instantiations).
  static Point along(const Point& a, const Point& b, double t) {
    Point p;
    for (int i = 0; i < Dim; ++i) p[i] = a[i] + (b[i] - a[i]) * t;
    return p;
  }
  static bool equal(const Point& a, const Point& b) {
    for (int i = 0; i < Dim; ++i)
      if (a[i] != b[i]) return false;
    return true;
  }

  /// @brief Whether this iteration samples the goal (probability goal_bias).
  template <class Rng>
  bool sample_goal(Rng& rng) const {
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    return settings_.goal_bias > 0.0 && uniform(rng) < settings_.goal_bias;
  }

  template <class Rng>
  Point sample_uniform(Rng& rng) const {
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    Point p;
    for (int i = 0; i < Dim; ++i)
      p[i] = bounds_.lower[i] + uniform(rng) * (bounds_.upper[i] - bounds_.lower[i]);
    return p;
  }

  enum class Extension { added, invalid, expansion, transition, degenerate };

  /// @brief One T-RRT extension of `tree` towards `target` (Jaillet 2010, Alg. 1 lines 4–9).
  /// @param[out] added index of the new node when the result is Extension::added.
  /// @param reversed true for a tree rooted at the goal, whose paths run from child to parent, so
  /// that the transition test sees the cost change in the direction of travel.
  template <class Rng>
  Extension extend(SearchTree<Dim>& tree, const Point& target, Rng& rng, std::size_t& added,
                   PlanStatistics& stats, bool reversed = false) const {
    return extend_from(tree, tree.nn.nearest(target), target, rng, added, stats, reversed, nullptr);
  }

  /// @brief What the last extension towards a fixed target (the goal) met, so that a repeat from
  /// the same nearest node, which steers to the same state, skips the validity checks and the
  /// field. The search is unchanged: every step that draws a random number or updates the
  /// control still runs.
  struct TargetMemo {
    static constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::size_t from = none;     // the nearest node of the last extension towards the target
    bool valid = false;          // its state and edge passed the validity checks
    std::optional<double> cost;  // the field at its state, once evaluated
  };

  /// @brief extend() from the known nearest node `near` of `target`.
  template <class Rng>
  Extension extend_from(SearchTree<Dim>& tree, std::size_t near, const Point& target, Rng& rng,
                        std::size_t& added, PlanStatistics& stats, bool reversed,
                        TargetMemo* memo) const {
    const Point& from = tree.point(near);
    const double distance = (target - from).norm();
    if (!(distance > 0.0)) return Extension::degenerate;
    const double length = std::min(distance, settings_.step);
    const Point to =
        distance > settings_.step ? along(from, target, settings_.step / distance) : target;
    const bool repeat = memo != nullptr && memo->from == near;
    if (!repeat) {
      const bool valid = check_validity(validity_, to) && edge_valid(from, to);
      if (memo != nullptr) *memo = TargetMemo{near, valid, std::nullopt};
      if (!valid) return reject(stats, Extension::invalid);
    } else if (!memo->valid) {
      return reject(stats, Extension::invalid);
    }
    // Minimum-expansion control needs only the distance: it runs before the field is evaluated,
    // as in OMPL's TRRT, so that refused refinement samples cost no evaluation.
    if (!tree.control.expansion_allowed(distance, tree.size()))
      return reject(stats, Extension::expansion);
    if (memo != nullptr && !memo->cost) memo->cost = cost(to, stats);
    const double c = memo != nullptr ? *memo->cost : cost(to, stats);
    // A NaN or infinite cost makes the state invalid; c_max bounds the cost (Jaillet 2010).
    if (!std::isfinite(c) || c > settings_.cost_max) return reject(stats, Extension::invalid);
    tree.control.observe_cost(c);
    const double c_near = tree.costs[near];
    if (!tree.control.accept(reversed ? c : c_near, reversed ? c_near : c, length, rng))
      return reject(stats, Extension::transition);
    const ParentChoice parent = choose_parent(tree, near, to, c, length, reversed);
    added = tree.add(to, c, parent.node, distance, parent.work);
    return Extension::added;
  }

  struct ParentChoice {
    std::size_t node;
    double work;  // from the root to the new node, on node costs
  };

  /// @brief The new node's parent: the nearest node, or one of its first ancestor_parents
  /// ancestors within ancestor_reach·δ of the new node (with a valid edge), whichever gives the
  /// least mechanical work from the root, counted on node costs — T-RRT's own motion cost, so no
  /// field evaluation (the ancestor candidates are those of Quick-RRT*). The transition test has
  /// already passed on the nearest node, so the tree's nodes, and the search, are classic
  /// T-RRT's; only its edges change, and no branch costs more by this count. Off for plain RRT.
  ParentChoice choose_parent(const SearchTree<Dim>& tree, std::size_t near, const Point& to,
                             double c, double length, bool reversed) const {
    // W(from) + climb, in the direction of travel: motion_work() without its length term, which
    // needs a square root; it bounds a candidate's work from below before that root is taken.
    // (Summed as (W + climb) + ε·d, not W + (climb + ε·d): the two round differently, and the
    // documented paths were drawn with this order.)
    const auto climb_via = [&](std::size_t from) {
      return tree.work[from] + (reversed ? climb(c, tree.costs[from]) : climb(tree.costs[from], c));
    };
    const double eps = settings_.path_length_weight;
    ParentChoice best{near, climb_via(near) + eps * length};
    if (settings_.transition == TransitionTest::none) return best;
    const double reach = settings_.ancestor_reach * settings_.step;
    std::size_t k = near;
    for (std::size_t depth = 0; depth < settings_.ancestor_parents; ++depth) {
      k = tree.parents[k];
      if (k == SearchTree<Dim>::no_parent) break;
      const double partial = climb_via(k);
      if (!(partial < best.work)) continue;  // cannot win whatever its length
      const double squared = (to - tree.point(k)).squaredNorm();
      if (squared > reach * reach) continue;
      const double w = partial + eps * std::sqrt(squared);
      if (w < best.work && edge_valid(tree.point(k), to)) best = ParentChoice{k, w};
    }
    return best;
  }

  static Extension reject(PlanStatistics& stats, Extension why) {
    switch (why) {
      case Extension::invalid: ++stats.invalid_rejections; break;
      case Extension::expansion: ++stats.expansion_rejections; break;
      case Extension::transition: ++stats.transition_rejections; break;
      default: break;
    }
    return why;
  }

  /// @brief Shared start of a query: checks start and goal; returns false (with the status set)
  /// if the query ends before any search.
  /// @param[out] start_cost, goal_cost the field at start and goal, when both are valid.
  [[gnu::cold]] bool check_query(const Point& start, const Point& goal, PlanResult<Dim>& result,
                                 double& start_cost, double& goal_cost) const {
    if (const char* why = query_problem(start, result.stats, start_cost)) {
      result.status = PlanStatus::start_invalid;
      result.reason = std::string("start") + why;
      return false;
    }
    if (const char* why = query_problem(goal, result.stats, goal_cost)) {
      result.status = PlanStatus::goal_invalid;
      result.reason = std::string("goal") + why;
      return false;
    }
    return true;
  }

  /// @brief Appends the exact goal to a solved path when requested and the last segment is valid.
  void finish_path(std::vector<Point>& path, const Point& goal) const {
    if (settings_.append_goal && !path.empty() && !equal(path.back(), goal) &&
        edge_valid(path.back(), goal))
      path.push_back(goal);
  }

  using Clock = std::chrono::steady_clock;

  template <class Rng>
  Rng seeded_rng() const {
    static_assert(std::is_constructible_v<Rng, std::uint64_t>,
                  "proxemics::planning: this Rng cannot be seeded from an integer; call "
                  "solve(start, goal, rng)");
    return Rng(static_cast<typename Rng::result_type>(settings_.seed));
  }

  /// @brief Fills in status, reason and the final statistics.
  [[gnu::cold]] static PlanResult<Dim> finish(PlanResult<Dim>& result, PlanStatus status,
                                              std::string reason, std::size_t nodes,
                                              const TransitionControl& control,
                                              Clock::time_point t0, const Point& goal) {
    result.status = status;
    if (!result.path.empty()) result.goal_distance = (result.path.back() - goal).norm();
    result.reason = std::move(reason);
    result.stats.nodes = nodes;
    result.stats.final_temperature = control.temperature();
    result.stats.cost_normalization = control.normalization();
    result.stats.time_seconds = seconds_since(t0);
    return std::move(result);
  }
  static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }
  bool out_of_time(Clock::time_point t0) const {
    return std::isfinite(settings_.max_time) && seconds_since(t0) > settings_.max_time;
  }
  /// @brief The time budget is checked every clock_interval iterations: an iteration takes well
  /// under a microsecond, a clock read a sizeable fraction of that.
  static constexpr std::size_t clock_interval = 64;
  bool out_of_time(Clock::time_point t0, std::size_t iteration) const {
    return iteration % clock_interval == 0 && out_of_time(t0);
  }
  [[gnu::cold]] std::string budget_reason(Clock::time_point t0, std::size_t iterations) const {
    if (out_of_time(t0))
      return "time budget of " + std::to_string(settings_.max_time) + " s exhausted";
    return "iteration budget of " + std::to_string(iterations) + " iterations exhausted";
  }

 private:
  Field field_;
  Box<Dim> bounds_;
  TrrtSettings settings_;
  Validity validity_;
};

}  // namespace detail

/// @brief What Trrt and BiTrrt share (CRTP base): the field, the box, the validity checker and
/// the settings they hold, and solve(start, goal) with a generator seeded from settings().seed.
/// `Derived` provides `solve(start, goal, rng)`.
template <class Derived, class Field, int Dim, class Validity, class Rng>
class TreePlanner {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;
  using Result = PlanResult<Dim>;

  const TrrtSettings& settings() const noexcept { return core_.settings(); }
  const Box<Dim>& bounds() const noexcept { return core_.bounds(); }
  const Field& field() const noexcept { return core_.field(); }
  const Validity& validity() const noexcept { return core_.validity(); }
  /// @brief Replaces the settings (validated first: std::invalid_argument names the setting).
  void set_settings(const TrrtSettings& s) { core_.set_settings(s); }

  /// @brief Plans from `start` to `goal` with a generator seeded with settings().seed.
  Result solve(const Point& start, const Point& goal) const {
    Rng rng = core_.template seeded_rng<Rng>();
    return static_cast<const Derived&>(*this).solve(start, goal, rng);
  }

 protected:
  using Core = detail::PlannerCore<Field, Dim, Validity>;

  /// @brief A planner over `field` inside `bounds`.
  /// @param field the cost field (copied).
  /// @param bounds the sampling box.
  /// @param settings the settings (validated: std::invalid_argument names a setting out of range).
  /// @param validity the obstacles (copied).
  TreePlanner(Field field, const Box<Dim>& bounds, const TrrtSettings& settings, Validity validity)
      : core_(std::move(field), bounds, settings, std::move(validity)) {}

  Core core_;
};

/// @brief T-RRT: an RRT whose extensions pass a transition test on the cost field, so that the tree
/// follows low-cost valleys and crosses cost saddles (Jaillet, Cortés, Siméon, IEEE T-RO 2010).
///
/// Each iteration samples the box (the goal with probability goal_bias), steers the nearest node
/// by at most δ, rejects states in obstacles and checks the edge by sub-steps, applies
/// minimum-expansion control (before evaluating the field, which it does not need), rejects states
/// with a non-finite cost or above c_max, applies the transition test, and adds the node — under
/// the nearest node or, if that makes its branch's mechanical work smaller, under one of that
/// node's nearest ancestors (TrrtSettings::ancestor_parents; 0: classic T-RRT). The time budget is
/// checked every 64 iterations. A goal sample that meets the same nearest node as the last one
/// reuses that step's validity and cost (the search is unchanged; see docs/model.md).
/// Deterministic for a given seed under the iteration budget. The planner is a copyable value;
/// solve() is const and may run concurrently if the field and the checker allow concurrent calls.
/// @tparam Field a CostField over `Eigen::Matrix<double, Dim, 1>` (see docs/concepts.md).
/// @tparam Dim the dimension of the configuration space (2 for the plane).
/// @tparam Validity a ValidityChecker (AlwaysValid: no obstacles).
/// @tparam Rng a UniformRandomBitGenerator; solve(start, goal) seeds it with settings().seed.
template <class Field, int Dim = 2, class Validity = AlwaysValid, class Rng = std::mt19937_64>
class Trrt : public TreePlanner<Trrt<Field, Dim, Validity, Rng>, Field, Dim, Validity, Rng> {
  using Base = TreePlanner<Trrt, Field, Dim, Validity, Rng>;
  using Base::core_;
  using typename Base::Core;

 public:
  using typename Base::Point;
  using typename Base::Result;

  /// @brief A planner over `field` inside `bounds` (see TreePlanner::TreePlanner).
  Trrt(Field field, const Box<Dim>& bounds, const TrrtSettings& settings = {},
       Validity validity = {})
      : Base(std::move(field), bounds, settings, std::move(validity)) {}

  using Base::solve;

  /// @brief Plans from `start` to `goal`, drawing random numbers from `rng`.
  /// @pre `rng` models UniformRandomBitGenerator.
  Result solve(const Point& start, const Point& goal, Rng& rng) const {
    const auto t0 = Core::Clock::now();
    const TrrtSettings& s = core_.settings();
    Result result;
    detail::SearchTree<Dim> tree(s, core_.bounds().extent());
    auto finish = [&](PlanStatus status, std::string reason) {
      return Core::finish(result, status, std::move(reason), tree.size(), tree.control, t0, goal);
    };
    double start_cost = 0.0, goal_cost = 0.0;
    if (!core_.check_query(start, goal, result, start_cost, goal_cost))
      return finish(result.status, result.reason);

    tree.control.observe_cost(start_cost);
    tree.control.observe_cost(goal_cost);
    tree.add(start, start_cost, detail::SearchTree<Dim>::no_parent);
    if ((start - goal).norm() <= s.goal_tolerance) {
      result.path = {start};
      core_.finish_path(result.path, goal);
      return finish(PlanStatus::solved, "the start is within the goal tolerance");
    }

    // Goal samples repeat: their nearest node is kept up to date as nodes are added (the first
    // of equally near nodes, as the k-d tree answers), and the memo spares a repeat from the
    // same node the field evaluation.
    std::size_t nearest_goal = 0;
    double nearest_goal_d2 = (start - goal).squaredNorm();
    typename Core::TargetMemo goal_memo;
    while (result.stats.iterations < s.max_iterations) {
      if (core_.out_of_time(t0, result.stats.iterations)) break;
      ++result.stats.iterations;
      std::size_t added = 0;
      const bool to_goal = core_.sample_goal(rng);
      const auto extension =
          to_goal ? core_.extend_from(tree, nearest_goal, goal, rng, added, result.stats, false,
                                      &goal_memo)
                  : core_.extend(tree, core_.sample_uniform(rng), rng, added, result.stats);
      if (extension != Core::Extension::added) continue;
      const double goal_d2 = (tree.point(added) - goal).squaredNorm();
      if (goal_d2 < nearest_goal_d2) {
        nearest_goal = added;
        nearest_goal_d2 = goal_d2;
      }
      if (std::sqrt(goal_d2) <= s.goal_tolerance) {  // the norm, as Eigen computes it
        result.path = tree.branch(added);
        core_.finish_path(result.path, goal);
        return finish(PlanStatus::solved, "reached the goal tolerance");
      }
    }
    return finish(PlanStatus::no_solution, core_.budget_reason(t0, result.stats.iterations));
  }
};

/// @brief Deduction guides: the dimension comes from the box.
template <class Field, int Dim>
Trrt(Field, const Box<Dim>&) -> Trrt<Field, Dim>;
template <class Field, int Dim>
Trrt(Field, const Box<Dim>&, const TrrtSettings&) -> Trrt<Field, Dim>;
template <class Field, int Dim, class Validity>
Trrt(Field, const Box<Dim>&, const TrrtSettings&, Validity) -> Trrt<Field, Dim, Validity>;

}  // namespace proxemics::planning
