#pragma once
/// @file
/// @brief The visit order and the side each person is approached from (Fig. 4;
/// docs/reproduction.md).
///
/// Each person i can be approached from two pre-approach points (on the rays θ_i ± side angle).
/// For a given order, the best sides follow exactly by dynamic programming over the two choices
/// per stop; the order itself comes from an order solver over people (the visit-order GA, or an
/// exact solver as a check).

#include <proxemics/experiment/approach.hpp>
#include <proxemics/experiment/tour.hpp>
#include <proxemics/planning/visit_order.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace proxemics::experiment {

/// @brief The two candidate pre-approach points of every person: points[i][side_index(side)].
using SideCandidates = std::vector<std::array<Point, 2>>;

/// @brief An order of visits with the side of each.
struct VisitPlan {
  std::vector<std::size_t> order;   ///< person indices in visiting order
  std::vector<ApproachSide> sides;  ///< the side of each visit, same order
  double cost = 0.0;  ///< open-tour length from the start through the chosen points, metres
};

/// @brief The best sides for a fixed order (exact, O(n)): minimizes the open tour length from
/// `start` through one candidate per person.
inline VisitPlan best_sides(const Point& start, const SideCandidates& c,
                            const std::vector<std::size_t>& order) {
  VisitPlan plan;
  plan.order = order;
  if (order.empty()) return plan;
  const std::size_t n = order.size();
  std::vector<std::array<double, 2>> cost(n);
  std::vector<std::array<std::size_t, 2>> from(n);
  for (std::size_t s = 0; s < 2; ++s) cost[0][s] = (c.at(order[0])[s] - start).norm();
  for (std::size_t k = 1; k < n; ++k) {
    for (std::size_t s = 0; s < 2; ++s) {
      cost[k][s] = std::numeric_limits<double>::infinity();
      for (std::size_t r = 0; r < 2; ++r) {
        const double v = cost[k - 1][r] + (c.at(order[k])[s] - c.at(order[k - 1])[r]).norm();
        if (v < cost[k][s]) {
          cost[k][s] = v;
          from[k][s] = r;
        }
      }
    }
  }
  // Slot s is the side with side_index s; equal lengths choose left.
  std::size_t s = cost[n - 1][0] <= cost[n - 1][1] ? 0 : 1;
  plan.cost = cost[n - 1][s];
  plan.sides.assign(n, ApproachSide::left);
  for (std::size_t k = n; k-- > 0;) {
    plan.sides[k] = s == side_index(ApproachSide::left) ? ApproachSide::left : ApproachSide::right;
    if (k > 0) s = from[k][s];
  }
  return plan;
}

/// @brief The exact best order and sides (the generalized open tour: one of two points per person)
/// by enumerating orders with exact sides for each (n ≤ 9): the check for the GA.
inline VisitPlan exact_visit_plan(const Point& start, const SideCandidates& c) {
  if (c.size() > 9)
    throw std::invalid_argument("proxemics::experiment::exact_visit_plan: more than 9 people");
  std::vector<std::size_t> order(c.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  VisitPlan best;
  best.cost = std::numeric_limits<double>::infinity();
  do {
    VisitPlan p = best_sides(start, c, order);
    if (p.cost < best.cost) best = p;
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

/// @brief The visit plan of the paper's Fig. 4: the visit-order GA over the people, each stop
/// represented by the mid-point of its two candidates, then the exact sides for the GA's order.
inline VisitPlan ga_visit_plan(
    const Point& start, const SideCandidates& c,
    const planning::VisitOrderParameters& p = planning::VisitOrderParameters{}) {
  const auto node = [&](std::size_t k) -> Point {
    return k == 0 ? start : Point(0.5 * (c.at(k - 1)[0] + c.at(k - 1)[1]));
  };
  const auto cost = [&](std::size_t a, std::size_t b) { return (node(a) - node(b)).norm(); };
  const planning::VisitOrderResult ga = planning::visit_order_genetic(cost, c.size() + 1, p);
  std::vector<std::size_t> order;
  for (std::size_t k : ga.order) order.push_back(k - 1);
  return best_sides(start, c, order);
}

/// @brief The candidate pre-approach points of people at `positions` facing `facings`.
inline SideCandidates side_candidates(const std::vector<Point>& positions,
                                      const std::vector<double>& facings,
                                      const VisitParameters& v) {
  SideCandidates c(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (const ApproachSide side : {ApproachSide::left, ApproachSide::right})
      c[i][side_index(side)] =
          positions[i] + approach_direction(facings.at(i), side, v) * v.pre_approach_distance;
  }
  return c;
}

}  // namespace proxemics::experiment
