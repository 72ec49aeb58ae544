#include <proxemics/planning/grid_cost_field.hpp>
#include <proxemics/planning/trrt.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace proxemics::planning;
using Catch::Matchers::WithinAbs;
using Point = Eigen::Vector2d;

TEST_CASE("the grid field interpolates between cell centres and clamps at the border") {
  Eigen::MatrixXd v(2, 3);
  v << 0, 1, 2,    // row 0: y = Y0 + 0.5 R
      10, 11, 12;  // row 1: y = Y0 + 1.5 R
  const GridCostField f(v, 2.0, Point(-1, -1));
  CHECK_THAT(f.cost(Point(0, 0)), WithinAbs(0.0, 1e-12));    // centre of (0, 0)
  CHECK_THAT(f.cost(Point(2, 0)), WithinAbs(1.0, 1e-12));    // centre of (0, 1)
  CHECK_THAT(f.cost(Point(1, 1)), WithinAbs(5.5, 1e-12));    // midway between four centres
  CHECK_THAT(f.cost(Point(4, 2)), WithinAbs(12.0, 1e-12));   // centre of (1, 2)
  CHECK_THAT(f.cost(Point(-1, -1)), WithinAbs(0.0, 1e-12));  // clamped
  CHECK_THAT(f.cost(Point(5, 0.5)), WithinAbs(2.0 + 10.0 * 0.25, 1e-12));
  const Box<2> b = f.bounds();
  CHECK(b.lower == Point(-1, -1));
  CHECK(b.upper == Point(5, 3));
  CHECK(std::isnan(f.cost(Point(std::nan(""), 0))));
  STATIC_REQUIRE(is_cost_field_v<GridCostField, Point>);
}

TEST_CASE("grid fields: bad grids, and NaN cells as obstacles") {
  CHECK_THROWS_AS(GridCostField(Eigen::MatrixXd(0, 0), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(GridCostField(Eigen::MatrixXd::Zero(2, 2), 0.0), std::invalid_argument);

  // A wall of NaN cells with a gap: the planner goes through the gap.
  Eigen::MatrixXd grid = Eigen::MatrixXd::Ones(20, 20);
  for (int k = 0; k < 20; ++k)
    if (k < 14 || k > 17) grid(k, 10) = std::nan("");
  const GridCostField f(grid, 0.5);
  TrrtSettings s;
  s.step = 0.25;
  s.goal_tolerance = 0.25;
  const auto r = Trrt(f, f.bounds(), s).solve(Point(1, 1), Point(9, 1));
  REQUIRE(r.solved());
  for (const Point& p : r.path) CHECK(std::isfinite(f.cost(p)));
  bool through_gap = false;
  for (const Point& p : r.path) through_gap = through_gap || (p.y() > 6.5 && p.y() < 9.5);
  CHECK(through_gap);
}

TEST_CASE("the grid field stores rows as social::rasterize does, and moves them in") {
  GridValues v(2, 3);
  v << 0, 1, 2, 10, 11, 12;
  const double* data = v.data();
  const GridCostField f(std::move(v), 1.0);
  CHECK(f.values().data() == data);  // no copy
  CHECK(f.cost(Point(2.5, 1.5)) == 12.0);
  CHECK_THROWS_WITH(
      GridCostField(GridValues(0, 0), 1.0),
      "proxemics::planning::GridCostField: the grid must have at least one cell, got 0 x 0");
  CHECK_THROWS_WITH(GridCostField(GridValues::Zero(1, 1), -1.0),
                    Catch::Matchers::Contains("resolution must be finite and > 0, got -1"));
}

TEST_CASE(
    "GridObstacles: NaN cells are obstacles, with the half cell the interpolation spreads them") {
  GridValues v = GridValues::Zero(3, 3);
  v(1, 1) = std::nan("");
  const GridObstacles obstacles{GridCostField(std::move(v), 1.0)};
  STATIC_REQUIRE(is_validity_checker_v<GridObstacles, Point>);
  CHECK_FALSE(obstacles.is_valid(Point(1.5, 1.5)));  // the cell's centre
  CHECK_FALSE(obstacles.is_valid(Point(1.0, 1.2)));  // between its centre and a neighbour's
  CHECK(obstacles.is_valid(Point(0.5, 0.5)));        // a neighbour's centre: zero weight on the NaN
  CHECK(obstacles.is_valid(Point(2.7, 0.2)));
}

TEST_CASE("GridObstacles answers as the field's cost does, on random grids and points") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int grid = 0; grid < 20; ++grid) {
    GridValues v(7, 9);
    for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = u(rng) < 0.15 ? std::nan("") : u(rng);
    if (grid == 0) v.setOnes();  // no obstacle at all
    const GridCostField field(v, 0.5, Point(-1.0, 2.0));
    const GridObstacles obstacles(field);
    for (int k = 0; k < 2000; ++k) {
      // Random points, and points on the centre lines and cell edges (zero weights, borders).
      Point p(-1.5 + 5.5 * u(rng), 1.5 + 4.5 * u(rng));
      if (k % 4 == 1) p.x() = -1.0 + 0.25 * std::floor(20.0 * u(rng));
      if (k % 4 == 2) p.y() = 2.0 + 0.25 * std::floor(16.0 * u(rng));
      REQUIRE(obstacles.is_valid(p) == std::isfinite(field.cost(p)));
    }
  }
}
