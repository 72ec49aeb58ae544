#pragma once
/// @file
/// @brief Sets up an OMPL SimpleSetup over a box so that any OMPL geometric planner (TRRT, BiTRRT,
/// RRT*, …) plans over a proxemics cost field, and reads the solution back as Eigen points.

#include <proxemics/ompl/objective.hpp>
#include <proxemics/ompl/validity.hpp>
#include <proxemics/planning/cost_field.hpp>
#include <proxemics/planning/trrt_settings.hpp>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace proxemics::ompl {

/// @brief A planning query over an axis-aligned box: bounds, start, goal and tolerances.
///
/// All lengths are in the field's world unit (metres for the social field).
/// @tparam Dim the dimension (2 for the plane).
template <int Dim = 2>
struct BoxProblem {
  /// The box (planning::Box, as our planners take it): finite, upper > lower in every coordinate.
  planning::Box<Dim> bounds{Point<Dim>::Zero(), Point<Dim>::Ones()};
  Point<Dim> start = Point<Dim>::Zero();  ///< Start, inside the box.
  Point<Dim> goal = Point<Dim>::Ones();   ///< Goal, inside the box.
  double goal_tolerance = 0.1;            ///< Goal reached within this distance, > 0 [world unit].
  double motion_check_step =
      0.01;  ///< Spacing of validity checks along a motion, > 0 [world unit].
  double path_length_weight = 1e-5;  ///< ε of the mechanical work (length weight), ≥ 0.
};

/// @brief Throws `std::invalid_argument`, naming the parameter, unless `problem` is well formed.
template <int Dim>
void validate(const BoxProblem<Dim>& problem) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("proxemics::ompl::BoxProblem: " + what);
  };
  problem.bounds.validate();
  const auto text = [](const Point<Dim>& p) {
    std::string s = "(";
    for (int i = 0; i < Dim; ++i) s += (i > 0 ? ", " : "") + std::to_string(p[i]);
    return s + ")";
  };
  const auto inside = [&](const Point<Dim>& p) {
    return p.allFinite() && problem.bounds.contains(p);
  };
  if (!inside(problem.start)) fail("start must lie inside the bounds, got " + text(problem.start));
  if (!inside(problem.goal)) fail("goal must lie inside the bounds, got " + text(problem.goal));
  if (!(problem.goal_tolerance > 0.0) || !std::isfinite(problem.goal_tolerance)) {
    fail("goal_tolerance must be finite and > 0, got " + std::to_string(problem.goal_tolerance));
  }
  if (!(problem.motion_check_step > 0.0) || !std::isfinite(problem.motion_check_step)) {
    fail("motion_check_step must be finite and > 0, got " +
         std::to_string(problem.motion_check_step));
  }
  if (!(problem.path_length_weight >= 0.0) || !std::isfinite(problem.path_length_weight)) {
    fail("path_length_weight must be finite and >= 0, got " +
         std::to_string(problem.path_length_weight));
  }
}

/// @brief Builds an OMPL `SimpleSetup` that plans over `field` in the box of `problem`.
///
/// The setup has a `Dim`-D `RealVectorStateSpace` with the box as bounds, validity = inside the
/// box and accepted by `checker`, a `CostFieldObjective` (mechanical work, stateCost = field), the
/// start, and the goal as a state with `goal_tolerance`. The validity-checking resolution is set
/// so that motions are checked every `motion_check_step`. Set a planner and call `solve`, or use
/// `solve_points`.
/// @tparam Field a type modelling CostField over `Point<Dim>`; copied into the objective.
/// @tparam Checker a type modelling ValidityChecker over `Point<Dim>`; copied.
/// @param problem the query; validated (`std::invalid_argument` on a bad parameter).
/// @param field the cost field, finite on the box.
/// @param checker the obstacle test (default: no obstacles).
template <int Dim = 2, class Field, class Checker = planning::AlwaysValid>
::ompl::geometric::SimpleSetupPtr make_simple_setup(const BoxProblem<Dim>& problem, Field field,
                                                    Checker checker = {}) {
  validate(problem);
  auto space = std::make_shared<::ompl::base::RealVectorStateSpace>(static_cast<unsigned>(Dim));
  ::ompl::base::RealVectorBounds bounds(static_cast<unsigned>(Dim));
  for (int i = 0; i < Dim; ++i) {
    bounds.setLow(static_cast<unsigned>(i), problem.bounds.lower[i]);
    bounds.setHigh(static_cast<unsigned>(i), problem.bounds.upper[i]);
  }
  space->setBounds(bounds);

  auto setup = std::make_shared<::ompl::geometric::SimpleSetup>(space);
  const ::ompl::base::SpaceInformationPtr& si = setup->getSpaceInformation();
  setup->setStateValidityChecker(make_validity_checker<Dim>(si.get(), std::move(checker)));
  // OMPL states the resolution as a fraction of the space's maximum extent.
  si->setStateValidityCheckingResolution(problem.motion_check_step / space->getMaximumExtent());

  ::ompl::base::ScopedState<::ompl::base::RealVectorStateSpace> start(space);
  ::ompl::base::ScopedState<::ompl::base::RealVectorStateSpace> goal(space);
  for (int i = 0; i < Dim; ++i) {
    start[static_cast<unsigned>(i)] = problem.start[i];
    goal[static_cast<unsigned>(i)] = problem.goal[i];
  }
  setup->setStartAndGoalStates(start, goal, problem.goal_tolerance);
  setup->setOptimizationObjective(
      make_cost_field_objective<Dim>(si, std::move(field), problem.path_length_weight));
  // Sets up the space and motion validator now, so checkMotion works before the first solve.
  si->setup();
  return setup;
}

/// @brief The OMPL planners the helpers can make by name.
enum class PlannerKind {
  trrt,      ///< ompl::geometric::TRRT (Devaurs' variant of T-RRT).
  bitrrt,    ///< ompl::geometric::BiTRRT (bidirectional T-RRT).
  rrt_star,  ///< ompl::geometric::RRTstar (asymptotically optimal; runs until terminated).
  rrt,       ///< ompl::geometric::RRT (ignores costs).
};

/// @brief Makes an OMPL planner of `kind` for `si`, with its steering range set to `range`.
/// @param kind which planner.
/// @param si the space information of the setup (e.g. `setup->getSpaceInformation()`).
/// @param range the maximum motion length (the planner's step δ), > 0 [world unit].
/// @pre `range` > 0 and finite; otherwise `std::invalid_argument`.
inline ::ompl::base::PlannerPtr make_planner(PlannerKind kind,
                                             const ::ompl::base::SpaceInformationPtr& si,
                                             double range) {
  if (!(range > 0.0) || !std::isfinite(range)) {
    throw std::invalid_argument(
        "proxemics::ompl::make_planner: range must be finite and > 0, got " +
        std::to_string(range));
  }
  const auto with_range = [range](auto planner) -> ::ompl::base::PlannerPtr {
    planner->setRange(range);
    return planner;
  };
  switch (kind) {
    case PlannerKind::trrt: return with_range(std::make_shared<::ompl::geometric::TRRT>(si));
    case PlannerKind::bitrrt: return with_range(std::make_shared<::ompl::geometric::BiTRRT>(si));
    case PlannerKind::rrt_star: return with_range(std::make_shared<::ompl::geometric::RRTstar>(si));
    case PlannerKind::rrt: return with_range(std::make_shared<::ompl::geometric::RRT>(si));
  }
  throw std::invalid_argument("proxemics::ompl::make_planner: unknown PlannerKind");
}

/// @brief The states of an OMPL geometric path as Eigen points, in order.
/// @pre the path's states belong to a `Dim`-D `RealVectorStateSpace`.
template <int Dim = 2>
std::vector<Point<Dim>> to_points(const ::ompl::geometric::PathGeometric& path) {
  std::vector<Point<Dim>> points;
  points.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    points.push_back(detail::to_point<Dim>(path.getState(static_cast<unsigned>(i))));
  }
  return points;
}

/// @brief The outcome of `solve_points`.
template <int Dim = 2>
struct OmplSolution {
  ::ompl::base::PlannerStatus
      status;                    ///< OMPL's status (EXACT_SOLUTION, TIMEOUT, INVALID_START, …).
  bool exact = false;            ///< True if the path reaches the goal region.
  std::vector<Point<Dim>> path;  ///< Start to goal when exact; the best approximation otherwise.
  double time_s = 0.0;           ///< Wall-clock time of the `solve` call [s].
};

/// @brief Solves with the setup's planner and returns the path as Eigen points.
/// @param setup a setup from `make_simple_setup` with a planner set (else OMPL picks a default).
/// @param ptc when to stop (e.g. `::ompl::base::timedPlannerTerminationCondition(1.0)`).
template <int Dim = 2>
OmplSolution<Dim> solve_points(::ompl::geometric::SimpleSetup& setup,
                               const ::ompl::base::PlannerTerminationCondition& ptc) {
  OmplSolution<Dim> out;
  const auto t0 = std::chrono::steady_clock::now();
  out.status = setup.solve(ptc);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.exact = out.status == ::ompl::base::PlannerStatus::EXACT_SOLUTION;
  if (setup.haveSolutionPath()) out.path = to_points<Dim>(setup.getSolutionPath());
  return out;
}

}  // namespace proxemics::ompl
