#include <proxemics/planning/path_cost.hpp>
#include <proxemics/planning/shortcut.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace {
using namespace proxemics::planning;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using Point = Eigen::Vector2d;

struct Linear {  // c = x: the trapezoid rule is exact
  double cost(const Point& p) const { return p.x(); }
};
}  // namespace

TEST_CASE("path functionals on hand-computed paths") {
  PathCostSettings s;
  s.length_weight = 0.5;
  SECTION("an L-shaped path over c = x") {
    // (0,0)→(2,0): ∫x ds = 2, rise 2; (2,0)→(2,1): ∫ = 2, rise 0. Length 3.
    const std::vector<Point> path{Point(0, 0), Point(2, 0), Point(2, 1)};
    const PathCosts c = evaluate_path(Linear{}, path, s);
    CHECK_THAT(c.length, WithinRel(3.0, 1e-12));
    CHECK_THAT(c.integral_cost, WithinRel(4.0, 1e-12));
    CHECK_THAT(c.mechanical_work, WithinRel(2.0 + 0.5 * 3.0, 1e-12));
    CHECK_THAT(c.max_cost, WithinRel(2.0, 1e-12));
    CHECK(c.get(PathFunctional::length) == c.length);
  }
  SECTION("downhill costs no work beyond ε·length") {
    const std::vector<Point> path{Point(2, 1), Point(0, 1)};
    const PathCosts c = evaluate_path(Linear{}, path, s);
    CHECK_THAT(c.mechanical_work, WithinRel(0.5 * 2.0, 1e-12));
    CHECK_THAT(c.integral_cost, WithinRel(2.0, 1e-12));
  }
  SECTION("resampling sees a bump between the vertices") {
    auto bump = [](const Point& p) { return std::exp(-p.squaredNorm() / 0.01); };  // peak 1 at 0
    const std::vector<Point> path{Point(-1, 0), Point(1, 0)};
    const PathCosts c = evaluate_path(bump, path, PathCostSettings{0.001, 0.0});
    CHECK_THAT(c.max_cost, WithinAbs(1.0, 1e-9));
    CHECK_THAT(c.mechanical_work, WithinAbs(1.0, 1e-6));
    CHECK_THAT(c.integral_cost, WithinAbs(std::sqrt(M_PI * 0.01), 1e-6));  // ∫ exp(−x²/σ²) = σ√π
  }
  SECTION("empty and single-point paths") {
    CHECK(evaluate_path(Linear{}, std::vector<Point>{}).length == 0.0);
    const PathCosts one = evaluate_path(Linear{}, std::vector<Point>{Point(3, 0)});
    CHECK(one.max_cost == 3.0);
    CHECK(one.integral_cost == 0.0);
  }
  SECTION("bad settings are named") {
    CHECK_THROWS_WITH(
        evaluate_path(Linear{}, std::vector<Point>{}, PathCostSettings{0.0, 0.0}),
        "proxemics::planning::PathCostSettings: spacing must be finite and > 0, got 0.000000");
  }
}

TEST_CASE("resample_path keeps the vertices and respects the spacing") {
  const std::vector<Point> path{Point(0, 0), Point(1, 0), Point(1, 0.25)};
  const auto fine = resample_path(path, 0.3);
  REQUIRE(fine.size() == 1 + 4 + 1);
  CHECK(fine.front() == path[0]);
  CHECK(fine[4] == path[1]);
  CHECK(fine.back() == path[2]);
  for (std::size_t i = 1; i < fine.size(); ++i)
    CHECK((fine[i] - fine[i - 1]).norm() <= 0.3 + 1e-12);
}

TEST_CASE("shortcut never increases the chosen functional (random paths and fields)") {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  const PathFunctional functionals[] = {PathFunctional::mechanical_work,
                                        PathFunctional::integral_cost, PathFunctional::max_cost,
                                        PathFunctional::length};
  struct Bumps {
    std::vector<Point> centres;
    double cost(const Point& p) const {
      double c = 0.0;
      for (const Point& q : centres) c += 5.0 * std::exp(-(p - q).squaredNorm());
      return c;
    }
  };
  struct Disc {
    bool is_valid(const Point& p) const { return (p - Point(5, 5)).norm() > 1.0; }
  };
  int shortened = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Bumps field;
    for (int b = 0; b < 4; ++b) field.centres.emplace_back(u(rng), u(rng));
    // A random walk that avoids the disc.
    std::vector<Point> path{Point(0.5, 0.5)};
    while (path.size() < 15) {
      const Point next(u(rng), u(rng));
      if (Disc{}.is_valid(next)) path.push_back(next);
    }
    for (PathFunctional f : functionals) {
      ShortcutSettings s;
      s.functional = f;
      s.seed = static_cast<std::uint64_t>(trial);
      s.evaluation.spacing = 0.05;
      s.attempts = 50;
      const double before = evaluate_path(field, path, s.evaluation).get(f);
      const auto out = shortcut(field, path, s, AlwaysValid{});
      const double after = evaluate_path(field, out, s.evaluation).get(f);
      CHECK(after <= before);
      CHECK(out.front() == path.front());
      CHECK(out.back() == path.back());
      if (out.size() < path.size()) ++shortened;
    }
  }
  CHECK(shortened > 40);  // the property is not met by doing nothing
}

TEST_CASE("shortcut keeps new segments out of obstacles") {
  struct Wall {  // a vertical wall at x in [4, 6] for y < 8
    bool is_valid(const Point& p) const { return !(p.x() >= 4 && p.x() <= 6 && p.y() < 8); }
  };
  auto flat = [](const Point&) { return 0.0; };
  const std::vector<Point> path{Point(1, 1), Point(2, 9), Point(5, 9), Point(8, 9), Point(9, 1)};
  ShortcutSettings s;
  s.functional = PathFunctional::length;
  const auto out = shortcut(flat, path, s, Wall{});
  CHECK(evaluate_path(flat, out).length < evaluate_path(flat, path).length);
  for (std::size_t i = 1; i < out.size(); ++i)
    for (int k = 0; k <= 200; ++k)
      CHECK(Wall{}.is_valid(Point(out[i - 1] + (k / 200.0) * (out[i] - out[i - 1]))));
}
