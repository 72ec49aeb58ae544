#include <proxemics/planning/bitrrt.hpp>
#include <proxemics/planning/path_cost.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {
using namespace proxemics::planning;
using Point = Eigen::Vector2d;
const Box<2> box{Point(0, 0), Point(10, 10)};
struct BiHill {
  double cost(const Point& p) const {
    return 10.0 * std::exp(-(p - Point(5.0, 5.0)).squaredNorm() / 4.0);
  }
};
struct BiDisc {
  bool is_valid(const Point& p) const { return (p - Point(5, 5)).norm() > 2.0; }
};
}  // namespace

TEST_CASE("BiT-RRT joins the trees into a path from start to goal and avoids the hill") {
  TrrtSettings s;
  std::vector<double> bi;
  std::vector<double> rrt;
  for (std::uint64_t seed = 0; seed < 9; ++seed) {
    s.seed = seed;
    s.transition = TransitionTest::jaillet;
    const auto r = BiTrrt(BiHill{}, box, s).solve(Point(1, 5), Point(9, 5));
    REQUIRE(r.solved());
    CHECK(r.path.front() == Point(1, 5));
    CHECK(r.path.back() == Point(9, 5));
    for (std::size_t i = 1; i < r.path.size(); ++i)
      CHECK((r.path[i] - r.path[i - 1]).norm() <= s.ancestor_reach * s.step + 1e-12);
    bi.push_back(evaluate_path(BiHill{}, r.path).integral_cost);
    s.transition = TransitionTest::none;
    rrt.push_back(
        evaluate_path(BiHill{}, BiTrrt(BiHill{}, box, s).solve(Point(1, 5), Point(9, 5)).path)
            .integral_cost);
  }
  std::sort(bi.begin(), bi.end());
  std::sort(rrt.begin(), rrt.end());
  CHECK(bi[4] < 0.5 * rrt[4]);
}

TEST_CASE("BiT-RRT: determinism, obstacles and statuses") {
  TrrtSettings s;
  s.seed = 5;
  const BiTrrt planner(BiHill{}, box, s, BiDisc{});
  const auto a = planner.solve(Point(1, 5), Point(9, 5));
  const auto b = planner.solve(Point(1, 5), Point(9, 5));
  REQUIRE(a.solved());
  REQUIRE(a.path.size() == b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) CHECK(a.path[i] == b.path[i]);
  for (std::size_t i = 1; i < a.path.size(); ++i)
    for (int k = 0; k <= 50; ++k)
      CHECK(BiDisc{}.is_valid(Point(a.path[i - 1] + (k / 50.0) * (a.path[i] - a.path[i - 1]))));
  CHECK(planner.solve(Point(5, 5), Point(9, 5)).status == PlanStatus::start_invalid);
  CHECK(planner.solve(Point(1, 5), Point(5, 5)).status == PlanStatus::goal_invalid);
  struct Ring {
    bool is_valid(const Point& p) const {
      const double r = (p - Point(8.0, 8.0)).norm();
      return r < 1.0 || r > 1.5;
    }
  };
  s.max_iterations = 2000;
  const auto r = BiTrrt(BiHill{}, box, s, Ring{}).solve(Point(1, 1), Point(8, 8));
  CHECK(r.status == PlanStatus::no_solution);
  CHECK(r.stats.iterations == 2000);
}

TEST_CASE("BiT-RRT counts its field evaluations") {
  // A field that counts its calls: the statistic must agree, for a solved and an unsolved query.
  struct Counting {
    std::size_t* calls;
    double cost(const Point& p) const {
      ++*calls;
      return BiHill{}.cost(p);
    }
  };
  TrrtSettings s;
  std::size_t calls = 0;
  const auto solved = BiTrrt(Counting{&calls}, box, s).solve(Point(1, 5), Point(9, 5));
  REQUIRE(solved.solved());
  CHECK(solved.stats.cost_evaluations == calls);
  CHECK(calls > 2);  // more than the start and goal checks
  calls = 0;
  s.max_iterations = 50;
  const auto unsolved = BiTrrt(Counting{&calls}, box, s, BiDisc{}).solve(Point(1, 5), Point(5, 5));
  CHECK(unsolved.status == PlanStatus::goal_invalid);
  CHECK(unsolved.stats.cost_evaluations == calls);
  CHECK(calls == 1);  // the start's check; the goal fails the validity checker before its cost
}
