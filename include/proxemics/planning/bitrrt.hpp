#pragma once
/// @file
/// @brief BiT-RRT (Devaurs, Siméon, Cortés 2013): two T-RRT trees, from the start and from the
/// goal, each with its own temperature, joined by a greedy connection (docs/model.md, Planner).

#include <proxemics/planning/trrt.hpp>

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::planning {

/// @brief Bidirectional T-RRT.
///
/// Each iteration samples the box uniformly (goal_bias and goal_tolerance are not used: the
/// second tree is rooted at the goal itself), extends one tree towards the sample with the
/// transition test, and, if a node was added, extends the other tree repeatedly towards that node
/// (every step passing the other tree's transition test) until it reaches it (solved) or a step is
/// refused. The trees then swap roles. In the goal tree the cost change is measured in the
/// direction of travel (child to parent). Settings, result and determinism as in Trrt.
/// @tparam Field a CostField over `Eigen::Matrix<double, Dim, 1>` (see docs/concepts.md).
/// @tparam Dim the dimension of the configuration space.
/// @tparam Validity a ValidityChecker (AlwaysValid: no obstacles).
/// @tparam Rng a UniformRandomBitGenerator.
template <class Field, int Dim = 2, class Validity = AlwaysValid, class Rng = std::mt19937_64>
class BiTrrt : public TreePlanner<BiTrrt<Field, Dim, Validity, Rng>, Field, Dim, Validity, Rng> {
  using Base = TreePlanner<BiTrrt, Field, Dim, Validity, Rng>;
  using typename Base::Core;
  using Tree = detail::SearchTree<Dim>;
  using Base::core_;

 public:
  using typename Base::Point;
  using typename Base::Result;

  /// @brief A planner over `field` inside `bounds` (see TreePlanner::TreePlanner).
  BiTrrt(Field field, const Box<Dim>& bounds, const TrrtSettings& settings = {},
         Validity validity = {})
      : Base(std::move(field), bounds, settings, std::move(validity)) {}

  using Base::solve;

  /// @brief Plans from `start` to `goal`, drawing random numbers from `rng`.
  Result solve(const Point& start, const Point& goal, Rng& rng) const {
    const auto t0 = Core::Clock::now();
    const TrrtSettings& s = core_.settings();
    Result result;
    Tree from_start(s, core_.bounds().extent());
    Tree from_goal(s, core_.bounds().extent());
    auto finish = [&](PlanStatus status, std::string reason) {
      return Core::finish(result, status, std::move(reason), from_start.size() + from_goal.size(),
                          from_start.control, t0, goal);
    };
    double start_cost = 0.0, goal_cost = 0.0;
    if (!core_.check_query(start, goal, result, start_cost, goal_cost))
      return finish(result.status, result.reason);

    for (Tree* t : {&from_start, &from_goal}) {
      t->control.observe_cost(start_cost);
      t->control.observe_cost(goal_cost);
    }
    from_start.add(start, start_cost, Tree::no_parent);
    from_goal.add(goal, goal_cost, Tree::no_parent);
    if ((start - goal).norm() <= s.goal_tolerance && core_.edge_valid(start, goal)) {
      result.path = {start};
      core_.finish_path(result.path, goal);
      return finish(PlanStatus::solved, "the start is within the goal tolerance");
    }

    Tree* a = &from_start;
    Tree* b = &from_goal;
    while (result.stats.iterations < s.max_iterations) {
      if (core_.out_of_time(t0, result.stats.iterations)) break;
      ++result.stats.iterations;
      const Point target = core_.sample_uniform(rng);
      std::size_t added = 0;
      if (core_.extend(*a, target, rng, added, result.stats, a == &from_goal) ==
          Core::Extension::added) {
        const Point& bridge = a->point(added);
        std::size_t reached = 0;
        bool connected = false;
        for (;;) {
          if (core_.extend(*b, bridge, rng, reached, result.stats, b == &from_goal) !=
              Core::Extension::added)
            break;
          if (b->point(reached) == bridge) {
            connected = true;
            break;
          }
        }
        if (connected) {
          const std::size_t start_node = a == &from_start ? added : reached;
          const std::size_t goal_node = a == &from_start ? reached : added;
          result.path = from_start.branch(start_node);
          std::vector<Point> tail = from_goal.branch(goal_node);
          result.path.insert(result.path.end(), tail.rbegin() + 1, tail.rend());
          return finish(PlanStatus::solved, "the two trees connected");
        }
      }
      std::swap(a, b);
    }
    return finish(PlanStatus::no_solution, core_.budget_reason(t0, result.stats.iterations));
  }
};

/// @brief Deduction guides: the dimension comes from the box.
template <class Field, int Dim>
BiTrrt(Field, const Box<Dim>&) -> BiTrrt<Field, Dim>;
template <class Field, int Dim>
BiTrrt(Field, const Box<Dim>&, const TrrtSettings&) -> BiTrrt<Field, Dim>;
template <class Field, int Dim, class Validity>
BiTrrt(Field, const Box<Dim>&, const TrrtSettings&, Validity) -> BiTrrt<Field, Dim, Validity>;

}  // namespace proxemics::planning
