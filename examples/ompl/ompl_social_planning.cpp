// ompl_social_planning: plan with OMPL's TRRT over a proxemics cost field through the adapter.
//
// A 6 m × 5 m room with three people (the social field, Eq. 1–4, 9) and a table (an obstacle). The
// field and the obstacle test are plain proxemics types; proxemics::ompl::make_simple_setup turns
// them into an OMPL SimpleSetup, OMPL's TRRT plans, and the path is scored with the planning area's
// evaluator.
//
//   ompl_social_planning [--planner trrt|bitrrt|rrtstar] [--seed S] [--time SEC]
//                        [--max-iterations N]
//
// Prints the path as lines `x y`, then
// `summary solved=0|1 planner=… time_ms=… length=… mechanical_work=… integral_cost=… max_cost=…`.
// Exit status 0 if solved, 1 if not, 2 on a bad command line or an error (examples/common/cli.hpp).

#include <proxemics/constants.hpp>
#include <proxemics/ompl.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/social/field.hpp>
#include <proxemics/social/person.hpp>
#include <proxemics/social/spreads.hpp>

#include "../common/cli.hpp"

#include <Eigen/Core>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace cli = proxemics::examples::cli;
using P2 = Eigen::Vector2d;

using proxemics::pi;

// Three people [m, rad]: two facing each other in conversation, one facing the far wall.
// A = 1, σ_f0 = 0.5 m, standing still; lateral spread σ_si = 0.35 m for everyone.
proxemics::social::SocialField<double> room_field(const P2& robot) {
  std::vector<proxemics::social::Persond> people(3);
  people[0].position = P2(2.0, 2.5);
  people[0].facing = 0.0;
  people[1].position = P2(3.0, 2.5);
  people[1].facing = pi;
  people[2].position = P2(3.5, 1.0);
  people[2].facing = pi / 2.0;
  return proxemics::social::SocialField<double>(
      std::move(people), {}, robot, proxemics::social::FixedLateralSpread<double>{0.35});
}

// A 1.2 m × 0.8 m table centred at (4.5, 1.5).
struct Table {
  bool is_valid(const P2& p) const {
    return std::abs(p.x() - 4.5) > 0.6 || std::abs(p.y() - 1.5) > 0.4;
  }
};

const cli::Program program{
    "ompl_social_planning",
    "usage: ompl_social_planning [--planner trrt|bitrrt|rrtstar] [--seed S] [--time SEC]\n"
    "                            [--max-iterations N]\n",
    "  --planner P   OMPL's TRRT (default), BiTRRT or RRT*\n"
    "  --seed S      OMPL's seed, 0 to 4294967295 (default 1; 0: OMPL picks one)\n"
    "  --time SEC    time budget [s], in (0, 86400] (default 2)\n"
    "  --max-iterations N  iteration budget, 1 to 100000000 (default: none); with a seed, the\n"
    "                run does not depend on the machine's speed\n"
    "  --help, -h    this text\n"
    "Exit status: 0 solved, 1 not solved, 2 a bad command line or an error.\n",
    2};

int plan(int argc, char** argv) {
  const proxemics::ompl::PlannerKind kinds[] = {proxemics::ompl::PlannerKind::trrt,
                                                proxemics::ompl::PlannerKind::bitrrt,
                                                proxemics::ompl::PlannerKind::rrt_star};
  const char* const names[] = {"trrt", "bitrrt", "rrtstar"};
  std::size_t planner = 0;
  std::uint_fast32_t seed = 1;
  double time_s = 2.0;
  std::size_t max_iterations = 0;  // 0: no iteration budget
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is("--planner"))
      planner = args.choice({names[0], names[1], names[2]});
    else if (args.is("--seed"))
      seed = static_cast<std::uint_fast32_t>(args.count(0, 0xFFFFFFFFu));
    else if (args.is("--time"))
      time_s = args.number_above(0.0, 86400.0);
    else if (args.is("--max-iterations"))
      max_iterations = static_cast<std::size_t>(args.count(1, 100000000));
    else
      args.unknown();
  }
  const char* const planner_name = names[planner];

  proxemics::ompl::BoxProblem<2> problem;
  problem.bounds = proxemics::planning::Box<2>{P2(0.0, 0.0), P2(6.0, 5.0)};
  problem.start = P2(0.5, 0.5);
  problem.goal = P2(5.5, 4.5);
  problem.goal_tolerance = 0.2;
  problem.motion_check_step = 0.02;
  const auto field = room_field(problem.start);

  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  if (seed > 0) ::ompl::RNG::setSeed(seed);  // before any OMPL object is made
  auto setup = proxemics::ompl::make_simple_setup(problem, field, Table{});
  setup->setPlanner(
      proxemics::ompl::make_planner(kinds[planner], setup->getSpaceInformation(), 0.25));
  // OMPL's planners evaluate the termination condition once per iteration.
  auto evaluations = std::make_shared<std::size_t>(0);
  const ::ompl::base::PlannerTerminationCondition iteration_budget([evaluations, max_iterations] {
    return max_iterations > 0 && ++*evaluations > max_iterations;
  });
  const auto solution = proxemics::ompl::solve_points(
      *setup, ::ompl::base::plannerOrTerminationCondition(
                  ::ompl::base::timedPlannerTerminationCondition(time_s), iteration_budget));

  for (const P2& p : solution.path) std::printf("%.4f %.4f\n", p.x(), p.y());
  const auto costs = proxemics::planning::evaluate_path(field, solution.path);
  std::printf(
      "summary solved=%d planner=%s time_ms=%.3f length=%.4f mechanical_work=%.6f "
      "integral_cost=%.6f max_cost=%.6f\n",
      solution.exact ? 1 : 0, planner_name, 1e3 * solution.time_s, costs.length,
      costs.mechanical_work, costs.integral_cost, costs.max_cost);
  return solution.exact ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run(program, [&] { return plan(argc, argv); });
}
