// The OMPL adapter: proxemics fields and checkers plugged into OMPL planners.
#include <proxemics/ompl.hpp>
#include <proxemics/planning/trrt.hpp>

#include <catch2/catch.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

namespace {

using Catch::Matchers::WithinAbs;
using P2 = proxemics::ompl::Point<2>;

// A bump of height 2 at (5, 5) in a 10 × 10 box: F = 2 exp(−r²/2) + 0.1.
struct Bump {
  double cost(const P2& p) const {
    return 2.0 * std::exp(-(p - P2(5, 5)).squaredNorm() / 2.0) + 0.1;
  }
};

// A disc obstacle of radius 1 at (5, 2).
struct Disc {
  bool is_valid(const P2& p) const { return (p - P2(5, 2)).norm() > 1.0; }
};

proxemics::ompl::BoxProblem<2> room() {
  proxemics::ompl::BoxProblem<2> q;
  q.bounds = proxemics::planning::Box<2>{P2(0, 0), P2(10, 10)};
  q.start = P2(1, 1);
  q.goal = P2(9, 9);
  q.goal_tolerance = 0.3;
  q.motion_check_step = 0.05;
  return q;
}

struct QuietOmpl {
  QuietOmpl() { ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE); }
};
const QuietOmpl quiet_ompl;

// Budgets in iterations, not seconds: OMPL's planners evaluate their termination condition once
// per iteration, so the run (and the test's verdict) does not depend on the machine's load.
::ompl::base::PlannerTerminationCondition iterations_at_most(std::size_t n) {
  auto evaluations = std::make_shared<std::size_t>(0);
  return ::ompl::base::PlannerTerminationCondition([evaluations, n] { return ++*evaluations > n; });
}

::ompl::base::PlannerTerminationCondition first_solution_or(::ompl::geometric::SimpleSetup& s,
                                                            std::size_t iterations) {
  return ::ompl::base::plannerOrTerminationCondition(
      iterations_at_most(iterations),
      ::ompl::base::exactSolnPlannerTerminationCondition(s.getProblemDefinition()));
}

}  // namespace

TEST_CASE("the objective's stateCost is the field, and motion cost is mechanical work", "[ompl]") {
  auto setup = proxemics::ompl::make_simple_setup(room(), Bump{});
  const auto& si = setup->getSpaceInformation();
  auto objective = setup->getOptimizationObjective();
  REQUIRE(dynamic_cast<const ::ompl::base::MechanicalWorkOptimizationObjective*>(objective.get()));

  ::ompl::base::ScopedState<::ompl::base::RealVectorStateSpace> a(si), b(si);
  for (const P2& p : {P2(5, 5), P2(1, 1), P2(6.5, 4.0), P2(0, 10)}) {
    a[0] = p.x();
    a[1] = p.y();
    CHECK_THAT(objective->stateCost(a.get()).value(), WithinAbs(Bump{}.cost(p), 1e-15));
  }
  // Uphill from (3, 5) to (5, 5): max(0, ΔF) + ε·length with ε = 1e-5.
  a[0] = 3;
  a[1] = 5;
  b[0] = 5;
  b[1] = 5;
  const double uphill = Bump{}.cost(P2(5, 5)) - Bump{}.cost(P2(3, 5));
  CHECK_THAT(objective->motionCost(a.get(), b.get()).value(), WithinAbs(uphill + 2e-5, 1e-12));
  // Downhill costs only the length term.
  CHECK_THAT(objective->motionCost(b.get(), a.get()).value(), WithinAbs(2e-5, 1e-12));
}

TEST_CASE("a callable works as a field, and the length weight is passed on", "[ompl]") {
  auto q = room();
  q.path_length_weight = 0.5;
  auto setup = proxemics::ompl::make_simple_setup(q, [](const P2& p) { return p.x(); });
  const auto& si = setup->getSpaceInformation();
  ::ompl::base::ScopedState<::ompl::base::RealVectorStateSpace> a(si), b(si);
  a[0] = 2;
  a[1] = 3;
  b[0] = 5;
  b[1] = 7;  // length 5, ΔF = 3
  auto objective = setup->getOptimizationObjective();
  CHECK_THAT(objective->stateCost(a.get()).value(), WithinAbs(2.0, 1e-15));
  CHECK_THAT(objective->motionCost(a.get(), b.get()).value(), WithinAbs(3.0 + 0.5 * 5.0, 1e-12));
}

TEST_CASE("the validity checker rejects obstacle states and states outside the box", "[ompl]") {
  auto setup = proxemics::ompl::make_simple_setup(room(), Bump{}, Disc{});
  const auto& si = setup->getSpaceInformation();
  ::ompl::base::ScopedState<::ompl::base::RealVectorStateSpace> s(si);
  s[0] = 5;
  s[1] = 2;
  CHECK_FALSE(si->isValid(s.get()));
  s[1] = 2.9;
  CHECK_FALSE(si->isValid(s.get()));
  s[1] = 3.1;
  CHECK(si->isValid(s.get()));
  s[0] = 10.5;  // outside the box
  CHECK_FALSE(si->isValid(s.get()));
  // A motion through the disc is rejected, one beside it accepted.
  ::ompl::base::ScopedState<::ompl::base::RealVectorStateSpace> a(si), b(si);
  a[0] = 3;
  a[1] = 2;
  b[0] = 7;
  b[1] = 2;
  CHECK_FALSE(si->checkMotion(a.get(), b.get()));
  a[1] = 3.5;
  b[1] = 3.5;
  CHECK(si->checkMotion(a.get(), b.get()));
}

TEST_CASE("OMPL planners solve over a proxemics field through the adapter", "[ompl]") {
  using proxemics::ompl::PlannerKind;
  const auto q = room();
  const PlannerKind kind = GENERATE(PlannerKind::trrt, PlannerKind::bitrrt, PlannerKind::rrt_star);
  CAPTURE(static_cast<int>(kind));
  ::ompl::RNG::setSeed(7);
  auto setup = proxemics::ompl::make_simple_setup(q, Bump{}, Disc{});
  setup->setPlanner(proxemics::ompl::make_planner(kind, setup->getSpaceInformation(), 0.5));
  // RRT* reports its solution only when it stops: give it an iteration budget (one termination
  // check per iteration) instead of a first-solution stop.
  const auto ptc =
      kind == PlannerKind::rrt_star ? iterations_at_most(3000) : first_solution_or(*setup, 100000);
  const auto solution = proxemics::ompl::solve_points(*setup, ptc);

  REQUIRE(solution.exact);
  REQUIRE(solution.path.size() >= 2);
  CHECK((solution.path.front() - q.start).norm() < 1e-12);
  CHECK((solution.path.back() - q.goal).norm() <= q.goal_tolerance + 1e-12);
  for (const P2& p : solution.path) {
    CHECK((p.array() >= q.bounds.lower.array()).all());
    CHECK((p.array() <= q.bounds.upper.array()).all());
    CHECK(Disc{}.is_valid(p));
  }
  // Every segment is collision-free at the motion-check resolution.
  for (std::size_t i = 1; i < solution.path.size(); ++i) {
    const P2 a = solution.path[i - 1];
    const P2 b = solution.path[i];
    for (int k = 0; k <= 100; ++k) {
      CHECK(Disc{}.is_valid(a + (b - a) * (k / 100.0)));
    }
  }
}

TEST_CASE("the adapter reports OMPL's statuses for an invalid start and an unreachable goal",
          "[ompl]") {
  auto q = room();
  SECTION("start inside an obstacle") {
    q.start = P2(5, 2);
    auto setup = proxemics::ompl::make_simple_setup(q, Bump{}, Disc{});
    setup->setPlanner(proxemics::ompl::make_planner(proxemics::ompl::PlannerKind::trrt,
                                                    setup->getSpaceInformation(), 0.5));
    const auto solution = proxemics::ompl::solve_points(*setup, first_solution_or(*setup, 1000));
    CHECK_FALSE(solution.exact);
    CHECK(solution.status == ::ompl::base::PlannerStatus::INVALID_START);
  }
  SECTION("goal walled off: no exact solution within the budget") {
    // The goal (9, 9) sits inside a ring the planner cannot cross.
    const auto walled = [](const P2& p) {
      const double r = (p - P2(9, 9)).norm();
      return r < 0.6 || r > 0.9;
    };
    auto setup = proxemics::ompl::make_simple_setup(q, Bump{}, walled);
    setup->setPlanner(proxemics::ompl::make_planner(proxemics::ompl::PlannerKind::trrt,
                                                    setup->getSpaceInformation(), 0.5));
    const auto solution = proxemics::ompl::solve_points(*setup, first_solution_or(*setup, 5000));
    CHECK_FALSE(solution.exact);
  }
}

TEST_CASE("reseeding OMPL before each fresh setup repeats the run", "[ompl]") {
  const auto run = [](unsigned seed) {
    ::ompl::RNG::setSeed(seed);
    auto setup = proxemics::ompl::make_simple_setup(room(), Bump{});
    setup->setPlanner(proxemics::ompl::make_planner(proxemics::ompl::PlannerKind::trrt,
                                                    setup->getSpaceInformation(), 0.5));
    return proxemics::ompl::solve_points(*setup, first_solution_or(*setup, 100000)).path;
  };
  const auto a = run(11);
  const auto b = run(11);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == b[i]);
}

TEST_CASE("bad problems and settings are rejected with a message naming the parameter", "[ompl]") {
  using Catch::Matchers::Contains;
  auto q = room();
  SECTION("empty box") {
    q.bounds.upper.x() = q.bounds.lower.x();
    CHECK_THROWS_WITH(
        proxemics::ompl::make_simple_setup(q, Bump{}),
        Contains("proxemics::planning::Box: lower and upper must be finite with upper > lower"));
  }
  SECTION("start outside") {
    q.start = P2(-1, 0);
    CHECK_THROWS_WITH(proxemics::ompl::make_simple_setup(q, Bump{}), Contains("start"));
  }
  SECTION("goal outside") {
    q.goal = P2(3, 11);
    CHECK_THROWS_WITH(proxemics::ompl::make_simple_setup(q, Bump{}), Contains("goal"));
  }
  SECTION("tolerance") {
    q.goal_tolerance = 0.0;
    CHECK_THROWS_WITH(proxemics::ompl::make_simple_setup(q, Bump{}), Contains("goal_tolerance"));
  }
  SECTION("motion check step") {
    q.motion_check_step = std::nan("");
    CHECK_THROWS_WITH(proxemics::ompl::make_simple_setup(q, Bump{}), Contains("motion_check_step"));
  }
  SECTION("length weight") {
    q.path_length_weight = -1.0;
    CHECK_THROWS_WITH(proxemics::ompl::make_simple_setup(q, Bump{}),
                      Contains("path_length_weight"));
  }
  SECTION("range") {
    auto setup = proxemics::ompl::make_simple_setup(q, Bump{});
    CHECK_THROWS_WITH(proxemics::ompl::make_planner(proxemics::ompl::PlannerKind::trrt,
                                                    setup->getSpaceInformation(), 0.0),
                      Contains("range"));
  }
  SECTION("wrong state space") {
    auto space = std::make_shared<::ompl::base::RealVectorStateSpace>(3);
    space->setBounds(0, 1);
    auto si = std::make_shared<::ompl::base::SpaceInformation>(space);
    CHECK_THROWS_AS(proxemics::ompl::make_cost_field_objective<2>(si, Bump{}),
                    std::invalid_argument);
    CHECK_THROWS_AS(proxemics::ompl::make_validity_checker<2>(si.get(), Disc{}),
                    std::invalid_argument);
  }
}

TEST_CASE("the objective and the checker work in three dimensions", "[ompl]") {
  using P3 = proxemics::ompl::Point<3>;
  auto space = std::make_shared<::ompl::base::RealVectorStateSpace>(3);
  space->setBounds(-1.0, 1.0);
  auto si = std::make_shared<::ompl::base::SpaceInformation>(space);
  const auto field = [](const P3& p) { return p.x() + 2.0 * p.y() + 4.0 * p.z(); };
  const auto below_plane = [](const P3& p) { return p.z() < 0.5; };
  auto objective = proxemics::ompl::make_cost_field_objective<3>(si, field);
  auto checker = proxemics::ompl::make_validity_checker<3>(si.get(), below_plane);
  ::ompl::base::ScopedState<::ompl::base::RealVectorStateSpace> s(si);
  s[0] = 0.25;
  s[1] = -0.5;
  s[2] = 0.125;
  CHECK_THAT(objective->stateCost(s.get()).value(), WithinAbs(0.25 - 1.0 + 0.5, 1e-15));
  CHECK(checker->isValid(s.get()));
  s[2] = 0.75;
  CHECK_FALSE(checker->isValid(s.get()));
}

TEST_CASE("our devaurs T-RRT grows trees of OMPL TRRT's size on the same field and budget",
          "[ompl]") {
  // The devaurs test is written after OMPL's TRRT (transition test, cost range over the tree's
  // nodes, expansion control and its default threshold): on an unreachable goal and equal
  // iteration budgets the two trees should hold about as many nodes. Medians over 9 seeds.
  constexpr std::size_t budget = 3000;
  auto q = room();
  q.goal_tolerance = 1e-9;  // never reached: both spend the whole budget
  std::vector<double> ours, theirs;
  for (unsigned seed = 1; seed <= 9; ++seed) {
    proxemics::planning::TrrtSettings s;
    s.step = 0.5;
    s.goal_tolerance = q.goal_tolerance;
    s.max_iterations = budget;
    s.seed = seed;
    s.collision_resolution = q.motion_check_step;
    const proxemics::planning::Trrt planner(Bump{}, q.bounds, s);
    ours.push_back(static_cast<double>(planner.solve(q.start, q.goal).stats.nodes));

    ::ompl::RNG::setSeed(seed);
    auto setup = proxemics::ompl::make_simple_setup(q, Bump{});
    auto trrt = proxemics::ompl::make_planner(proxemics::ompl::PlannerKind::trrt,
                                              setup->getSpaceInformation(), 0.5);
    trrt->params().setParam("goal_bias", "0.05");
    setup->setPlanner(trrt);
    std::size_t checks = 0;  // TRRT checks the condition once per iteration
    proxemics::ompl::solve_points(
        *setup, ::ompl::base::PlannerTerminationCondition([&checks] { return ++checks > budget; }));
    ::ompl::base::PlannerData data(setup->getSpaceInformation());
    setup->getPlannerData(data);
    theirs.push_back(static_cast<double>(data.numVertices()));
  }
  std::sort(ours.begin(), ours.end());
  std::sort(theirs.begin(), theirs.end());
  INFO("median nodes: ours " << ours[4] << ", OMPL TRRT " << theirs[4]);
  CHECK_THAT(ours[4], Catch::Matchers::WithinRel(theirs[4], 0.2));
}
