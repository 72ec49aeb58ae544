#include <proxemics/planning/bitrrt.hpp>
#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/trrt.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {
using namespace proxemics::planning;
using Point = Eigen::Vector2d;

const Box<2> unit_box{Point(0.0, 0.0), Point(10.0, 10.0)};

struct Flat {
  double cost(const Point& /*p*/) const { return 1.0; }
};

// A hill of height 10 centred between start and goal: the cheap way goes around it.
struct Hill {
  double cost(const Point& p) const {
    return 10.0 * std::exp(-(p - Point(5.0, 5.0)).squaredNorm() / 4.0);
  }
};

// A disc obstacle.
struct Disc {
  Point centre;
  double radius;
  bool is_valid(const Point& p) const { return (p - centre).norm() > radius; }
};

// A closed ring around the goal: unreachable.
struct Ring {
  bool is_valid(const Point& p) const {
    const double r = (p - Point(8.0, 8.0)).norm();
    return r < 1.0 || r > 1.5;
  }
};

// Integral of the cost along a polyline, by fine sampling (the tests' own evaluator).
template <class F>
double integral_cost(const F& f, const std::vector<Point>& path) {
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.01)));
    for (int k = 0; k < n; ++k) {
      const double t = (k + 0.5) / n;
      sum += f.cost(Point(path[i - 1] + t * (path[i] - path[i - 1]))) * len / n;
    }
  }
  return sum;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

TEST_CASE("on a flat field T-RRT accepts every extension and builds the RRT tree") {
  TrrtSettings s;
  s.refinement_ratio = 1.0;  // no minimum-expansion control: the plain RRT mode has none
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    s.seed = seed;
    s.transition = TransitionTest::jaillet;
    s.ancestor_parents = 0;  // classic T-RRT: every node under its nearest node, as in RRT
    const auto trrt = Trrt(Flat{}, unit_box, s).solve(Point(1, 1), Point(9, 9));
    s.ancestor_parents = TrrtSettings{}.ancestor_parents;
    const auto choosing = Trrt(Flat{}, unit_box, s).solve(Point(1, 1), Point(9, 9));
    s.transition = TransitionTest::none;
    const auto rrt = Trrt(Flat{}, unit_box, s).solve(Point(1, 1), Point(9, 9));
    REQUIRE(trrt.solved());
    REQUIRE(rrt.solved());
    CHECK(trrt.stats.transition_rejections == 0);
    CHECK(trrt.stats.iterations == rrt.stats.iterations);
    CHECK(trrt.stats.nodes == rrt.stats.nodes);
    REQUIRE(trrt.path.size() == rrt.path.size());
    for (std::size_t i = 0; i < trrt.path.size(); ++i) CHECK(trrt.path[i] == rrt.path[i]);
    // With the parent choice the nodes are still RRT's; on a flat field the work is ε·length,
    // so the branch to the same last node is no longer than RRT's, and here shorter.
    REQUIRE(choosing.solved());
    CHECK(choosing.stats.iterations == rrt.stats.iterations);
    CHECK(choosing.stats.nodes == rrt.stats.nodes);
    CHECK(choosing.path.back() == rrt.path.back());
    CHECK(evaluate_path(Flat{}, choosing.path).length < evaluate_path(Flat{}, rrt.path).length);
  }
}

TEST_CASE("the parent choice keeps classic T-RRT's nodes and never makes the branch costlier") {
  // By induction on the tree: each node's work from the root on node costs is at most what it
  // would be under its nearest node, so the first solution's branch is never costlier (on node
  // costs) than classic T-RRT's, which reaches the goal at the same node and iteration.
  const auto node_work = [](const std::vector<Point>& path, double eps) {
    double w = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
      w += std::max(0.0, Hill{}.cost(path[i]) - Hill{}.cost(path[i - 1])) +
           eps * (path[i] - path[i - 1]).norm();
    return w;
  };
  int cheaper = 0;
  for (const auto test : {TransitionTest::devaurs, TransitionTest::jaillet}) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      TrrtSettings s;
      s.transition = test;
      s.seed = seed;
      s.append_goal = false;  // end at the tree node: the goal segment is not part of the tree
      s.ancestor_parents = 0;
      const auto classic = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
      s.ancestor_parents = 2;
      const auto choosing = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
      REQUIRE(classic.solved());
      REQUIRE(choosing.solved());
      CHECK(choosing.stats.iterations == classic.stats.iterations);
      CHECK(choosing.stats.nodes == classic.stats.nodes);
      CHECK(choosing.stats.final_temperature == classic.stats.final_temperature);
      CHECK(choosing.path.back() == classic.path.back());
      const double a = node_work(choosing.path, s.path_length_weight);
      const double b = node_work(classic.path, s.path_length_weight);
      CHECK(a <= b * (1.0 + 1e-12));
      cheaper += a < b ? 1 : 0;
      for (std::size_t i = 1; i < choosing.path.size(); ++i)
        CHECK((choosing.path[i] - choosing.path[i - 1]).norm() <=
              s.ancestor_reach * s.step + 1e-12);
    }
  }
  CHECK(cheaper >= 10);  // and it does choose: most branches get cheaper
}

TEST_CASE("T-RRT goes around a cost hill that RRT crosses") {
  std::vector<double> trrt_cost;
  std::vector<double> rrt_cost;
  TrrtSettings s;
  s.step = 0.5;
  s.goal_tolerance = 0.5;
  for (std::uint64_t seed = 0; seed < 15; ++seed) {
    s.seed = seed;
    s.transition = TransitionTest::jaillet;
    const auto a = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
    s.transition = TransitionTest::none;
    const auto b = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
    REQUIRE(a.solved());
    REQUIRE(b.solved());
    trrt_cost.push_back(integral_cost(Hill{}, a.path));
    rrt_cost.push_back(integral_cost(Hill{}, b.path));
  }
  INFO("median integral cost: T-RRT " << median(trrt_cost) << ", RRT " << median(rrt_cost));
  CHECK(median(trrt_cost) < 0.5 * median(rrt_cost));
}

TEST_CASE("the Devaurs (OMPL) transition test solves and avoids the hill too") {
  TrrtSettings s;
  s.transition = TransitionTest::devaurs;
  std::vector<double> costs;
  for (std::uint64_t seed = 0; seed < 9; ++seed) {
    s.seed = seed;
    const auto r = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
    REQUIRE(r.solved());
    costs.push_back(integral_cost(Hill{}, r.path));
  }
  s.transition = TransitionTest::none;
  std::vector<double> rrt;
  for (std::uint64_t seed = 0; seed < 9; ++seed) {
    s.seed = seed;
    rrt.push_back(
        integral_cost(Hill{}, Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5)).path));
  }
  CHECK(median(costs) < median(rrt));
}

TEST_CASE("a run is determined by its seed") {
  TrrtSettings s;
  s.seed = 42;
  const Trrt planner(Hill{}, unit_box, s);
  const auto a = planner.solve(Point(1, 5), Point(9, 5));
  const auto b = planner.solve(Point(1, 5), Point(9, 5));
  REQUIRE(a.solved());
  REQUIRE(a.path.size() == b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) CHECK(a.path[i] == b.path[i]);
  CHECK(a.stats.iterations == b.stats.iterations);
  CHECK(a.stats.final_temperature == b.stats.final_temperature);
  s.seed = 43;
  const auto c = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
  CHECK_FALSE((c.path.size() == a.path.size() && c.stats.iterations == a.stats.iterations));
}

// Hill, counting its evaluations.
struct CountingHill {
  std::size_t* calls;
  double cost(const Point& p) const {
    ++*calls;
    return Hill{}.cost(p);
  }
};

TEST_CASE(
    "goal samples extend the node nearest the goal, and a repeat from it costs no evaluation") {
  // Only goal samples: every extension steers the node nearest the goal towards it, so the path
  // is the straight line, one step per node, and uphill steps are refused until the temperature
  // lets them pass. Each refused repeat reuses the state's cost.
  for (const TransitionTest test : {TransitionTest::devaurs, TransitionTest::jaillet}) {
    TrrtSettings s;
    s.transition = test;
    s.goal_bias = 1.0;
    s.step = 0.5;
    s.append_goal = false;
    std::size_t calls = 0;
    const auto r = Trrt(CountingHill{&calls}, unit_box, s).solve(Point(1, 5), Point(9, 5));
    REQUIRE(r.solved());
    CHECK(r.stats.transition_rejections > 0);
    CHECK(r.stats.iterations == r.stats.nodes - 1 + r.stats.transition_rejections);
    // The nodes lie at x = 1, 1.5, 2, ...; the parent choice may skip one (an edge of up to 2δ).
    CHECK(r.stats.nodes == 1 + static_cast<std::size_t>(std::ceil((8.0 - s.goal_tolerance) / 0.5)));
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      CHECK(r.path[i].y() == Approx(5.0));
      const double steps = (r.path[i].x() - 1.0) / 0.5;
      CHECK(steps == Approx(std::round(steps)).margin(1e-9));
      if (i > 0) {
        CHECK(r.path[i].x() > r.path[i - 1].x());
        CHECK(r.path[i].x() - r.path[i - 1].x() <= 1.0 + 1e-9);
      }
    }
    // Start and goal are evaluated once (their check keeps the value), each new state once.
    CHECK(calls == 2 + (r.stats.nodes - 1));
    CHECK(r.stats.cost_evaluations == calls);
  }
}

TEST_CASE("a goal step into an obstacle is checked once, however often it repeats") {
  // Only goal samples, a disc across the straight line: the tree grows to the disc, then every
  // goal sample meets the same nearest node and the same invalid step, which the planner
  // refuses from memory: more iterations make no more validity checks.
  struct CountingDisc {
    std::size_t* calls;
    bool is_valid(const Point& p) const {
      ++*calls;
      return (p - Point(5.0, 5.0)).norm() > 1.0;
    }
  };
  std::size_t checks[2] = {0, 0};
  std::size_t k = 0;
  for (const std::size_t budget : {200u, 400u}) {
    TrrtSettings s;
    s.goal_bias = 1.0;
    s.max_iterations = budget;
    const auto r =
        Trrt(Flat{}, unit_box, s, CountingDisc{&checks[k]}).solve(Point(1, 5), Point(9, 5));
    CHECK(r.status == PlanStatus::no_solution);
    CHECK(r.stats.iterations == budget);
    CHECK(r.stats.invalid_rejections == budget - (r.stats.nodes - 1));
    ++k;
  }
  CHECK(checks[0] > 0);
  CHECK(checks[1] == checks[0]);
}

TEST_CASE("any UniformRandomBitGenerator drives the planner") {
  TrrtSettings s;
  const Trrt<Hill, 2, AlwaysValid, std::minstd_rand> planner(Hill{}, unit_box, s);
  std::minstd_rand rng(7);
  CHECK(planner.solve(Point(1, 5), Point(9, 5), rng).solved());
}

TEST_CASE("every status, with a reason") {
  const Disc disc{Point(5, 5), 1.0};
  const Trrt planner(Flat{}, unit_box, TrrtSettings{}, disc);
  SECTION("start in an obstacle") {
    const auto r = planner.solve(Point(5, 5), Point(9, 9));
    CHECK(r.status == PlanStatus::start_invalid);
    CHECK_THAT(r.reason, Catch::Matchers::Contains("obstacle"));
    CHECK(r.path.empty());
    CHECK(std::isnan(r.goal_distance));
  }
  SECTION("start outside the bounds") {
    CHECK(planner.solve(Point(-1, 5), Point(9, 9)).status == PlanStatus::start_invalid);
  }
  SECTION("goal outside the bounds or in an obstacle") {
    const auto r = planner.solve(Point(1, 1), Point(11, 9));
    CHECK(r.status == PlanStatus::goal_invalid);
    CHECK_THAT(r.reason, Catch::Matchers::Contains("outside"));
    CHECK(planner.solve(Point(1, 1), Point(5.5, 5)).status == PlanStatus::goal_invalid);
  }
  SECTION("NaN cost makes a query state invalid") {
    auto nan_at_goal = [](const Point& p) {
      return p.x() > 8.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    };
    const auto r = Trrt(nan_at_goal, unit_box).solve(Point(1, 1), Point(9, 9));
    CHECK(r.status == PlanStatus::goal_invalid);
    CHECK_THAT(r.reason, Catch::Matchers::Contains("non-finite cost"));
  }
  SECTION("solved, trivially, when the start is within the tolerance") {
    const auto r = planner.solve(Point(1, 1), Point(1.2, 1));
    CHECK(r.status == PlanStatus::solved);
    CHECK(r.path.size() == 2);
  }
  SECTION("unreachable goal: no solution within the iteration budget") {
    TrrtSettings s;
    s.max_iterations = 3000;
    s.goal_tolerance = 0.1;
    const auto r = Trrt(Flat{}, unit_box, s, Ring{}).solve(Point(1, 1), Point(8, 8));
    CHECK(r.status == PlanStatus::no_solution);
    CHECK(r.stats.iterations == 3000);
    CHECK_THAT(r.reason, Catch::Matchers::Contains("iteration budget"));
    CHECK(std::isnan(r.goal_distance));
  }
  SECTION("unreachable goal: no solution within the time budget") {
    TrrtSettings s;
    s.max_iterations = std::numeric_limits<std::size_t>::max();
    s.max_time = 0.05;
    s.goal_tolerance = 0.1;
    const auto r = Trrt(Flat{}, unit_box, s, Ring{}).solve(Point(1, 1), Point(8, 8));
    CHECK(r.status == PlanStatus::no_solution);
    CHECK_THAT(r.reason, Catch::Matchers::Contains("time budget"));
    // The clock bounds the run from below only (it stops once the budget is spent); how long
    // past it a loaded machine runs is not this test's to decide.
    CHECK(r.stats.time_seconds > s.max_time);
    CHECK(r.stats.iterations > 0);
  }
  CHECK(std::string(to_string(PlanStatus::no_solution)) == "no_solution");
}

TEST_CASE("invalid settings are rejected with the setting's name") {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Each case: the setting the message must name, and a change of the defaults that breaks it.
  const std::vector<std::pair<std::string, std::function<void(TrrtSettings&)>>> cases = {
      {"step", [](TrrtSettings& s) { s.step = 0.0; }},
      {"goal_tolerance", [](TrrtSettings& s) { s.goal_tolerance = -1.0; }},
      {"goal_bias", [](TrrtSettings& s) { s.goal_bias = 1.5; }},
      {"max_iterations", [](TrrtSettings& s) { s.max_iterations = 0; }},
      {"max_time", [](TrrtSettings& s) { s.max_time = 0.0; }},
      {"temperature_factor", [](TrrtSettings& s) { s.temperature_factor = 1.0; }},
      {"initial_temperature", [](TrrtSettings& s) { s.initial_temperature = nan; }},
      {"max_failures", [](TrrtSettings& s) { s.max_failures = 0; }},
      {"refinement_ratio", [](TrrtSettings& s) { s.refinement_ratio = -0.1; }},
      {"cost_max", [](TrrtSettings& s) { s.cost_max = nan; }},
      {"collision_resolution", [](TrrtSettings& s) { s.collision_resolution = -1.0; }},
      {"temp_change_factor", [](TrrtSettings& s) { s.temp_change_factor = 0.0; }},
      {"ancestor_reach", [](TrrtSettings& s) { s.ancestor_reach = 0.5; }},
      {"ancestor_reach", [](TrrtSettings& s) { s.ancestor_reach = inf; }},
  };
  for (const auto& [name, breaks] : cases) {
    TrrtSettings bad;
    breaks(bad);
    INFO(name);
    CHECK_THROWS_WITH(bad.validate(), Catch::Matchers::Contains(name));
    CHECK_THROWS_AS(Trrt(Flat{}, unit_box, bad), std::invalid_argument);
  }
  CHECK_THROWS_WITH(
      Trrt(Flat{}, Box<2>{Point(0, 0), Point(0, 1)}),
      "proxemics::planning::Box: lower and upper must be finite with upper > lower in every "
      "dimension, got lower (0.000000, 0.000000), upper (0.000000, 1.000000)");
  TrrtSettings s;
  s.step = -1.0;
  CHECK_THROWS_WITH(s.validate(),
                    "proxemics::planning::TrrtSettings: step must be finite and > 0, got -1");
}

TEST_CASE("the result says how far the path ends from the goal") {
  TrrtSettings s;
  s.goal_tolerance = 0.4;
  const auto appended = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
  REQUIRE(appended.solved());
  CHECK(appended.goal_distance == 0.0);
  s.append_goal = false;  // the path ends at the tree node within the tolerance
  s.goal_bias = 0.0;      // (a goal sample within a step would add the goal itself)
  const auto at_node = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
  REQUIRE(at_node.solved());
  CHECK(at_node.goal_distance == (at_node.path.back() - Point(9, 5)).norm());
  CHECK(at_node.goal_distance > 0.0);
  CHECK(at_node.goal_distance <= s.goal_tolerance);
  const auto bidirectional = BiTrrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
  REQUIRE(bidirectional.solved());
  CHECK(bidirectional.goal_distance == 0.0);
}

TEST_CASE("paths never enter obstacles, edges included") {
  const Disc disc{Point(5, 5), 2.0};
  TrrtSettings s;
  s.collision_resolution = 0.02;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    s.seed = seed;
    const auto r = Trrt(Hill{}, unit_box, s, disc).solve(Point(1, 5), Point(9, 5));
    REQUIRE(r.solved());
    CHECK((r.path.back() - Point(9, 5)).norm() <= s.goal_tolerance);
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      CHECK((r.path[i] - r.path[i - 1]).norm() <= s.ancestor_reach * s.step + 1e-12);
      for (int k = 0; k <= 100; ++k) {
        const Point p = r.path[i - 1] + (k / 100.0) * (r.path[i] - r.path[i - 1]);
        CHECK(disc.is_valid(p));
      }
    }
  }
}

TEST_CASE("cost_max keeps the tree below the limit") {
  TrrtSettings s;
  s.cost_max = 2.0;
  s.transition = TransitionTest::none;  // plain RRT would cross the hill without the limit
  const auto r = Trrt(Hill{}, unit_box, s).solve(Point(1, 5), Point(9, 5));
  REQUIRE(r.solved());
  for (const Point& p : r.path) CHECK(Hill{}.cost(p) <= 2.0);
  CHECK(r.stats.invalid_rejections > 0);
}

TEST_CASE("T-RRT works in three dimensions") {
  using P3 = Eigen::Vector3d;
  auto bowl = [](const P3& p) { return p.squaredNorm(); };
  const Box<3> box{P3(-5, -5, -5), P3(5, 5, 5)};
  TrrtSettings s;
  s.seed = 3;
  // Across the bowl: down to 0 and back up 48 cost units. The jaillet test's temperature adapts
  // to that climb; the devaurs test cools after every accepted climb and, like OMPL's TRRT, can
  // need 1e5–1e6 iterations here, so it goes only down into the bowl.
  s.transition = TransitionTest::jaillet;
  const auto r = Trrt(bowl, box, s).solve(P3(-4, -4, -4), P3(4, 4, 4));
  REQUIRE(r.solved());
  CHECK(r.path.front() == P3(-4, -4, -4));
  CHECK(r.path.back() == P3(4, 4, 4));
  CHECK(r.stats.nodes > 10);
  s.transition = TransitionTest::devaurs;
  const auto d = Trrt(bowl, box, s).solve(P3(-4, -4, -4), P3(0.5, 0.5, 0.5));
  REQUIRE(d.solved());
  CHECK(d.path.back() == P3(0.5, 0.5, 0.5));
}

TEST_CASE(
    "the default (devaurs) test solves on a nearly flat field, where jaillet's refuses most "
    "climbs") {
  // Four bumps of height 1e-8 in a 7.5 m room: numerically flat. The jaillet test divides each
  // climb by the mean cost K, so these climbs look as steep as real ones; the devaurs test lets
  // motion costs below 1e-4 through.
  struct NearlyFlat {
    std::vector<Point> centres;
    double cost(const Point& p) const {
      double c = 0.0;
      for (const Point& q : centres) c += 1e-8 * std::exp(-(p - q).squaredNorm() / 0.5);
      return c;
    }
  };
  const Box<2> room{Point(0, 0), Point(7.5, 7.5)};
  CHECK(TrrtSettings{}.transition == TransitionTest::devaurs);
  int solved_default = 0, solved_jaillet = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.5, 7.0);
    NearlyFlat field;
    for (int k = 0; k < 4; ++k) field.centres.emplace_back(u(rng), u(rng));
    const Point start(u(rng), u(rng)), goal(u(rng), u(rng));
    TrrtSettings s;  // the experiment's leg settings
    s.step = 0.15;
    s.goal_tolerance = 0.1;
    s.max_iterations = 4000;
    s.seed = seed;
    solved_default += Trrt(field, room, s).solve(start, goal).solved() ? 1 : 0;
    s.transition = TransitionTest::jaillet;
    solved_jaillet += Trrt(field, room, s).solve(start, goal).solved() ? 1 : 0;
  }
  CHECK(solved_default == 20);
  CHECK(solved_jaillet < solved_default);
}
